#include "healing.h"

#include <cmath>
#include <stdexcept>

namespace fe2dem::dem::protocols
{
  HealingSchedule::HealingSchedule(std::vector<HealingEvent> events) : events_(std::move(events))
  {
    for (const HealingEvent &e : events_)
      if (!(e.kc >= 0) || !(e.ramp >= 0))
        throw std::invalid_argument("a healing event needs kc >= 0 and ramp >= 0");
  }

  bool HealingSchedule::update(System &system, const LoadingState &s)
  {
    bool changed = false;
    const double t = system.time();
    if (ramping())
    {
      const double f = std::min(1.0, (t - ramp_start_) / (ramp_end_ - ramp_start_));
      system.set_pair_adhesion(kc_from_ + f * (kc_to_ - kc_from_));
      if (f >= 1.0)
      {
        ramp_start_ = ramp_end_ = 0;
        changed = true;
      }
    }
    if (next_ >= events_.size() || ramping())
      return changed;
    const HealingEvent &e = events_[next_];
    bool due = false;
    switch (e.trigger)
    {
      case HealingTrigger::strain:
        due = std::abs(s.strain) >= e.at;
        break;
      case HealingTrigger::time:
        due = s.stage_time >= e.at;
        break;
      case HealingTrigger::stiffness_loss:
        due = s.damage && s.damage->stiffness_loss() >= e.at;
        break;
      case HealingTrigger::broken_rate:
        due = s.damage && s.damage->broken_rate() >= e.at;
        break;
    }
    if (!due)
      return changed;
    ++next_;
    const double from = system.pair_contact().kc;
    records_.push_back({s.strain, t, from, e.kc});
    if (e.ramp > 0)
    {
      ramp_start_ = t;
      ramp_end_ = t + e.ramp;
      kc_from_ = from;
      kc_to_ = e.kc;
    }
    else
      system.set_pair_adhesion(e.kc);
    return true;
  }

  HealingTrigger parse_healing_trigger(const std::string &name)
  {
    if (name == "strain")
      return HealingTrigger::strain;
    if (name == "time")
      return HealingTrigger::time;
    if (name == "stiffness loss")
      return HealingTrigger::stiffness_loss;
    if (name == "broken rate")
      return HealingTrigger::broken_rate;
    throw std::invalid_argument("unknown healing trigger '" + name +
                                "' (choose strain, time, stiffness loss or broken rate)");
  }
} // namespace fe2dem::dem::protocols
