// Packings: neighbour lists against brute force, static stress against wall forces, servo
// walls, exact restart from HDF5, energy balance.
#include "dem/force_kernels.h"
#include "dem/io/state_file.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

using namespace fe2dem::dem;
using namespace fe2dem::dem::test;

namespace
{
  const double k = 1e3;
  double pair_tc()
  {
    return M_PI / std::sqrt(k / (0.5 * sphere_mass(0.8 * kRadius)));
  }

  /// Touching pairs and wall contacts found by checking every pair.
  std::set<std::pair<std::uint32_t, std::uint32_t>> brute_force_contacts(const System &s)
  {
    std::set<std::pair<std::uint32_t, std::uint32_t>> out;
    const Particles &P = s.particles();
    for (std::uint32_t i = 0; i < P.size(); ++i)
    {
      for (std::uint32_t j = i + 1; j < P.size(); ++j)
        if ((P.position[i] - P.position[j]).norm() < P.radius[i] + P.radius[j])
          out.insert({i, j});
      for (std::uint32_t w = 0; w < s.walls().size(); ++w)
      {
        const Wall &wall = s.walls()[w];
        if (wall.side * (P.position[i][wall.axis] - wall.position) < P.radius[i])
          out.insert({i, std::uint32_t(P.size()) + w});
      }
    }
    return out;
  }

  std::set<std::pair<std::uint32_t, std::uint32_t>> listed_contacts(const System &s)
  {
    std::set<std::pair<std::uint32_t, std::uint32_t>> out;
    const NeighbourList &nl = s.neighbours();
    for (std::size_t c = 0; c < nl.pairs.size(); ++c)
      if (nl.pairs.history.touching[c])
        out.insert({nl.pairs.i[c], nl.pairs.j[c]});
    for (std::uint32_t w = 0; w < nl.walls.size(); ++w)
      for (std::size_t c = 0; c < nl.walls[w].size(); ++c)
        if (nl.walls[w].history.touching[c])
          out.insert({nl.walls[w].particle[c], std::uint32_t(s.particles().size()) + w});
    return out;
  }
} // namespace

TEST(NeighbourList, ContactSetEqualsBruteForceWhileParticlesMove)
{
  // Random poly-disperse spheres in a box with overlaps, moving at random: the listed touching
  // contacts must equal the brute-force set after every step, walls included.
  PackingScene scene = loose_packing(300, linear_law(k));
  Random rng(3);
  const Vec3 lo = scene.box.lower, size = scene.box.upper - scene.box.lower;
  for (std::size_t i = 0; i < scene.particles.size(); ++i)
  {
    double a = scene.particles.radius[i];
    for (int d = 0; d < 3; ++d)
    {
      scene.particles.position[i][d] = lo[d] + a * 0.5 + (size[d] - a) * rng.uniform();
      scene.particles.velocity[i][d] = 0.5 * (2 * rng.uniform() - 1);
    }
  }
  // a dense cloud so that many pairs touch; no forces (zero-stiffness would be invalid: use a
  // tiny stiffness so that trajectories stay ballistic)
  ContactParameters soft = linear_law(1e-9);
  for (Wall &w : scene.walls)
    w.contact = soft;
  SimulationSettings s = settings(2e-5);
  System sys(std::move(scene.particles), scene.box, scene.walls, soft, s);
  std::size_t checked_contacts = 0;
  for (int n = 0; n < 300; ++n)
  {
    sys.step(false);
    const auto listed = listed_contacts(sys), brute = brute_force_contacts(sys);
    ASSERT_EQ(listed, brute) << "step " << n;
    checked_contacts += brute.size();
  }
  EXPECT_GT(sys.neighbours().builds, 3u) << "the lists must have been rebuilt during the run";
  EXPECT_GT(checked_contacts, 300u * 20);
}

namespace
{
  System compressed_packing(std::size_t n, double pressure, const ContactParameters &law,
                            bool track_energy = false, std::uint64_t seed = 7)
  {
    PackingScene scene = loose_packing(n, law, seed);
    SimulationSettings s = settings(pair_tc() / 50, track_energy);
    s.background_damping = 2e-3;
    s.background_spin_damping = 2e-3;
    System sys(std::move(scene.particles), scene.box, scene.walls, law, s);
    compress_to(sys, pressure, 200000);
    return sys;
  }
} // namespace

class StaticStress : public testing::TestWithParam<bool>
{
};

