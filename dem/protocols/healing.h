#pragma once
// Stage 5 of the study: healing. At a trigger (axial strain, time in the stage, or a damage
// indicator passing a level) the adhesion kc of all particle contacts, existing and new, changes
// to a new value, either at once (the paper) or ramped linearly over a time span. The contact
// history (delta_max, springs) is kept: set_pair_adhesion only changes the parameter.
#include "damage.h"

#include <string>
#include <vector>

namespace fe2dem::dem::protocols
{
  enum class HealingTrigger
  {
    strain,         ///< |axial strain| >= at (compression or tension alike)
    time,           ///< time since the loading stage started >= at [s]
    stiffness_loss, ///< DamageMonitor::stiffness_loss() >= at (e.g. 0.5: tangent at C1/2)
    broken_rate     ///< DamageMonitor::broken_rate() >= at
  };

  /// Which contacts heal. Local healing (all but `all`) needs the scene's local adhesion and
  /// acts at once; pairs entering the lists later keep the adhesion in force before the event.
  enum class HealingWhere
  {
    all,     ///< every contact, existing and new
    damaged, ///< pairs broken since the last healing (still listed) or touching on the tensile
             ///< (adhesive, softening) branch of the normal law
    region   ///< listed pairs whose midpoint lies in a slab across region_axis
  };

  struct HealingEvent
  {
    HealingTrigger trigger = HealingTrigger::strain;
    double at = 0;
    double kc = 0;   ///< adhesion reached [N/m]
    double ramp = 0; ///< [s] time over which kc rises linearly to its new value; 0: at once
    HealingWhere where = HealingWhere::all;
    int region_axis = 2;
    double region_from = 0, region_to = 1; ///< slab bounds, fractions of the sample's extent
    /// Species: only pairs with a particle of this material heal (a healing agent's contacts;
    /// local healing, at once); -1: the pairs of the scene's law (Contact), not those with a
    /// law of their own (Contact a-b), as a global event.
    int material = -1;

    /// Acts on chosen contacts only (the system keeps a kc per contact).
    bool local() const { return where != HealingWhere::all || material >= 0; }
  };

  /// The listed pairs a local event heals (one flag per pair of system.neighbours().pairs).
  std::vector<std::uint8_t> pairs_to_heal(const System &system, const HealingEvent &e);

  /// The state a healing trigger looks at.
  struct LoadingState
  {
    double strain = 0, stage_time = 0;
    const DamageMonitor *damage = nullptr;
  };

  /// What happened, for the record.
  struct HealingRecord
  {
    double strain = 0, time = 0, kc_from = 0, kc_to = 0;
    std::size_t healed_pairs = 0, listed_pairs = 0; ///< how many of the listed pairs it raised
    std::size_t touching_pairs = 0;                 ///< contacts then
  };

  /// Fires each event once, in order of the list (an event waits for the earlier ones).
  class HealingSchedule
  {
  public:
    explicit HealingSchedule(std::vector<HealingEvent> events);
    /// Applies what is due; returns true when an event fired or a ramp ended at this call.
    bool update(System &system, const LoadingState &s);
    const std::vector<HealingRecord> &records() const { return records_; }
    bool ramping() const { return ramp_end_ > ramp_start_; }

  private:
    std::vector<HealingEvent> events_;
    std::size_t next_ = 0;
    double ramp_start_ = 0, ramp_end_ = 0, kc_from_ = 0, kc_to_ = 0;
    std::vector<HealingRecord> records_;
  };

  HealingTrigger parse_healing_trigger(const std::string &name); ///< throws naming the choices
  HealingWhere parse_healing_where(const std::string &name);     ///< throws naming the choices
} // namespace fe2dem::dem::protocols
