#pragma once
// Stage 4 of the study: uniaxial compression or tension. The upper wall of the loading axis moves
// with a cosine displacement s(t) = A (1 - cos(2 pi t / T)) / 2, the lower one stays fixed, and
// the four lateral walls hold p_r (stress control), so the test is one of uniaxial stress. The
// amplitude A = end_strain * L0 is reached at t = T/2, where the stage ends. Optionally the walls
// of one lateral axis stay fixed instead (plane strain across it). Healing events
// (healing.h) fire on the way. Strain eps = (L0 - L)/L0 between the axial walls, compression
// positive; L0 at the stage's start.
#include "healing.h"
#include "stage.h"

#include <vector>

namespace fe2dem::dem::protocols
{
  struct UniaxialConfig
  {
    int axis = 2;
    bool tension = false;
    double end_strain = 0;      ///< |eps| at which the stage ends (> 0)
    double period = 0;          ///< T of the cosine [s]
    double lateral_stress = 0;  ///< p_r [Pa] on the four lateral walls (> 0)
    int plane_strain_axis = -1; ///< a lateral axis whose walls stay fixed (plane strain); -1: none
    double pair_kc = NAN;       ///< adhesion of the sample at the start (NaN: keep the system's)
    double axial_wall_kc = NAN; ///< adhesion of both axial walls (NaN: keep)
    /// Continue a uniaxial stage from a state saved during it: programmes, L0 and time origin
    /// are those of the saved walls; only the events still ahead happen.
    bool resume = false;
    std::vector<HealingEvent> healing;
    std::vector<double> snapshot_strains;   ///< |eps| of VTU snapshots
    std::vector<double> save_strains;       ///< |eps| of saved states (branch points)
    double row_strain_interval = 2.5e-4;    ///< |eps| between curve rows
    double damage_window = 5e-4;            ///< strain window of the damage indicators
    double initial_stiffness_window = 2e-3; ///< strain over which C1 is taken
    std::uint64_t max_steps = 0;            ///< 0: no limit besides T/2
  };

  struct UniaxialOutcome : StageOutcome
  {
    double peak_stress = 0, peak_strain = 0; ///< largest |sigma_axial| of the rows, signed values
    double initial_stiffness = 0;            ///< C1 = d sigma / d eps at the start [Pa]
    std::vector<HealingRecord> healing;
    std::vector<std::size_t>
        lost_contacts; ///< profile along the axis (10 bins), stage start to end
  };

  /// Axial strain of the system for the uniaxial stage's walls (L0 from the moving wall's start).
  double axial_strain(const System &system, int axis);

  UniaxialOutcome load_uniaxially(System &system, const UniaxialConfig &c, Recorder *recorder);
} // namespace fe2dem::dem::protocols