// With frictionless walls the volume-averaged stress equals each wall's force over its area;
// particle friction does not change that (wall friction would: it carries load, as in a silo).
TEST_P(StaticStress, EqualsWallForceOverArea)
{
  const double p = 2500;
  ContactParameters law = linear_law(k);
  if (GetParam())
    law.sliding = {0.2 * k, 1e-4, 0.5};
  PackingScene scene = loose_packing(200, linear_law(k));
  SimulationSettings s = settings(pair_tc() / 50);
  s.background_damping = 2e-3;
  s.background_spin_damping = 2e-3;
  System sys(std::move(scene.particles), scene.box, scene.walls, law, s);
  compress_to(sys, p, 200000);
  sys.evaluate_forces(true);
  const Observables o = observe(sys);
  ASSERT_LT(o.kinetic, 1e-6 * o.stored_normal) << "not static";
  const Box &box = sys.box();
  for (const Wall &w : sys.walls())
  {
    const double wall_stress = w.normal_force / box.wall_area(sys.walls(), w);
    EXPECT_NEAR(o.stress(w.axis, w.axis) / wall_stress, 1.0, 1e-3) << w.name();
    // the servo holds its target
    EXPECT_NEAR(wall_stress / p, 1.0, 1e-2) << w.name();
  }
  EXPECT_GT(o.coordination, 3.0);
  EXPECT_GT(o.solid_fraction, 0.5);
}

INSTANTIATE_TEST_SUITE_P(ParticleFriction, StaticStress, testing::Bool());

namespace
{
  /// Luding's law with every effect on: plasticity, adhesion, viscosity, three friction modes.
  ContactParameters every_effect_law()
  {
    ContactParameters law = luding_law(k, 0.5, 0.2 * k, 0.05);
    law.gamma = 1e-3;
    law.sliding = {0.2 * k, 1e-4, 0.5};
    law.rolling = {0.1 * k, 1e-4, 0.1};
    law.torsion = {0.1 * k, 1e-4, 0.1};
    return law;
  }
} // namespace

TEST(Restart, SavedAndLoadedStateContinuesBitIdentically)
{
  const ContactParameters law = every_effect_law();
  PackingScene scene = loose_packing(150, law);
  for (Wall &w : scene.walls)
  {
    w.programme.control = WallControl::velocity;
    w.programme.velocity = 0.02;
  }
  SimulationSettings s = settings(pair_tc() / 50, true);
  s.background_damping = 1e-3;
  auto make = [&]() { return System(scene.particles, scene.box, scene.walls, law, s); };
  System a = make();
  for (int n = 0; n < 4000; ++n)
    a.step(false);
  const std::string path = testing::TempDir() + "/restart_state.h5";
  io::save_state(path, a.state());
  System b = make();
  b.restore(io::load_state(path));
  for (int n = 0; n < 3000; ++n)
  {
    a.step(n % 100 == 0);
    b.step(n % 100 == 0);
  }
  EXPECT_GT(a.neighbours().pairs.history.touching.size(), 100u);
  for (std::size_t i = 0; i < a.particles().size(); ++i)
  {
    ASSERT_EQ(a.particles().position[i], b.particles().position[i]) << i;
    ASSERT_EQ(a.particles().spin[i], b.particles().spin[i]) << i;
  }
  EXPECT_EQ(a.ledger().normal_work, b.ledger().normal_work);
  EXPECT_EQ(a.ledger().sliding_work, b.ledger().sliding_work);
  std::remove(path.c_str());
}

TEST(Restart, CorruptOrForeignFilesAreRefusedWithTheirName)
{
  const std::string path = testing::TempDir() + "/not_a_state.h5";
  std::ofstream(path) << "this is not HDF5";
  try
  {
    io::load_state(path);
    FAIL();
  }
  catch (const std::runtime_error &e)
  {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::load_state(path + ".missing"), std::runtime_error);
  std::remove(path.c_str());
}

TEST(Effects, VanishingFrictionModesCompileToTheSameKernelAsAbsentOnes)
{
  ContactParameters with_zero_mu = luding_law(k, 0.5, 0.2 * k, 0.05);
  with_zero_mu.sliding = {0.2 * k, 1e-4, 0.5};
  with_zero_mu.rolling = {0.1 * k, 1e-4, 0.0};
  with_zero_mu.torsion = {0.1 * k, 1e-4, 0.0};
  ContactParameters without = with_zero_mu;
  without.rolling = without.torsion = SliderParameters{};
  for (bool measure : {false, true})
  {
    EXPECT_EQ(select_pair_kernel(Effects::of(with_zero_mu), measure, false, false),
              select_pair_kernel(Effects::of(without), measure, false, false));
    EXPECT_EQ(select_wall_kernel(Effects::of(with_zero_mu), measure, false),
              select_wall_kernel(Effects::of(without), measure, false));
  }
  ContactParameters rolling = with_zero_mu;
  rolling.rolling.mu = 0.1;
  EXPECT_NE(select_pair_kernel(Effects::of(rolling), false, false, false),
            select_pair_kernel(Effects::of(without), false, false, false));
}

