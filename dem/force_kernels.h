#pragma once
// The force loops over particle pairs and over wall contacts, one compiled kernel per effect set
// (see contact_law.h). A run picks its kernels once, from the scene's parameters.
#include "contact_parameters.h"
#include "contact_tally.h"
#include "neighbour_list.h"
#include "particles.h"
#include "walls.h"

#include <cstdint>

namespace fe2dem::dem
{
  /// Adds the contact forces and torques of all touching listed pairs to particles.force/torque,
  /// deletes the history of pairs that separated (counting them in `broken`).
  using PairKernel = void (*)(const ContactParameters &, PairList &, Particles &, double dt,
                              ContactTally &, std::uint64_t &broken);

  /// Same against one wall; also accumulates the wall's normal force.
  using WallKernel = void (*)(const ContactParameters &, WallList &, Wall &, Particles &, double dt,
                              ContactTally &, std::uint64_t &broken);

  PairKernel select_pair_kernel(const Effects &effects, bool measure);
  WallKernel select_wall_kernel(const Effects &effects, bool measure);
} // namespace fe2dem::dem
