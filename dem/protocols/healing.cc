#include "healing.h"

#include "../normal_luding.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fe2dem::dem::protocols
{
  HealingSchedule::HealingSchedule(std::vector<HealingEvent> events)
      : events_(std::move(events))
  {
    for (const HealingEvent &e : events_)
    {
      if (!(e.kc >= 0) || !(e.ramp >= 0))
        throw std::invalid_argument("a healing event needs kc >= 0 and ramp >= 0");
      if (e.local() && e.ramp > 0)
        throw std::invalid_argument("local healing acts at once: give it no ramp");
      if (e.where == HealingWhere::region &&
          (e.region_axis < 0 || e.region_axis > 2 || !(e.region_from < e.region_to)))
        throw std::invalid_argument("a healing region needs an axis 0, 1 or 2 and from < to");
    }
  }

  std::vector<std::uint8_t> pairs_to_heal(const System &system, const HealingEvent &e)
  {
    const PairList &pairs = system.neighbours().pairs;
    const ContactHistory &h = pairs.history;
    const Particles &P = system.particles();
    const ContactTable &laws = system.pair_laws();
    const Span span = sample_span(system, e.region_axis);
    std::vector<std::uint8_t> selected(pairs.size(), 0);
    for (std::size_t c = 0; c < pairs.size(); ++c)
    {
      const std::uint32_t i = pairs.i[c], j = pairs.j[c];
      if (e.material >= 0 && P.material[i] != e.material && P.material[j] != e.material)
        continue;
      // A pair with a law of its own keeps its adhesion, as under a global event
      // (set_pair_adhesion), unless the event names one of its materials.
      if (e.material < 0 && laws.materials() > 1 && laws.own(P.material[i], P.material[j]))
        continue;
      const ContactParameters &p =
          laws.materials() > 1 ? laws.law(P.material[i], P.material[j]) : laws.law(0, 0);
      Vec3 d = P.position[i] - P.position[j];
      if (!pairs.image.empty())
        d += system.cell().shift(pairs.image[c]);
      switch (e.where)
      {
      case HealingWhere::all:
        selected[c] = 1;
        break;
      case HealingWhere::damaged:
      {
        bool tensile = false;
        if (h.touching[c] && p.plastic())
        {
          const double inv_d_star =
              luding_inverse_delta_max_star_per_curvature(p.k1, p.k2_max, p.phi_f) *
              (P.inv_radius[i] + P.inv_radius[j]);
          const double delta = P.radius[i] + P.radius[j] - d.norm();
          double delta_max = h.delta_max[c];
          const double kc = h.kc.empty() ? p.kc : h.kc[c];
          tensile = luding_force(p.k1, p.k2_max, kc, inv_d_star, delta, delta_max).f < 0;
        }
        selected[c] = tensile || (!h.broken.empty() && h.broken[c]);
        break;
      }
      case HealingWhere::region:
      {
        // midpoint of the contact, x_j + d / 2, as a fraction of the sample (of the cell's
        // edge, wrapped, in a periodic scene)
        const Vec3 mid = P.position[j] + 0.5 * d;
        double f;
        if (system.periodic())
        {
          const double s = system.cell().scaled(mid)[e.region_axis];
          f = s - std::floor(s);
        }
        else
          f = span.fraction(mid[e.region_axis]);
        selected[c] = f >= e.region_from && f <= e.region_to;
        break;
      }
      }
    }
    return selected;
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
    const ContactHistory &h = system.neighbours().pairs.history;
    const std::size_t listed = h.size(),
                      touching = std::size_t(std::count(h.touching.begin(), h.touching.end(), 1));
    records_.push_back({s.strain, t, from, e.kc, listed, listed, touching});
    if (e.ramp > 0)
    {
      ramp_start_ = t;
      ramp_end_ = t + e.ramp;
      kc_from_ = from;
      kc_to_ = e.kc;
    }
    else if (!e.local())
      system.set_pair_adhesion(e.kc);
    else
      records_.back().healed_pairs = system.heal_pairs(e.kc, pairs_to_heal(system, e));
    return true;
  }

  HealingWhere parse_healing_where(const std::string &name)
  {
    if (name == "all")
      return HealingWhere::all;
    if (name == "damaged")
      return HealingWhere::damaged;
    if (name == "region")
      return HealingWhere::region;
    throw std::invalid_argument("unknown healing place '" + name +
                                "' (choose all, damaged or region)");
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
