#pragma once
// The shortest contact time of a scene, which bounds the explicit time step.
#include "contact_parameters.h"
#include "contact_table.h"
#include "particles.h"
#include "walls.h"

#include <string>
#include <vector>

namespace fe2dem::dem
{
  struct ContactTime
  {
    double tc = 0;       ///< pi / omega_max [s]
    std::string limited; ///< which contact and mode gives it, for messages
  };

  /// Shortest half-period over the smallest particle pair and the smallest particle against each
  /// wall, for every active mode: normal on the stiffest branch (max(k^_2, kc): the adhesive
  /// branch's negative stiffness grows perturbations at the same rate), sliding with the
  /// rotational inertia, rolling and torsion. Damping is ignored (it only lengthens tc), but a
  /// mode damped over-critically (no contact time at all) throws std::invalid_argument.
  /// With several materials whose pairs have laws of their own, every pair of materials present
  /// is checked on the smallest particles of its two materials (and each wall on the smallest
  /// particle of each material).
  ContactTime shortest_contact_time(const Particles &particles, const ContactTable &pairs,
                                    const std::vector<Wall> &walls);
  /// One law for all particle pairs.
  ContactTime shortest_contact_time(const Particles &particles, const ContactParameters &pairs,
                                    const std::vector<Wall> &walls);

  /// Throws std::invalid_argument for dt > tc/10 (naming tc and the limit); returns a warning
  /// text for dt > tc/50, empty otherwise.
  std::string check_time_step(double dt, const ContactTime &tc);
} // namespace fe2dem::dem
