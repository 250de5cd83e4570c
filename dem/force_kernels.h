#pragma once
// The force loops over particle pairs and over wall contacts, one compiled kernel per effect set
// (see contact_law.h). A run picks its kernels once, from the scene's parameters.
#include "contact_law.h"
#include "contact_parameters.h"
#include "contact_tally.h"
#include "kernel_law.h"
#include "neighbour_list.h"
#include "pair_threads.h"
#include "particles.h"
#include "periodic_cell.h"
#include "walls.h"

#include <cstdint>

namespace fe2dem::dem
{
  /// Pair kernels have two more compiled-in effects than contact laws: the periodic cell (image
  /// shifts of the pair vectors, the affine velocity L d in the relative velocity) and species
  /// (the law looked up per contact from the materials of its particles).
  inline constexpr unsigned kPeriodic = kAllEffectBits, kSpecies = 2 * kAllEffectBits,
                            kAllPairKernelBits = 4 * kAllEffectBits;
  /// Wall kernels have one: species (the wall's law for the particle's material).
  inline constexpr unsigned kWallSpecies = kAllEffectBits, kAllWallKernelBits = 2 * kAllEffectBits;

  /// The laws a kernel reads: laws[0] without species; with species laws[a * materials + b] for
  /// a particle of material a against one of material b (pairs), laws[a] (walls).
  struct KernelLaws
  {
    const KernelLaw *laws;
    std::size_t materials;
    bool avx2; ///< run the loops' AVX2 encoding (kernel_isa.h)
    /// evaluate the laws pair_lanes.h covers four pairs at a time (pairs only)
    bool lanes = false;
  };

  /// Adds the contact forces and torques of all touching listed pairs to particles.force/torque,
  /// deletes the history of pairs that separated (counting them in `broken`). The cell is read
  /// by the periodic kernels only.
  /// With `threads` (more than one), the loop runs on them (pair_threads.h), else on this one.
  using PairKernel = void (*)(const KernelLaws &, PairList &, Particles &, const PeriodicCell &,
                              double dt, ContactTally &, std::uint64_t &broken,
                              PairThreads *threads);

  /// Same against one wall; also accumulates the wall's normal force.
  using WallKernel = void (*)(const KernelLaws &, WallList &, Wall &, Particles &, double dt,
                              ContactTally &, std::uint64_t &broken);

  PairKernel select_pair_kernel(const Effects &effects, bool measure, bool periodic, bool species);
  WallKernel select_wall_kernel(const Effects &effects, bool measure, bool species);
} // namespace fe2dem::dem
