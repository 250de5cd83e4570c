#pragma once
// The self-healing study's scene (dem/protocols/paper_material.h) at a size the tests can afford,
// and a prepared (sintered + relaxed) sample made once per test program and shared by the tests.
#include "dem/generate.h"
#include "dem/io/state_file.h"
#include "dem/observables.h"
#include "dem/protocols/paper_material.h"
#include "dem/protocols/relaxation.h"
#include "dem/protocols/sintering.h"
#include "dem/protocols/uniaxial.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <memory>

namespace fe2dem::dem::test
{
  namespace paper = protocols::paper;
  inline constexpr double kSinterPressure = 2e-2 * paper::kSigma0; // tuned: nu = 0.676 (walls)

  /// n loose spheres (solid fraction 0.3) in the study's six walls; dt = dt_fraction * tc.
  inline System study_system(std::size_t n, double dt_fraction, std::uint64_t seed = 1,
                             const ContactParameters &pair = paper::pair_law())
  {
    Box box;
    box.upper = Vec3::Constant(1e-4);
    Particles P = generate_random_packing(paper::loose_packing(n, seed), box);
    const SimulationSettings s = paper::settings(P, pair, dt_fraction);
    return System(std::move(P), box, paper::walls(box), pair, s);
  }

  inline protocols::StaticCriterion study_static()
  {
    protocols::StaticCriterion c;
    c.energy_ratio = 1e-5;
    c.max_steps = 400000;
    return c;
  }

  struct PreparedSample
  {
    std::unique_ptr<System> system; ///< relaxed; copy its state to reuse it
    SystemState sintered, relaxed;
    protocols::StageOutcome sinter, relax;
  };

  /// The study's relaxation: kc = k^_2/5, the wall stress lowered over 2e-7 s to 1e-5 sigma0,
  /// particles frictionless while unloading (examples/paper/prepare.prm), until static.
  inline protocols::RelaxationConfig study_relaxation()
  {
    protocols::RelaxationConfig rc;
    rc.pressure = paper::kRelaxedPressure;
    rc.pair_kc = paper::kWeakKc;
    rc.ramp_time = 2e-7;
    rc.sliding_friction = 0;
    rc.until = study_static();
    return rc;
  }

  /// The folder of the sample cache `name` in the test temporary folder. It belongs to this build
  /// of the test binary: a file left by another build (other code, other format) is never read.
  inline std::string sample_cache_dir(const std::string &name)
  {
    const auto built = std::filesystem::last_write_time("/proc/self/exe").time_since_epoch();
    return ::testing::TempDir() + name + "_" + std::to_string(built.count()) + "/";
  }

  /// Saves a converged sample to `dir` (sintered.h5, relaxed.h5). A cache only: parallel test
  /// processes may write it at once, each under its own temporary name renamed into place
  /// (atomic), relaxed.h5 last; a failure leaves the next process to prepare its own.
  inline void cache_sample(const std::string &dir, const SystemState &sintered,
                           const SystemState &relaxed)
  {
    try
    {
      std::filesystem::create_directories(dir);
      const std::string tag = "." + std::to_string(::getpid());
      for (auto [name, state] : {std::pair{"sintered.h5", &sintered}, {"relaxed.h5", &relaxed}})
      {
        io::save_state(dir + name + tag, *state);
        std::filesystem::rename(dir + name + tag, dir + name);
      }
    }
    catch (const std::exception &)
    {
    }
  }

  /// 216 spheres at dt = tc/50, sintered at 2e-2 sigma0 and relaxed by study_relaxation(). Made
  /// once and saved (HDF5) in the test temporary folder, from where the other test processes load
  /// it (gtest_discover_tests runs each test in its own process). The tests of the preparation
  /// itself ask for a `fresh` one (never a stale file from another build).
  inline const PreparedSample &prepared_sample(bool fresh = false)
  {
    static PreparedSample p = [fresh]
    {
      PreparedSample s;
      s.system = std::make_unique<System>(study_system(216, 0.02));
      const std::string dir = sample_cache_dir("fe2dem_study_sample");
      if (!fresh && std::filesystem::exists(dir + "relaxed.h5"))
      {
        s.sintered = io::load_state(dir + "sintered.h5");
        s.relaxed = io::load_state(dir + "relaxed.h5");
        for (auto [state, outcome] : {std::pair{&s.sintered, &s.sinter}, {&s.relaxed, &s.relax}})
        {
          s.system->restore(*state);
          s.system->evaluate_forces(true);
          outcome->converged = true; // saved only when converged
          outcome->last = observe(*s.system);
        }
        s.system->set_pair_adhesion(paper::kWeakKc);
        return s;
      }
      protocols::SinteringConfig sc;
      sc.pressure = kSinterPressure;
      sc.until = study_static();
      s.sinter = protocols::sinter(*s.system, sc);
      s.sintered = s.system->state();
      s.relax = protocols::relax(*s.system, study_relaxation());
      s.relaxed = s.system->state();
      if (s.sinter.converged && s.relax.converged)
        cache_sample(dir, s.sintered, s.relaxed);
      return s;
    }();
    return p;
  }

  /// A system in the prepared relaxed state (kc = k^_2/5).
  inline System relaxed_copy()
  {
    System s = study_system(216, 0.02);
    s.restore(prepared_sample().relaxed);
    s.set_pair_adhesion(paper::kWeakKc);
    return s;
  }

  /// Uniaxial loading of the prepared sample: to end_strain within a cosine period scaled so
  /// that the strain rate stays the same (|eps| rate ~ 0.05 per 4e-6 s / 2).
  inline protocols::UniaxialConfig study_loading(bool tension, double end_strain)
  {
    protocols::UniaxialConfig u;
    u.tension = tension;
    u.end_strain = end_strain;
    u.period = 4e-6 * end_strain / 0.05;
    u.lateral_stress = paper::kRelaxedPressure;
    u.pair_kc = paper::kWeakKc;
    return u;
  }
} // namespace fe2dem::dem::test
