#include "preparation.h"

#include "../observables.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fe2dem::dem::rve
{
  void servo_isotropic(System &system, double pressure, bool shear)
  {
    CellControl &c = system.cell().control;
    c.velocity_gradient.setZero();
    c.stress_controlled = Eigen::Matrix<bool, 3, 3>::Identity();
    if (shear)
      c.stress_controlled.setConstant(true);
    c.target_stress = pressure * Mat3::Identity();
  }

  namespace
  {
    /// Isotropic strain-rate compression until the mean stress reaches `pressure`.
    protocols::StageOutcome precompress(System &system, double rate, double pressure,
                                        std::uint64_t max_steps)
    {
      system.cell().control = CellControl::strain_rate(-rate * Mat3::Identity());
      protocols::StageOutcome out;
      for (out.steps = 1; out.steps <= max_steps; ++out.steps)
      {
        system.step(true);
        if (system.stress().trace() / 3 >= pressure)
        {
          out.converged = true;
          break;
        }
      }
      out.last = observe(system);
      return out;
    }
  } // namespace

  PreparationOutcome prepare_periodic_sample(System &system, const PreparationSettings &s,
                                             protocols::Recorder *recorder)
  {
    if (!system.periodic())
      throw std::invalid_argument("periodic sample preparation needs a periodic system");
    if (!(s.sintering_pressure > 0) || !(s.relaxed_pressure > 0) || !(s.ramp_time >= 0) ||
        !(s.precompression_rate >= 0))
      throw std::invalid_argument("periodic sample preparation: the pressures must be > 0, the "
                                  "ramp time and the precompression rate >= 0");
    PreparationOutcome out;
    system.set_pair_adhesion(s.sintering_kc);
    if (s.precompression_rate > 0)
      out.precompression =
          precompress(system, s.precompression_rate, s.sintering_pressure, s.until.max_steps);

    servo_isotropic(system, s.sintering_pressure, false);
    out.sinter =
        protocols::run_until_static(system, s.until, {"sinter", NAN, s.sintering_kc}, 0, recorder);
    out.sintered = system.state();

    system.set_pair_adhesion(s.relaxed_kc);
    const ContactTable scene_laws = system.pair_laws(); // friction comes back after unloading
    if (!std::isnan(s.relaxed_sliding_friction))
      system.set_pair_sliding_friction(s.relaxed_sliding_friction);
    const double dt = system.settings().time_step, t0 = system.time();
    while (system.time() - t0 < s.ramp_time - 0.5 * dt)
    {
      const double f = std::min(1.0, (system.time() + dt - t0) / s.ramp_time);
      servo_isotropic(system,
                      s.sintering_pressure + f * (s.relaxed_pressure - s.sintering_pressure), true);
      system.step(false);
      ++out.relax.steps;
    }
    const std::uint64_t ramp_steps = out.relax.steps;
    servo_isotropic(system, s.relaxed_pressure, true);
    out.relax =
        protocols::run_until_static(system, s.until, {"relax", NAN, s.relaxed_kc}, 0, recorder);
    out.relax.steps += ramp_steps;
    system.set_pair_laws(scene_laws);
    out.relaxed = system.state();
    return out;
  }
} // namespace fe2dem::dem::rve
