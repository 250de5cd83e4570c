#pragma once
// Stage 3 of the study: stress relaxation. The particle adhesion is set to kc (paper: k^_2/5) and
// the wall pressure lowered to p_r ("virtually zero"); the adhesion keeps the sample standing.
// The pressure is lowered linearly over ramp_time (a quasi-static unloading; a sudden drop
// releases the stored elastic energy at once and keeps slightly fewer contacts: C 4.07 against
// 4.21 for 1728 spheres, docs/validation.md), then the stage runs until static again.
#include "stage.h"

#include <limits>

namespace fe2dem::dem::protocols
{
  struct RelaxationConfig
  {
    double pressure = 0;  ///< p_r [Pa], > 0 (a servo needs a target it can hold)
    double pair_kc = 0;   ///< [N/m]
    double ramp_time = 0; ///< [s] from the walls' current stress down to p_r; 0: at once
    /// Particle sliding friction while relaxing (NaN: the scene's); the scene's is restored at
    /// the end. The paper states friction for sintering only; 0 keeps the relaxed sample's
    /// contacts (docs/validation.md).
    double sliding_friction = std::numeric_limits<double>::quiet_NaN();
    StaticCriterion until;
    std::uint64_t output_interval = 0;
  };

  StageOutcome relax(System &system, const RelaxationConfig &c, Recorder *recorder = nullptr);
} // namespace fe2dem::dem::protocols
