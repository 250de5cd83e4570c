#pragma once
// Homogenised quantities of a system after a measured step: Love-Weber stress, solid fraction,
// coordination, energies and the dissipation per mechanism.
#include "system.h"

namespace fe2dem::dem
{
  struct Observables
  {
    double time = 0;
    Mat3 stress = Mat3::Zero(); ///< Love-Weber, compression positive [Pa]
    double volume = 0, solid_fraction = 0;
    std::size_t contacts = 0, wall_contacts = 0, rattlers = 0;
    double coordination = 0;                  ///< contacts per particle, wall contacts included
    double coordination_without_rattlers = 0; ///< same over particles with >= 4 contacts
    double kinetic = 0, rotational = 0;       ///< sum m v^2/2, sum I w^2/2
    double stored_normal = 0, stored_springs = 0;
    // from the ledger; NaN unless the run tracks energy
    double work_in = 0; ///< walls + gravity
    double viscous = 0, plastic = 0, friction = 0, background = 0;
    /// (K~ + R~ + stored + dissipated) - (initial energy + work in), with K~, R~ velocity
    /// Verlet's shadow kinetic energies (K - dt^2 |f|^2 / 8m), which its steps conserve.
    double energy_residual = 0;

    double total_energy() const { return kinetic + rotational + stored_normal + stored_springs; }
  };

  /// Requires the system's last step (or force evaluation) to have been measured.
  Observables observe(const System &system);

  /// Minimum contacts of a mechanically stable sphere in 3D; particles with fewer are rattlers.
  inline constexpr std::uint32_t kMinStableContacts = 4;

  /// Shadow kinetic energy (translation + rotation) that velocity Verlet conserves.
  double shadow_kinetic_energy(const Particles &particles, double dt);

  /// Sets the ledger's reference energies from the current (measured) state.
  void start_energy_tracking(const System &system, EnergyLedger &ledger);
} // namespace fe2dem::dem
