#pragma once
// The pair force loop, compiled once per effect set: by pair_kernels.cc for the scenes of one
// law and by pair_kernels_species.cc for those with a law per pair of materials. Two units,
// because in one unit of all 512 variants GCC stops inlining the contact law into the loop
// (+26 % instructions per step of bench-A, docs/performance.md).
#include "force_kernels.h"

#include <cmath>

namespace fe2dem::dem::detail
{
  template <unsigned Bits>
  struct PairForces
  {
    /// v_i - v_j; in a periodic cell the velocities are fluctuations and the affine field adds
    /// L d (also across the boundary, where the image moves with dH/dt = L H).
    static Vec3 relative_velocity(const Vec3 &v_i, const Vec3 &v_j, const Vec3 &d,
                                  [[maybe_unused]] const PeriodicCell &cell)
    {
      if constexpr (periodic)
        return v_i - v_j + cell.L.lazyProduct(d); // lazy: inlined, not a product call
      else
        return v_i - v_j;
    }

    using Law = ContactLaw<Bits &(kAllEffectBits - 1)>;
    static constexpr bool periodic = Bits & kPeriodic;
    static constexpr bool species = Bits & kSpecies;

    static void run(const KernelLaws &laws, PairList &list, Particles &P,
                    [[maybe_unused]] const PeriodicCell &cell, double dt, ContactTally &tally,
                    std::uint64_t &broken)
    {
      // locals, so that the force stores cannot alias them (the loop would reload them)
      const ContactParameters *const table = laws.laws;
      [[maybe_unused]] const std::size_t materials = laws.materials;
      [[maybe_unused]] const std::uint8_t *const material = P.material.data();
      const auto law_of = [&]([[maybe_unused]] std::uint32_t i, [[maybe_unused]] std::uint32_t j)
      {
        if constexpr (species)
          return Law{table[material[i] * materials + material[j]]};
        else
          return Law{table[0]};
      };
      ContactHistory &history = list.history;
      const Vec3 *x = P.position.data();
      const Vec3 *v = P.velocity.data();
      const Vec3 *w = P.spin.data();
      const double *a = P.radius.data();
      Vec3 *f = P.force.data();
      Vec3 *t = P.torque.data();
      const std::size_t n_pairs = list.size();
      for (std::size_t c = 0; c < n_pairs; ++c)
      {
        const std::uint32_t i = list.i[c], j = list.j[c];
        const Law law = law_of(i, j);
        Vec3 d = x[i] - x[j];
        if constexpr (periodic)
        {
          const Image &s = list.image[c];
          if (s[0] | s[1] | s[2]) // most pairs lie inside the cell
            d += cell.shift(s);
        }
        const double touch = a[i] + a[j];
        const double r_sq = d.squaredNorm();
        if (r_sq >= touch * touch)
        {
          if (history.touching[c])
          {
            if constexpr (Law::measure)
            {
              const Vec3 step = dt * relative_velocity(v[i], v[j], d, cell);
              const Vec3 d_prev = d - step;
              const double r_prev = d_prev.norm();
              const double vn = -step.dot(d) / (dt * std::sqrt(r_sq));
              law.tally_opening(touch - r_prev, d_prev.dot(step) / r_prev, vn, a[i] * a[j] / touch,
                                Law::history(history, c), dt, tally);
            }
            history.clear(c);
            ++broken;
          }
          continue;
        }
        ContactGeometry g;
        g.fresh = !history.touching[c];
        history.touching[c] = 1;
        const double r = std::sqrt(r_sq);
        g.n = d / r;
        g.delta = touch - r;
        if constexpr (Law::plastic || Law::torsion)
          g.R = a[i] * a[j] / touch;
        if constexpr (Law::sliding || Law::rolling)
        {
          g.arm_i = a[i] - 0.5 * g.delta;
          g.arm_j = a[j] - 0.5 * g.delta;
          if constexpr (Law::rolling)
            g.R_roll = g.arm_i * g.arm_j / (g.arm_i + g.arm_j);
        }
        g.dv = relative_velocity(v[i], v[j], d, cell);
        if constexpr (Law::measure)
        {
          g.step = dt * g.dv;
          const Vec3 d_prev = d - g.step;
          const double r_prev = d_prev.norm();
          g.n_prev = d_prev / r_prev;
          g.delta_prev = touch - r_prev;
        }
        if constexpr (Law::friction)
        {
          g.w_i = w[i];
          g.w_j = w[j];
        }
        const ContactResponse r_ij = law.evaluate(g, Law::history(history, c), dt, tally);
        f[i] += r_ij.force_i;
        f[j] -= r_ij.force_i;
        if constexpr (Law::friction)
        {
          t[i] += r_ij.torque_i;
          t[j] += r_ij.torque_j;
        }
        if constexpr (Law::measure)
        {
          tally.moment += r_ij.force_i * d.transpose();
          ++tally.touching;
          if (tally.contacts_of)
          {
            ++(*tally.contacts_of)[i];
            ++(*tally.contacts_of)[j];
          }
        }
      }
    }
  };
} // namespace fe2dem::dem::detail
