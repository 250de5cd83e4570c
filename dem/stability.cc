#include "stability.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace fe2dem::dem
{
  namespace
  {
    /// One partner of a contact: mass and moment of inertia (both infinite for a wall).
    struct Body
    {
      double radius, inv_mass, inv_inertia;
    };

    void update(ContactTime &result, double omega_sq, const std::string &what)
    {
      if (omega_sq <= 0)
        return;
      const double tc = M_PI / std::sqrt(omega_sq);
      if (result.tc == 0 || tc < result.tc)
        result = {tc, what};
    }

    /// A mode of spring k and viscosity gamma whose inertia gives omega^2 = k * inv_inertia has
    /// the damping ratio gamma omega / (2 k). At 1 and above it no longer oscillates: its contact
    /// time and restitution are undefined, and explicit steps of order tc are unstable.
    void check_damping(double k, double gamma, double inv_inertia, const std::string &mode,
                       const std::string &what)
    {
      if (!(gamma > 0) || !(k > 0))
        return;
      const double ratio = gamma * std::sqrt(k * inv_inertia) / (2 * k);
      if (ratio < 1)
        return;
      std::ostringstream s;
      s << mode << " = " << gamma << " kg/s damps the contact of the " << what
        << " over-critically (damping ratio " << ratio
        << " >= 1): its contact time and restitution are undefined and the explicit time step is "
           "unstable; use a viscosity below "
        << gamma / ratio << " kg/s";
      throw std::invalid_argument(s.str());
    }

    void check_contact(ContactTime &result, const ContactParameters &p, const Body &i,
                       const Body &j, const std::string &what)
    {
      const double inv_m = i.inv_mass + j.inv_mass;
      const double inv_I = i.inv_inertia + j.inv_inertia;
      const double R = j.radius > 0 ? i.radius * j.radius / (i.radius + j.radius) : i.radius;
      const double sliding_inertia =
          inv_m + i.radius * i.radius * i.inv_inertia + j.radius * j.radius * j.inv_inertia;
      check_damping(p.k2_max, p.gamma, inv_m, "the normal viscosity gamma", what);
      update(result, std::max(p.k2_max, p.kc) * inv_m, what + ", normal");
      const std::pair<const SliderParameters *, double> modes[] = {
          {&p.sliding, sliding_inertia}, {&p.rolling, R * R * inv_I}, {&p.torsion, R * R * inv_I}};
      const char *names[] = {"sliding", "rolling", "torsion"};
      for (int m = 0; m < 3; ++m)
        if (const SliderParameters &s = *modes[m].first; s.active())
        {
          check_damping(s.k, s.gamma, modes[m].second,
                        std::string("the ") + names[m] + " viscosity", what);
          update(result, s.k * modes[m].second, what + ", " + names[m]);
        }
    }
  } // namespace

  ContactTime shortest_contact_time(const Particles &particles, const ContactTable &pairs,
                                    const std::vector<Wall> &walls)
  {
    ContactTime result;
    if (particles.size() == 0)
      return result;
    // The lightest particle is also the one with the largest inverse inertia per radius^2. With
    // one law for every pair (and every wall) the lightest of all is the one to check.
    bool species = !pairs.uniform();
    for (const Wall &w : walls)
      species = species || !one_law(w.laws(pairs.materials()));
    const std::size_t groups = species ? pairs.materials() : 1;
    std::vector<std::size_t> lightest(groups, particles.size()), count(groups, 0);
    for (std::size_t p = 0; p < particles.size(); ++p)
    {
      const std::size_t g = species ? particles.material[p] : 0;
      if (g >= groups)
        continue; // a material without a law of its own is refused by the scene
      ++count[g];
      if (lightest[g] == particles.size() || particles.mass[p] < particles.mass[lightest[g]])
        lightest[g] = p;
    }
    const auto body = [&](std::size_t g)
    {
      const std::size_t p = lightest[g];
      return Body{particles.radius[p], particles.inv_mass[p], particles.inv_inertia[p]};
    };
    const auto of_material = [&](std::size_t g)
    { return species ? " of material " + std::to_string(g) : std::string(); };
    for (std::size_t a = 0; a < groups; ++a)
      for (std::size_t b = a; b < groups; ++b)
        if (count[a] > 0 && count[b] > (a == b ? 1u : 0u))
          check_contact(result, pairs.law(a, b), body(a), body(b),
                        species ? "smallest particles of materials " + std::to_string(a) + " and " +
                                      std::to_string(b)
                                : std::string("two smallest particles"));
    for (const Wall &w : walls)
      for (std::size_t g = 0; g < groups; ++g)
        if (count[g] > 0)
          check_contact(result, w.law(g), body(g), Body{0, 0, 0},
                        "smallest particle" + of_material(g) + " on wall " + w.name());
    return result;
  }

  ContactTime shortest_contact_time(const Particles &particles, const ContactParameters &pairs,
                                    const std::vector<Wall> &walls)
  {
    return shortest_contact_time(particles, ContactTable(pairs), walls);
  }

  std::string check_time_step(double dt, const ContactTime &tc)
  {
    if (tc.tc == 0)
      return {};
    std::ostringstream s;
    s << "time step " << dt << " s = tc/" << tc.tc / dt
      << ", with the shortest contact time tc = " << tc.tc << " s (" << tc.limited << ")";
    if (dt > tc.tc / 10)
    {
      s << "; the explicit integration is unstable above tc/10 = " << tc.tc / 10
        << " s. Use a smaller 'Time step' or 'Time step fraction' (recommended: tc/50 or less)";
      throw std::invalid_argument(s.str());
    }
    if (dt <= tc.tc / 50)
      return {};
    s << "; above tc/50 = " << tc.tc / 50
      << " s contacts are resolved by fewer than 50 steps and results depend on dt";
    return "warning: " + s.str();
  }
} // namespace fe2dem::dem
