// The periodic RVE material point: sample preparation in a periodic cell, increments under strain
// and mixed control, tangents, commit/rollback and save/load.
#include "dem/generate.h"
#include "dem/io/state_file.h"
#include "dem/observables.h"
#include "dem/rve/contact_stiffness.h"
#include "dem/rve/material_point.h"
#include "dem/rve/preparation.h"
#include "study_scene.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace fe2dem::dem;
using namespace fe2dem::dem::rve;
using fe2dem::dem::test::kRelaxedPressure;
using fe2dem::dem::test::kSigma0;
using fe2dem::dem::test::kStudyRadius;
using fe2dem::dem::test::kWeakKc;
using fe2dem::dem::test::study_pair_law;

namespace
{
  constexpr std::size_t kCount = 216;
  constexpr double kPeriodicSinterPressure = 1e-2 * kSigma0; // p_s of the paper

  SimulationSettings study_settings(const Particles &P, const ContactParameters &law,
                                    bool track_energy = false)
  {
    SimulationSettings s;
    s.background_damping = 5e-5;      // gamma_b / gamma = 1
    s.background_spin_damping = 2e-4; // gamma_br / gamma = 4
    s.time_step = 0.02 * shortest_contact_time(P, law, {}).tc;
    s.skin = 0.2 * P.min_radius();
    s.track_energy = track_energy;
    return s;
  }

  /// kCount loose spheres (solid fraction 0.3) of the study in a periodic cube.
  System periodic_gas(double solid_fraction = 0.3)
  {
    PackingSpec spec;
    spec.count = kCount;
    spec.radii = {kStudyRadius, 0.1 * kStudyRadius, 2};
    spec.density = 2000;
    spec.seed = 1;
    spec.solid_fraction = solid_fraction;
    PeriodicCell cell;
    Particles P = generate_periodic_packing(spec, cell);
    const SimulationSettings s = study_settings(P, study_pair_law());
    return System(std::move(P), cell, study_pair_law(), s);
  }

  PreparationSettings study_preparation()
  {
    PreparationSettings p;
    p.sintering_pressure = kPeriodicSinterPressure;
    p.relaxed_pressure = kRelaxedPressure;
    p.relaxed_kc = kWeakKc;
    p.ramp_time = 2e-7;
    p.until = fe2dem::dem::test::study_static();
    return p;
  }

  struct PreparedRve
  {
    RveScene scene; ///< relaxed, adhesion k^_2/5
    SystemState sintered, relaxed;
    Observables after_sintering, after_relaxation;
    bool converged = false;
  };

  /// The periodic sample, prepared once per test program and cached in the test temporary folder
  /// (under this build's stamp, like study_scene.h) for the other test processes.
  const PreparedRve &prepared_rve()
  {
    static const PreparedRve p = []
    {
      PreparedRve r;
      System system = periodic_gas();
      const auto built = std::filesystem::last_write_time("/proc/self/exe").time_since_epoch();
      const std::string dir =
          ::testing::TempDir() + "fe2dem_rve_sample_" + std::to_string(built.count()) + "/";
      const auto measured = [&system](const SystemState &s)
      {
        system.restore(s);
        system.evaluate_forces(true);
        return observe(system);
      };
      if (std::filesystem::exists(dir + "relaxed.h5"))
      {
        r.sintered = io::load_state(dir + "sintered.h5");
        r.relaxed = io::load_state(dir + "relaxed.h5");
        r.converged = true; // saved only when converged
      }
      else
      {
        const PreparationOutcome o = prepare_periodic_sample(system, study_preparation());
        r.sintered = o.sintered;
        r.relaxed = o.relaxed;
        r.converged = o.sinter.converged && o.relax.converged;
        std::printf("preparation: sintering %llu steps, relaxation %llu steps\n",
                    (unsigned long long)o.sinter.steps, (unsigned long long)o.relax.steps);
        if (r.converged)
          try // a cache only; each process writes under its own name, renamed into place
          {
            std::filesystem::create_directories(dir);
            const std::string tag = "." + std::to_string(::getpid());
            for (auto [name, state] :
                 {std::pair{"sintered.h5", &r.sintered}, {"relaxed.h5", &r.relaxed}})
            {
              io::save_state(dir + name + tag, *state);
              std::filesystem::rename(dir + name + tag, dir + name);
            }
          }
          catch (const std::exception &)
          {
          }
      }
      r.after_sintering = measured(r.sintered);
      system.set_pair_adhesion(kWeakKc);
      r.after_relaxation = measured(r.relaxed);
      r.scene = RveScene::of(system);
      return r;
    }();
    return p;
  }

  MaterialPoint prepared_point()
  {
    return MaterialPoint(prepared_rve().scene, prepared_rve().relaxed);
  }

