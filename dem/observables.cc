#include "observables.h"

#include <cmath>
#include <limits>

namespace fe2dem::dem
{
  double shadow_kinetic_energy(const Particles &P, double dt)
  {
    double e = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
      const double m = P.mass[i], I = 1.0 / P.inv_inertia[i];
      e += 0.5 * m * P.velocity[i].squaredNorm() + 0.5 * I * P.spin[i].squaredNorm() -
           dt * dt / 8 *
               (P.force[i].squaredNorm() * P.inv_mass[i] +
                P.torque[i].squaredNorm() * P.inv_inertia[i]);
    }
    return e;
  }

  void start_energy_tracking(const System &system, EnergyLedger &ledger)
  {
    const ContactTally &t = system.last_tally();
    ledger = EnergyLedger{};
    ledger.initial_stored_normal = t.stored_normal;
    ledger.initial_stored_springs = t.stored_sliding + t.stored_rolling + t.stored_torsion;
    ledger.initial_energy = shadow_kinetic_energy(system.particles(), system.settings().time_step) +
                            ledger.initial_stored_normal + ledger.initial_stored_springs;
  }

  Observables observe(const System &system)
  {
    const Particles &P = system.particles();
    const ContactTally &t = system.last_tally();
    Observables o;
    o.time = system.time();
    o.volume = system.volume();
    o.solid_fraction = P.total_volume() / o.volume;

    o.stress = system.stress();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
      o.kinetic += 0.5 * P.mass[i] * P.velocity[i].squaredNorm();
      o.rotational += 0.5 / P.inv_inertia[i] * P.spin[i].squaredNorm();
    }

    o.contacts = t.touching;
    o.wall_contacts = t.wall_touching;
    const auto &counts = system.contacts_per_particle();
    std::size_t sum = 0, sum_stable = 0;
    for (std::uint32_t c : counts)
    {
      sum += c;
      if (c < kMinStableContacts)
        ++o.rattlers;
      else
        sum_stable += c;
    }
    o.coordination = double(sum) / double(P.size());
    o.coordination_without_rattlers =
        o.rattlers < P.size() ? double(sum_stable) / double(P.size() - o.rattlers) : 0.0;

    o.stored_normal = t.stored_normal;
    o.stored_springs = t.stored_sliding + t.stored_rolling + t.stored_torsion;

    if (!system.settings().track_energy)
    {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      o.work_in = o.viscous = o.plastic = o.friction = o.background = o.energy_residual = nan;
      return o;
    }
    const EnergyLedger &l = system.ledger();
    o.work_in = l.wall_work + l.gravity_work;
    o.viscous = l.viscous;
    o.background = l.background;
    o.plastic = l.normal_work - (o.stored_normal - l.initial_stored_normal);
    o.friction = l.sliding_work + l.rolling_work + l.torsion_work -
                 (o.stored_springs - l.initial_stored_springs);
    const double now =
        shadow_kinetic_energy(P, system.settings().time_step) + o.stored_normal + o.stored_springs;
    o.energy_residual =
        now + o.viscous + o.plastic + o.friction + o.background - (l.initial_energy + o.work_in);
    return o;
  }
} // namespace fe2dem::dem