namespace
{
  /// Continues a static packing with new settings, walls fixed, random velocities.
  System shaken(const System &dense, const ContactParameters &law, SimulationSettings s,
                double speed)
  {
    Particles P = dense.particles();
    Random rng(11);
    for (std::size_t i = 0; i < P.size(); ++i)
      for (int d = 0; d < 3; ++d)
        P.velocity[i][d] = speed * (2 * rng.uniform() - 1);
    std::vector<Wall> walls = dense.walls();
    for (Wall &w : walls)
    {
      w.programme = WallProgramme{};
      w.contact = law;
    }
    return System(std::move(P), dense.box(), walls, law, s);
  }

  double relative_residual(System &sys, std::uint64_t steps, double &scale)
  {
    for (std::uint64_t n = 0; n < steps; ++n)
      sys.step(true);
    const Observables o = observe(sys);
    scale = o.total_energy() + o.viscous + o.plastic + o.friction + o.background;
    return std::abs(o.energy_residual) / scale;
  }
} // namespace

TEST(EnergyBalance, UndampedElasticPackingConservesEnergy)
{
  const System dense = compressed_packing(200, 2500, linear_law(k));
  double scale = 0;
  SimulationSettings s = settings(pair_tc() / 50, true);
  System coarse = shaken(dense, linear_law(k), s, 0.01);
  for (Wall &w : coarse.walls()) // moving walls put work in
  {
    w.programme.control = WallControl::cosine;
    w.programme.amplitude = 0.01 * kRadius;
    w.programme.period = 1000 * s.time_step;
  }
  const double r1 = relative_residual(coarse, 4000, scale);
  s.time_step /= 2;
  System fine = shaken(dense, linear_law(k), s, 0.01);
  const double r2 = relative_residual(fine, 8000, scale);
  // round-off: the ledger applies the same trapezoidal rule as the integrator, and velocity
  // Verlet's shadow kinetic energy is exactly balanced by it
  EXPECT_LT(r1, 1e-12);
  EXPECT_LT(r2, 1e-12);
  RecordProperty("residual_dt", std::to_string(r1));
  RecordProperty("residual_dt_half", std::to_string(r2));
}

TEST(EnergyBalance, ClosesWithAllDissipationOn)
{
  const ContactParameters law = every_effect_law();
  const System dense = compressed_packing(200, 2500, linear_law(k));
  SimulationSettings s = settings(pair_tc() / 50, true);
  s.background_damping = 1e-3;
  s.background_spin_damping = 1e-3;
  s.gravity = Vec3(0, 0, -9.81);
  auto run = [&](double dt, double &dissipated)
  {
    SimulationSettings sd = s;
    sd.time_step = dt;
    System sys = shaken(dense, law, sd, 0.02);
    for (Wall &w : sys.walls())
    {
      w.programme.control = WallControl::velocity;
      w.programme.velocity = 0.005;
    }
    double scale = 0;
    relative_residual(sys, std::uint64_t(0.02 / dt), scale);
    const Observables o = observe(sys);
    dissipated = o.viscous + o.plastic + o.friction + o.background;
    EXPECT_GT(o.plastic, 0);
    EXPECT_GT(o.friction, 0);
    EXPECT_GT(o.viscous, 0);
    EXPECT_GT(o.background, 0);
    EXPECT_GT(o.work_in, 0);
    return std::abs(o.energy_residual) / dissipated;
  };
  double d1 = 0, d2 = 0;
  const double r1 = run(s.time_step, d1), r2 = run(s.time_step / 2, d2);
  // viscous forces use the mid-step velocity: first order in dt
  EXPECT_LT(r1, 1e-4);
  EXPECT_LT(r2, 0.6 * r1) << "the residual must shrink with the time step";
  RecordProperty("residual_dt", std::to_string(r1));
  RecordProperty("residual_dt_half", std::to_string(r2));
}

TEST(Materials, GeneratedParticlesGetDensitiesInTheGivenShares)
{
  PackingScene scene = loose_packing(2000, linear_law(k));
  Particles &P = scene.particles;
  assign_materials(P, {1000, 4000}, {3, 1}, 5);
  std::size_t heavy = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
  {
    const double volume = 4.0 / 3.0 * M_PI * std::pow(P.radius[i], 3);
    EXPECT_NEAR(P.mass[i] / volume, P.material[i] == 1 ? 4000 : 1000, 1e-9);
    heavy += P.material[i];
  }
  // a quarter heavy: binomial standard deviation sqrt(2000 * 3/16) = 19
  EXPECT_NEAR(double(heavy), 500, 4 * 19.4);
  EXPECT_THROW(assign_materials(P, {1000, 4000}, {1}, 5), std::invalid_argument);
}
