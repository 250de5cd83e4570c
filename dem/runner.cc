#include "runner.h"

#include "io/curve_writer.h"
#include "io/particles_csv.h"
#include "io/state_file.h"
#include "io/vtu_writer.h"
#include "observables.h"
#include "progress.h"

#include <cstdio>

namespace fe2dem::dem
{
  void run(System &system, const RunPlan &plan)
  {
    const std::string dir = plan.output_dir + "/";
    io::CurveWriter curve(dir + "curve.csv", system.walls(), plan.continued, system.step_count());
    io::PvdCollection pvd(dir + "particles.pvd");
    auto snapshot = [&]()
    {
      char name[64];
      std::snprintf(name, sizeof name, "particles_%08llu.vtu",
                    (unsigned long long)system.step_count());
      io::write_particles_vtu(dir + name, system.particles(), system.contacts_per_particle());
      pvd.add(system.time(), name);
    };

    if (!plan.continued)
    {
      system.evaluate_forces(true);
      curve.write(system, observe(system));
      if (plan.snapshot_interval > 0)
        snapshot();
    }
    Progress progress("rve", plan.steps, plan.progress);
    const std::uint64_t out = plan.output_interval ? plan.output_interval : plan.steps;
    try
    {
      for (std::uint64_t s = 1; s <= plan.steps; ++s)
      {
        const bool row = s % out == 0 || s == plan.steps;
        const bool snap = plan.snapshot_interval > 0 && s % plan.snapshot_interval == 0;
        system.step(row || snap);
        if (row)
          curve.write(system, observe(system));
        if (snap)
          snapshot();
        progress.update(s);
      }
    }
    catch (const SimulationDiverged &)
    {
      io::save_state(dir + "state_last_good.h5", system.state());
      throw;
    }
    progress.finish(plan.steps);
    io::write_particles_csv(dir + "particles_final.csv", system.particles());
    io::save_state(dir + "state_final.h5", system.state());
  }
} // namespace fe2dem::dem
