#pragma once
// Stage 2 of the study: pressure sintering. All six walls are stress-controlled to p_s and the
// frictional, (weakly) adhesive particles are pressed together until the packing is static.
#include "stage.h"

namespace fe2dem::dem::protocols
{
  struct SinteringConfig
  {
    double pressure = 0;       ///< p_s [Pa]
    double pair_kc = 0;        ///< particle adhesion while sintering [N/m] (paper: 0 ... 0.5 k^_2)
    StaticCriterion until;
    std::uint64_t output_interval = 0;
  };

  /// Throws std::invalid_argument if the system has not six walls or the pressure is not > 0.
  StageOutcome sinter(System &system, const SinteringConfig &c, Recorder *recorder = nullptr);
} // namespace fe2dem::dem::protocols
