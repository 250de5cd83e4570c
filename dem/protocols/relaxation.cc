#include "relaxation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace fe2dem::dem::protocols
{
  StageOutcome relax(System &system, const RelaxationConfig &c, Recorder *recorder)
  {
    if (!(c.pressure > 0))
      throw std::invalid_argument("the relaxed wall pressure must be > 0 (a small value such as "
                                  "1e-5 sigma0 stands for \"virtually zero\")");
    if (!(c.ramp_time >= 0))
      throw std::invalid_argument("the relaxation ramp time must be >= 0");
    system.set_pair_adhesion(c.pair_kc);
    system.set_protocol_stage("relax");
    const ContactTable scene_laws = system.pair_laws(); // friction comes back after unloading
    if (!std::isnan(c.sliding_friction))
      system.set_pair_sliding_friction(c.sliding_friction);
    std::vector<double> start;
    for (const Wall &w : system.walls())
      start.push_back(w.programme.control == WallControl::stress ? w.programme.target_stress
                                                                 : wall_stress(system, w));
    servo_all_walls(system, c.pressure);
    const StageRow info{"relax", NAN, c.pair_kc};
    const double t0 = system.time(), dt = system.settings().time_step;
    std::uint64_t n = 0;
    if (c.ramp_time > 0 && recorder)
    {
      system.evaluate_forces(true);
      recorder->row(system, observe(system), info);
    }
    while (system.time() - t0 < c.ramp_time - 0.5 * dt)
    {
      const double f = std::min(1.0, (system.time() + dt - t0) / c.ramp_time);
      for (std::size_t w = 0; w < system.walls().size(); ++w)
        system.walls()[w].programme.target_stress = start[w] + f * (c.pressure - start[w]);
      ++n;
      const bool row = c.output_interval > 0 && n % c.output_interval == 0;
      system.step(row);
      if (row && recorder)
        recorder->row(system, observe(system), info);
    }
    for (Wall &w : system.walls())
      w.programme.target_stress = c.pressure;
    StageOutcome out =
        run_until_static(system, c.until, {"relax", NAN, c.pair_kc}, c.output_interval, recorder);
    out.steps += n;
    system.set_pair_laws(scene_laws);
    return out;
  }
} // namespace fe2dem::dem::protocols
