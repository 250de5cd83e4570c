#pragma once
// What a measuring force evaluation adds up over its contacts: the contact part of the
// Love-Weber stress, stored elastic energies, contact counts, and the power absorbed by each
// mechanism (times dt), from which the dissipation ledger is made.
#include "vec3.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fe2dem::dem
{
  struct ContactTally
  {
    Mat3 moment = Mat3::Zero(); ///< sum over touching contacts of f (on i) (x) branch vector
    double stored_normal = 0;   ///< elastic energy on the k2 lines (linear: k delta^2 / 2)
    double stored_sliding = 0, stored_rolling = 0, stored_torsion = 0; ///< k xi^2 / 2
    double work_normal = 0; ///< work absorbed by the hysteretic normal force
    double work_sliding = 0, work_rolling = 0, work_torsion = 0; ///< absorbed by the springs
    double viscous = 0;            ///< dissipated by contact viscosity (all modes)
    std::size_t touching = 0;      ///< particle-particle contacts
    std::size_t wall_touching = 0; ///< particle-wall contacts
    std::vector<std::uint32_t> *contacts_of = nullptr; ///< per-particle count, when wanted

    /// Adds another tally's energies and contact counts (not its moment or per-particle counts).
    void add_energies_and_counts(const ContactTally &o)
    {
      stored_normal += o.stored_normal;
      stored_sliding += o.stored_sliding;
      stored_rolling += o.stored_rolling;
      stored_torsion += o.stored_torsion;
      work_normal += o.work_normal;
      work_sliding += o.work_sliding;
      work_rolling += o.work_rolling;
      work_torsion += o.work_torsion;
      viscous += o.viscous;
      touching += o.touching;
      wall_touching += o.wall_touching;
    }

    void reset()
    {
      auto *counts = contacts_of;
      *this = ContactTally{};
      contacts_of = counts;
    }
  };
} // namespace fe2dem::dem