  /// Bitwise equality of everything that evolves (positions, velocities, spins, forces, cell,
  /// contact list and history).
  void expect_same_state(const SystemState &a, const SystemState &b)
  {
    ASSERT_EQ(a.particles.size(), b.particles.size());
    EXPECT_EQ(a.particles.position, b.particles.position);
    EXPECT_EQ(a.particles.velocity, b.particles.velocity);
    EXPECT_EQ(a.particles.spin, b.particles.spin);
    EXPECT_EQ(a.particles.force, b.particles.force);
    EXPECT_EQ(a.particles.torque, b.particles.torque);
    EXPECT_EQ(a.cell, b.cell);
    EXPECT_EQ(a.contact_moment, b.contact_moment);
    EXPECT_EQ(a.neighbours.pairs.i, b.neighbours.pairs.i);
    EXPECT_EQ(a.neighbours.pairs.j, b.neighbours.pairs.j);
    EXPECT_EQ(a.neighbours.pairs.image, b.neighbours.pairs.image);
    EXPECT_EQ(a.neighbours.pairs.history.touching, b.neighbours.pairs.history.touching);
    EXPECT_EQ(a.neighbours.pairs.history.delta_max, b.neighbours.pairs.history.delta_max);
    EXPECT_EQ(a.neighbours.pairs.history.xi_t, b.neighbours.pairs.history.xi_t);
    EXPECT_EQ(a.neighbours.pairs.history.xi_r, b.neighbours.pairs.history.xi_r);
    EXPECT_EQ(a.neighbours.pairs.history.xi_o, b.neighbours.pairs.history.xi_o);
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.broken_contacts, b.broken_contacts);
  }

  /// Uniaxial stress along x: the axial strain prescribed, the other five stress components held
  /// at the relaxed pressure (compression: a tension-positive target of -p_r).
  LoadSettings uniaxial_stress(std::uint64_t steps)
  {
    LoadSettings l;
    l.steps = steps;
    l.stress_controlled.setConstant(true);
    l.stress_controlled(0, 0) = false;
    l.target_stress = -kRelaxedPressure * Mat3::Identity();
    l.target_stress(0, 0) = 0;
    return l;
  }
} // namespace

TEST(RveGenerate, PeriodicPackingHasNoOverlapAcrossTheBoundary)
{
  PackingSpec spec;
  spec.count = 300;
  spec.radii = {1.0, 0.1, 2};
  spec.density = 1;
  spec.solid_fraction = 0.3;
  PeriodicCell cell;
  const Particles P = generate_periodic_packing(spec, cell);
  ASSERT_EQ(P.size(), 300u);
  EXPECT_NEAR(P.total_volume() / cell.volume(), 0.3, 1e-12);
  std::size_t near_boundary = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
  {
    const Vec3 s = cell.scaled(P.position[i]);
    EXPECT_TRUE((s.array() >= 0).all() && (s.array() < 1).all());
    near_boundary += (s.array() * cell.H(0, 0) < P.radius[i]).any() ? 1 : 0;
    // every image of every other sphere, not only the minimum one
    for (std::size_t j = 0; j < i; ++j)
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
          for (int c = -1; c <= 1; ++c)
            EXPECT_GE((P.position[i] - P.position[j] +
                       cell.shift({std::int8_t(a), std::int8_t(b), std::int8_t(c)}))
                          .norm(),
                      P.radius[i] + P.radius[j]);
  }
  EXPECT_GT(near_boundary, 0u); // spheres do cross the faces: the images were needed
}

TEST(RvePreparation, SinteredAndRelaxedSamplesAreStaticAtTheirPressures)
{
  const PreparedRve &p = prepared_rve();
  ASSERT_TRUE(p.converged);
  const Observables &s = p.after_sintering, &r = p.after_relaxation;
  std::printf("periodic %zu spheres: after sintering nu %.4f C %.3f (paper 0.676, 7.17); after "
              "relaxation nu %.4f C %.3f (paper 0.63, 6.09)\n",
              kCount, s.solid_fraction, s.coordination, r.solid_fraction, r.coordination);
  // the static criterion's 2 % on each normal stress; the shears are strain-controlled (L = 0),
  // and a small cell of fixed shape keeps a residual shear stress (reported, not asserted)
  for (auto [o, pressure] : {std::pair{&s, kPeriodicSinterPressure}, {&r, kRelaxedPressure}})
  {
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(o->stress(i, i), pressure, 0.02 * pressure) << i;
    std::printf("  largest shear stress / pressure %.3f\n",
                std::max({std::abs(o->stress(0, 1)), std::abs(o->stress(0, 2)),
                          std::abs(o->stress(1, 2))}) /
                    pressure);
  }
  // a jammed packing: beyond random loose packing, below the densest random one, at least
  // isostatic (C = 4 for frictional spheres) also once relaxed
  EXPECT_GT(s.solid_fraction, 0.55);
  EXPECT_LT(s.solid_fraction, 0.70);
  EXPECT_GE(r.coordination, 4.0);
  // relaxation unloads: the sample expands and loses contacts
  EXPECT_LT(r.solid_fraction, s.solid_fraction);
  EXPECT_LT(r.coordination, s.coordination);
}
