#pragma once
// Runs a System for a number of steps and writes its outputs: curve.csv rows, VTU/PVD particle
// snapshots, and at the end particles_final.csv and state_final.h5 (an exact restart point).
#include "system.h"

#include <cstdint>
#include <string>

namespace fe2dem::dem
{
  struct RunPlan
  {
    std::uint64_t steps = 0;
    std::uint64_t output_interval = 0;   ///< steps between curve rows; 0: first and last only
    std::uint64_t snapshot_interval = 0; ///< steps between VTU snapshots; 0: none
    std::string output_dir;              ///< must exist
    bool continued = false;              ///< append to the curve of the run being continued
    bool progress = true;
  };

  /// On divergence, writes state_last_good.h5 (the state it was reset to) and rethrows.
  void run(System &system, const RunPlan &plan);
} // namespace fe2dem::dem
