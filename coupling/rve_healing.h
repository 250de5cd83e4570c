#pragma once
// Healing per quadrature point: the particle adhesion of one RVE is raised (all its contacts,
// existing and new: dem::rve::MaterialPoint::set_adhesion) once, when its trigger fires at a
// commit -- at a time for every point, or for each point once its own damage indicator passes a
// level -- and, with a healing region, only at the points inside it (fem/healing_region.h). Only
// that point changes; its neighbours heal when their own indicators say so.
#include "dem/rve/material_point.h"

#include <string>

namespace fe2dem::coupling
{
  enum class RveHealingTrigger
  {
    none,
    time,           ///< every point at the first commit with time >= Healing time
    damage,         ///< a point once its damage (contact-network stiffness loss) >= level
    broken_fraction ///< a point once its broken contacts / prepared contacts >= level
  };

  struct RveHealing
  {
    RveHealingTrigger trigger = RveHealingTrigger::none;
    double time = 0;
    double level = 0.5;
    double adhesion = 0; ///< kc [N/m] after healing
    /// Only points in this box heal: "x1, y1[, z1]; x2, y2[, z2]"; "": everywhere.
    std::string region;
  };

  /// Whether a point that has not healed yet heals at a commit at @p time in state @p v.
  inline bool healing_fires(const RveHealing &h, double time, const dem::rve::InternalVariables &v)
  {
    switch (h.trigger)
    {
    case RveHealingTrigger::none:
      return false;
    case RveHealingTrigger::time:
      return time >= h.time;
    case RveHealingTrigger::damage:
      return v.damage >= h.level;
    case RveHealingTrigger::broken_fraction:
      return v.broken_fraction >= h.level;
    }
    return false;
  }
} // namespace fe2dem::coupling
