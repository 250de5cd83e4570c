#include "uniaxial.h"

#include "stage_order.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fe2dem::dem::protocols
{
  namespace
  {
    struct AxialWalls
    {
      Wall *fixed = nullptr, *moving = nullptr;
    };

    AxialWalls axial_walls(std::vector<Wall> &walls, int axis)
    {
      AxialWalls a;
      for (Wall &w : walls)
        if (w.axis == axis)
          (w.side > 0 ? a.fixed : a.moving) = &w;
      return a;
    }

    /// Fires each threshold of `at` (sorted) once when |eps| passes it.
    struct StrainMarks
    {
      std::vector<double> at;
      std::size_t next = 0;
      bool due(double eps)
      {
        if (next < at.size() && std::abs(eps) >= at[next] - 1e-12)
        {
          while (next < at.size() && std::abs(eps) >= at[next] - 1e-12)
            ++next;
          return true;
        }
        return false;
      }
    };
  } // namespace

  double axial_strain(const System &system, int axis)
  {
    const Wall *lo = nullptr, *hi = nullptr;
    for (const Wall &w : system.walls())
      if (w.axis == axis)
        (w.side > 0 ? lo : hi) = &w;
    const double L0 = hi->start_position - lo->position, L = hi->position - lo->position;
    return (L0 - L) / L0;
  }

  UniaxialOutcome load_uniaxially(System &system, const UniaxialConfig &c, Recorder *recorder)
  {
    if (c.axis < 0 || c.axis > 2)
      throw std::invalid_argument("the loading axis must be 0, 1 or 2 (x, y, z)");
    if (!(c.end_strain > 0) || !(c.period > 0) || !(c.lateral_stress > 0))
      throw std::invalid_argument(
          "uniaxial loading needs End strain > 0, Period > 0 and Lateral stress > 0");
    if (c.plane_strain_axis == c.axis || c.plane_strain_axis < -1 || c.plane_strain_axis > 2)
      throw std::invalid_argument("the plane strain axis must be a lateral axis, or -1 (none)");
    AxialWalls ax = axial_walls(system.walls(), c.axis);
    if (!ax.fixed || !ax.moving || system.walls().size() != 6)
      throw std::invalid_argument("uniaxial loading needs the six walls of the box");
    system.set_protocol_stage(uniaxial_stage_label(c));
    const double sign = c.tension ? -1.0 : 1.0;

    if (!std::isnan(c.pair_kc))
      system.set_pair_adhesion(c.pair_kc);
    for (std::size_t w = 0; w < system.walls().size(); ++w)
      if (!std::isnan(c.axial_wall_kc) && system.walls()[w].axis == c.axis)
        system.set_wall_adhesion(w, c.axial_wall_kc);
    ax = axial_walls(system.walls(), c.axis);
    if (!c.resume)
      for (Wall &w : system.walls())
      {
        w.start_position = w.position;
        w.start_time = system.time();
      }
    // Programmes are not part of a saved state: set them on resuming too.
    const double L0 = ax.moving->start_position - ax.fixed->position;
    for (Wall &w : system.walls())
      if (w.axis != c.axis && w.axis != c.plane_strain_axis)
        w.programme = {WallControl::stress,  0, 0, 0, c.lateral_stress, w.programme.servo_damping,
                       w.programme.max_speed};
      else
        w.programme.control = WallControl::fixed;
    ax.moving->programme.control = WallControl::cosine;
    ax.moving->programme.amplitude = sign * c.end_strain * L0;
    ax.moving->programme.period = c.period;
    const double t0 = ax.moving->start_time;
    const double dt = system.settings().time_step;
    const double t_end = t0 + 0.5 * c.period;

    UniaxialOutcome out;
    HealingSchedule healing(c.healing);
    DamageMonitor damage(c.damage_window, c.initial_stiffness_window);
    auto sorted = [](std::vector<double> v)
    {
      std::sort(v.begin(), v.end());
      return v;
    };
    StrainMarks snaps{sorted(c.snapshot_strains)}, saves{sorted(c.save_strains)};
    const std::vector<std::uint64_t> initial_contacts = touching_pairs(system);

    double eps = axial_strain(system, c.axis);
    // marks already passed (a resumed stage) do not fire again
    snaps.due(eps);
    saves.due(eps);
    double next_row = std::abs(eps);
    auto info = [&]() { return StageRow{"uniaxial", eps, system.pair_contact().kc}; };
    auto record = [&](const Observables &o)
    {
      const double s = o.stress(c.axis, c.axis);
      if (sign * s > sign * out.peak_stress)
      {
        out.peak_stress = s;
        out.peak_strain = eps;
      }
      out.last = o;
      if (recorder)
        recorder->row(system, o, info());
      next_row = std::abs(eps) + c.row_strain_interval;
    };
    // A fresh stage records its starting point. A resumed one does not re-evaluate forces (that
    // would change the velocities' force history and break exact continuation): its starting
    // row is the one recorded where the state was saved.
    if (!c.resume)
    {
      system.evaluate_forces(true);
      record(observe(system));
    }
    healing.update(system, {eps, system.time() - t0, &damage});

    auto crosses = [](const StrainMarks &m, double reach)
    { return m.next < m.at.size() && reach >= m.at[m.next] - 1e-12; };
    std::uint64_t n = 0;
    bool recorded_last = !c.resume;
    while (system.time() < t_end - 0.5 * dt && std::abs(eps) < c.end_strain &&
           (c.max_steps == 0 || n < c.max_steps))
    {
      // Steps are measured only where a row, snapshot or saved state is due; the strain this
      // step reaches is predicted with a margin from the wall's speed.
      const double reach = std::abs(eps) + 1.5 * std::abs(ax.moving->velocity) * dt / L0 + 1e-15;
      const bool measure = reach >= next_row || crosses(snaps, reach) || crosses(saves, reach);
      system.step(measure);
      ++n;
      eps = axial_strain(system, c.axis);
      const double axial_wall_stress =
          0.5 * (wall_stress(system, *ax.moving) + wall_stress(system, *ax.fixed));
      damage.update(sign * eps, sign * axial_wall_stress, system.broken_contacts(),
                    std::max<std::size_t>(1, system.last_tally().touching));
      const bool snap = snaps.due(eps), save = saves.due(eps);
      recorded_last = false;
      if (measure && (std::abs(eps) >= next_row || snap || save))
        record(observe(system)), recorded_last = true;
      else if (snap || save) // the prediction missed: measure now
      {
        system.evaluate_forces(true);
        record(observe(system)), recorded_last = true;
      }
      if (snap && recorder)
        recorder->snapshot(system, info());
      if (save && recorder)
        recorder->save_state(system, info());
      // after the row: a state saved here is the weak sample just before its healing
      healing.update(system, {eps, system.time() - t0, &damage});
    }
    if (!recorded_last)
    {
      system.evaluate_forces(true);
      record(observe(system));
    }
    out.steps = n;
    out.converged = std::abs(eps) >= c.end_strain - 1e-9 ||
                    system.time() >= t_end - 0.5 * system.settings().time_step;
    out.initial_stiffness = damage.initial_stiffness();
    out.healing = healing.records();
    out.lost_contacts = lost_contact_profile(system, initial_contacts, c.axis, 10);
    return out;
  }
} // namespace fe2dem::dem::protocols
