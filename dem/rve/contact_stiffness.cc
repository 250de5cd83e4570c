#include "contact_stiffness.h"

#include "../normal_luding.h"

#include <stdexcept>

namespace fe2dem::dem::rve
{
  ContactStiffness contact_stiffness(const System &system, std::size_t c, double overlap)
  {
    const ContactParameters &p = system.pair_contact();
    const PairList &pairs = system.neighbours().pairs;
    const ContactHistory &h = pairs.history;
    const Particles &P = system.particles();
    ContactStiffness k;
    double f_normal = p.k2_max * overlap;
    k.normal = p.k2_max;
    if (h.effects.plastic)
    {
      // 1/delta_max* as the force loop computes it (kernel_law.h)
      const double inv_d_star =
          luding_inverse_delta_max_star_per_curvature(p.k1, p.k2_max, p.phi_f) *
          (P.inv_radius[pairs.i[c]] + P.inv_radius[pairs.j[c]]);
      double delta_max = h.delta_max[c]; // a copy: the law may re-set it
      const bool virgin = overlap >= delta_max && delta_max * inv_d_star < 1;
      f_normal = luding_force(p.k1, p.k2_max, p.kc, inv_d_star, overlap, delta_max).f;
      k.normal = virgin ? p.k1 : luding_line(p.k1, p.k2_max, delta_max, inv_d_star).k2;
    }
    if (h.effects.sliding)
    {
      // the Coulomb limit as in the law (from the adhesive line), viscosity left out (static)
      const double limit = p.sliding.mu * std::max(0.0, f_normal + p.kc * overlap);
      const bool sticks = p.sliding.k * h.xi_t[c].norm() < (1 - 1e-9) * limit;
      k.tangential = sticks ? p.sliding.k : 0;
    }
    return k;
  }

  Tensor4 contact_network_stiffness(const System &system)
  {
    if (!system.periodic())
      throw std::invalid_argument("the contact-network stiffness needs a periodic system");
    if (!system.pair_laws().uniform())
      throw std::invalid_argument("the contact-network stiffness needs one contact law for all "
                                  "particle pairs (a material point has no species)");
    const Particles &P = system.particles();
    const PairList &pairs = system.neighbours().pairs;
    Tensor4 C = Tensor4::Zero();
    for (std::size_t c = 0; c < pairs.size(); ++c)
    {
      if (!pairs.history.touching[c])
        continue;
      const Vec3 d =
          P.position[pairs.i[c]] - P.position[pairs.j[c]] + system.cell().shift(pairs.image[c]);
      const double r = d.norm();
      const double overlap = P.radius[pairs.i[c]] + P.radius[pairs.j[c]] - r;
      if (!(overlap > 0))
        continue;
      const Vec3 n = d / r;
      const ContactStiffness s = contact_stiffness(system, c, overlap);
      // K_ik = k_n n_i n_k + k_t (delta_ik - n_i n_k): force change per contact displacement
      const Mat3 K =
          s.normal * n * n.transpose() + s.tangential * (Mat3::Identity() - n * n.transpose());
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l)
              C(3 * i + j, 3 * k + l) += K(i, k) * d[j] * d[l];
    }
    return C / system.volume();
  }
} // namespace fe2dem::dem::rve
