#pragma once
// The study's sample preparation (paper.md) in a periodic cell instead of six walls: a loose gas
// (generate_periodic_packing) is pressure-sintered -- all three normal stresses held at p_s by
// the cell servo, no shear of the cell -- until static, then relaxed: the adhesion becomes kc and
// the pressure is lowered (ramped) to p_r, until static again. While relaxing, the shear
// stresses are held at zero too (the cell may shear): the paper's nearly frictionless walls
// carry no shear, and a cell of fixed shape would lock in a residual shear stress larger than
// p_r. The relaxed state is the sample that every material point starts from.
#include "../protocols/stage.h"
#include "../system.h"

#include <limits>

namespace fe2dem::dem::rve
{
  /// Changes whenever a prepared sample does, by the preparation's algorithm or by the engine's
  /// round-off (caches of prepared samples key on it; RvePreparation.
  /// APreparedSampleChangesOnlyWithThePreparationVersion holds it to the sample it gives).
  /// 2: the relaxation also holds the cell's shears at zero stress.
  /// 3: the division-free Luding law (47b32e9): its round-off grows into other packings.
  inline constexpr int kPreparationVersion = 3;

  struct PreparationSettings
  {
    /// Isotropic compression at this prescribed strain rate [1/s, > 0] until the pressure first
    /// reaches p_s (0: the servo alone from the start). A loose gas carries no stress, so the
    /// servo compresses it at its automatic cap, 0.01 a / (tc w) -- fast enough: 216 spheres
    /// from nu = 0.3 are sintered and static in 17400 steps at dt = tc/50 (rve_test.cc); a
    /// prescribed rate chooses the speed explicitly.
    double precompression_rate = 0;
    double sintering_pressure = 0; ///< p_s [Pa], compression positive
    double sintering_kc = 0;       ///< particle adhesion while sintering [N/m]
    double relaxed_pressure = 0;   ///< p_r [Pa], > 0
    double relaxed_kc = 0;         ///< particle adhesion of the relaxed sample [N/m]
    double ramp_time = 0;          ///< [s] p_s -> p_r linearly; 0: at once
    /// Particle sliding friction while relaxing (NaN: the scene's); the scene's is restored for
    /// the relaxed sample (as protocols::RelaxationConfig::sliding_friction).
    double relaxed_sliding_friction = std::numeric_limits<double>::quiet_NaN();
    protocols::StaticCriterion until;
  };

  struct PreparationOutcome
  {
    protocols::StageOutcome precompression, sinter, relax;
    SystemState sintered, relaxed;
  };

  /// Puts the three normal stresses of the cell under stress control at `pressure` (compression
  /// positive), and the shears under stress control at zero (`shear`) or strain control at L = 0.
  void servo_isotropic(System &system, double pressure, bool shear);

  /// Prepares the periodic `system` in place (it ends relaxed, with adhesion relaxed_kc).
  /// Throws std::invalid_argument for a walled system or bad settings.
  PreparationOutcome prepare_periodic_sample(System &system, const PreparationSettings &settings,
                                             protocols::Recorder *recorder = nullptr);
} // namespace fe2dem::dem::rve
