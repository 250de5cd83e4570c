#include "stage.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fe2dem::dem::protocols
{
  double wall_stress(const System &system, const Wall &wall)
  {
    return wall.normal_force / system.box().wall_area(system.walls(), wall);
  }

  bool is_static(const System &system, const Observables &o, const StaticCriterion &c,
                 std::string *why)
  {
    const double elastic = o.stored_normal + o.stored_springs;
    const double moving = o.kinetic + o.rotational;
    std::ostringstream s;
    bool ok = elastic > 0 && moving < c.energy_ratio * elastic;
    if (!ok)
      s << "(K+R)/E = " << (elastic > 0 ? moving / elastic : INFINITY) << " >= " << c.energy_ratio;
    for (const Wall &w : system.walls())
      if (w.programme.control == WallControl::stress)
      {
        const double target = w.programme.target_stress, have = wall_stress(system, w);
        if (!(std::abs(have - target) <= c.stress_tolerance * std::abs(target)))
        {
          if (ok)
            s << "wall " << w.name() << " carries " << have << " Pa, target " << target;
          ok = false;
        }
      }
    if (system.periodic() && system.cell().control.any_stress_control())
    {
      // off-diagonal targets are often zero: the error is measured against the largest target
      const CellControl &control = system.cell().control;
      const Mat3 stress = system.stress();
      double scale = 0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          if (control.stress_controlled(i, j))
            scale = std::max(scale, std::abs(control.target_stress(i, j)));
      for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j)
        {
          const double have = 0.5 * (stress(i, j) + stress(j, i));
          if (control.stress_controlled(i, j) &&
              !(std::abs(have - control.target_stress(i, j)) <= c.stress_tolerance * scale))
          {
            if (ok)
              s << "cell stress (" << i << "," << j << ") is " << have << " Pa, target "
                << control.target_stress(i, j);
            ok = false;
          }
        }
    }
    if (why)
      *why = s.str();
    return ok;
  }

  StageOutcome run_until_static(System &system, const StaticCriterion &c, const StageRow &info,
                                std::uint64_t output_interval, Recorder *recorder)
  {
    StageOutcome out;
    system.evaluate_forces(true);
    out.last = observe(system);
    if (recorder)
      recorder->row(system, out.last, info);
    const std::uint64_t check = std::max<std::uint64_t>(1, c.check_interval);
    for (std::uint64_t n = 1; n <= c.max_steps; ++n)
    {
      const bool row = output_interval > 0 && n % output_interval == 0;
      const bool test = n % check == 0 || n == c.max_steps;
      system.step(row || test);
      out.steps = n;
      if (row || test)
        out.last = observe(system);
      if (test && is_static(system, out.last, c))
      {
        out.converged = true;
        break;
      }
      if (row && recorder && n < c.max_steps)
        recorder->row(system, out.last, info);
    }
    if (recorder)
      recorder->row(system, out.last, info);
    return out;
  }

  void servo_all_walls(System &system, double pressure)
  {
    for (Wall &w : system.walls())
    {
      w.programme.control = WallControl::stress;
      w.programme.target_stress = pressure;
      w.start_position = w.position;
      w.start_time = system.time();
    }
  }
} // namespace fe2dem::dem::protocols
