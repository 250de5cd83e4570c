#pragma once
// The force loops over particle pairs and over wall contacts, one compiled kernel per effect set
// (see contact_law.h). A run picks its kernels once, from the scene's parameters.
#include "contact_law.h"
#include "contact_parameters.h"
#include "contact_tally.h"
#include "neighbour_list.h"
#include "particles.h"
#include "periodic_cell.h"
#include "walls.h"

#include <cstdint>

namespace fe2dem::dem
{
  /// Pair kernels have one more compiled-in effect than contact laws: the periodic cell (image
  /// shifts of the pair vectors, the affine velocity L d in the relative velocity).
  inline constexpr unsigned kPeriodic = kAllEffectBits, kAllPairKernelBits = 2 * kAllEffectBits;

  /// Adds the contact forces and torques of all touching listed pairs to particles.force/torque,
  /// deletes the history of pairs that separated (counting them in `broken`). The cell is read
  /// by the periodic kernels only.
  using PairKernel = void (*)(const ContactParameters &, PairList &, Particles &,
                              const PeriodicCell &, double dt, ContactTally &,
                              std::uint64_t &broken);

  /// Same against one wall; also accumulates the wall's normal force.
  using WallKernel = void (*)(const ContactParameters &, WallList &, Wall &, Particles &, double dt,
                              ContactTally &, std::uint64_t &broken);

  PairKernel select_pair_kernel(const Effects &effects, bool measure, bool periodic);
  WallKernel select_wall_kernel(const Effects &effects, bool measure);
} // namespace fe2dem::dem
