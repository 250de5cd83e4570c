// Velocity Verlet: second-order convergence, the time-step checks, divergence handling.
#include "dem/normal_luding.h"
#include "dem/observables.h"
#include "dem/stability.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace fe2dem::dem;
using namespace fe2dem::dem::test;

namespace
{
  /// A sphere oscillating on a linear floor under gravity; position error after one period.
  double oscillation_error(double steps_per_period)
  {
    const double k = 1e3, m = sphere_mass(), g = 9.81;
    const double omega = std::sqrt(k / m), period = 2 * M_PI / omega;
    const double z_eq = kRadius - m * g / k, amplitude = 0.2 * m * g / k;
    Particles P;
    P.add(Vec3(0, 0, z_eq + amplitude), kRadius, kDensity);
    Box box;
    box.upper = Vec3::Constant(1);
    SimulationSettings s = settings(period / steps_per_period);
    s.gravity = Vec3(0, 0, -g);
    System sys(std::move(P), box, {floor_wall(linear_law(k))}, linear_law(k), s);
    const int n = int(std::round(steps_per_period * 1.3));
    for (int i = 0; i < n; ++i)
      sys.step(false);
    const double exact = z_eq + amplitude * std::cos(omega * sys.time());
    return std::abs(sys.particles().position[0][2] - exact);
  }
} // namespace

TEST(VelocityVerlet, SecondOrderInTimeStep)
{
  const double e1 = oscillation_error(100), e2 = oscillation_error(200),
               e3 = oscillation_error(400);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.1);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.1);
}

TEST(TimeStep, RefusedAboveTenthOfContactTimeWithMessage)
{
  const ContactParameters p = linear_law(1e3);
  const double tc = M_PI / std::sqrt(1e3 / (0.5 * sphere_mass()));
  try
  {
    head_on_pair(p, 0.1, tc / 8);
    FAIL() << "dt = tc/8 must be refused";
  }
  catch (const std::invalid_argument &e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("tc = "), std::string::npos) << what;
    EXPECT_NE(what.find("tc/10"), std::string::npos) << what;
  }
  EXPECT_FALSE(head_on_pair(p, 0.1, tc / 20).time_step_warning().empty());
  EXPECT_TRUE(head_on_pair(p, 0.1, tc / 60).time_step_warning().empty());
}

TEST(TimeStep, ContactTimeCoversStiffestBranchAndModes)
{
  Particles P;
  P.add(Vec3(0, 0, 0), kRadius, kDensity);
  P.add(Vec3(0, 0, 3 * kRadius), 0.5 * kRadius, kDensity);
  ContactParameters p = luding_law(1e3, 0.5, 5e3, 0.05); // kc = 5 k^_2 is the stiffest
  const double m_small = sphere_mass(0.5 * kRadius);
  const ContactTime tc = shortest_contact_time(P, p, {});
  EXPECT_NEAR(tc.tc, M_PI / std::sqrt(5e3 / (0.5 * m_small)), 1e-15);
  // sliding with inertia: omega^2 = kt (2/m + 2 a^2/I) = 7 kt / m
  p.kc = 0;
  p.sliding = {800, 0, 0.5};
  EXPECT_NEAR(shortest_contact_time(P, p, {}).tc, M_PI / std::sqrt(7 * 800 / m_small), 1e-15);
}

// Critical damping gamma_c = 2 sqrt(k m_eff): below it the contact time exists, at and above it
// the scene is refused naming the viscosity and gamma_c (m_eff = m/2 for two equal spheres, m
// on a wall, k/omega^2 = m/7 for sliding between two spheres).
TEST(TimeStep, OverCriticalViscosityRefusedNamingTheLimit)
{
  const double k = 1e3, m = sphere_mass();
  Particles P;
  P.add(Vec3(0, 0, 0), kRadius, kDensity);
  P.add(Vec3(0, 0, 3 * kRadius), kRadius, kDensity);
  const double pair_critical = 2 * std::sqrt(k * m / 2), wall_critical = 2 * std::sqrt(k * m);
  auto refusal = [&](const ContactParameters &pairs, const std::vector<Wall> &walls)
  {
    try
    {
      shortest_contact_time(P, pairs, walls);
    }
    catch (const std::invalid_argument &e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(refusal(linear_law(k, 0.99 * pair_critical), {}), "");
  const std::string pair = refusal(linear_law(k, 1.01 * pair_critical), {});
  EXPECT_NE(pair.find("normal viscosity gamma"), std::string::npos) << pair;
  EXPECT_NE(pair.find("two smallest particles"), std::string::npos) << pair;
  std::ostringstream limit;
  limit << pair_critical;
  EXPECT_NE(pair.find("below " + limit.str() + " kg/s"), std::string::npos) << pair;

  // on a wall the particle's whole mass moves: a gamma above the pair's limit is fine there
  const double between = 0.5 * (pair_critical + wall_critical);
  const ContactParameters pairs = linear_law(k, 0.9 * pair_critical);
  EXPECT_EQ(refusal(pairs, {floor_wall(linear_law(k, between))}), "");
  EXPECT_NE(refusal(pairs, {floor_wall(linear_law(k, 1.01 * wall_critical))}).find("wall"),
            std::string::npos);

  ContactParameters sliding = linear_law(k);
  const double sliding_critical = 2 * k / std::sqrt(7 * k / m);
  sliding.sliding = {k, 0.99 * sliding_critical, 0.5};
  EXPECT_EQ(refusal(sliding, {}), "");
  sliding.sliding.gamma = 1.01 * sliding_critical;
  EXPECT_NE(refusal(sliding, {}).find("sliding viscosity"), std::string::npos);
}

TEST(Divergence, RunawayParticleStopsWithDiagnosticAndKeepsLastGoodState)
{
  const double k = 1e3;
  const double tc = M_PI / std::sqrt(k / (0.5 * sphere_mass()));
  System s = head_on_pair(linear_law(k), 0.01, tc / 50);
  s.set_good_state_interval(10);
  for (int i = 0; i < 25; ++i)
    s.step(false);
  const Vec3 good_position = s.state().particles.position[0];
  const std::uint64_t good_step = 20;
  s.particles().velocity[0] = Vec3(std::nan(""), 0, 0);
  try
  {
    s.step(false);
    FAIL() << "a NaN velocity must stop the run";
  }
  catch (const SimulationDiverged &e)
  {
    EXPECT_NE(std::string(e.what()).find("particle 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("step 26"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.step_count(), good_step);
  EXPECT_TRUE(s.particles().position[0].allFinite());
  EXPECT_NE(s.particles().position[0], good_position); // reset to step 20, not 25
}

// A system restored from a saved state falls back to that state, not to the scene it was built
// with; with no snapshots kept (a material point's system) the state is left to its owner.
TEST(Divergence, RestoredSystemFallsBackToTheRestoredStateAndNoSnapshotLeavesItToTheOwner)
{
  const double k = 1e3;
  const double tc = M_PI / std::sqrt(k / (0.5 * sphere_mass()));
  System run = head_on_pair(linear_law(k), 0.01, tc / 50);
  for (int i = 0; i < 30; ++i)
    run.step(false);
  const SystemState saved = run.state();

  System s = head_on_pair(linear_law(k), 0.01, tc / 50);
  s.restore(saved);
  s.step(false);
  s.particles().velocity[0] = Vec3(std::nan(""), 0, 0);
  EXPECT_THROW(s.step(false), SimulationDiverged);
  EXPECT_EQ(s.step_count(), 30u) << "back to the restored state, not to the scene's step 0";
  EXPECT_EQ(s.particles().position[0], saved.particles.position[0]);

  System owned = head_on_pair(linear_law(k), 0.01, tc / 50);
  owned.set_good_state_interval(0);
  owned.restore(saved);
  owned.step(false);
  owned.particles().velocity[0] = Vec3(std::nan(""), 0, 0);
  EXPECT_THROW(owned.step(false), SimulationDiverged);
  EXPECT_EQ(owned.step_count(), 31u) << "no snapshot: the state stays for its owner to restore";
}

TEST(HardCases, VeryStrongAdhesionIsResolvedAtTheAutomaticTimeStep)
{
  // kc = 20 k^_2 (the study's strongest healing): the adhesive branch is 20 times stiffer than
  // the elastic one. The automatic time step (2 % of tc) must take tc from kc and give the
  // analytic restitution of an impact at chi = 1.37, with the energy ledger closed.
  const double k2 = 1e3, k1 = 0.5 * k2, kc = 20 * k2, phi_f = 0.05, chi = 1.37;
  const ContactParameters p = luding_law(k2, 0.5, kc, phi_f);
  const double m_ij = 0.5 * sphere_mass();
  const double v = chi * std::sqrt(k1 / m_ij) * luding_delta_max_star(k1, k2, phi_f, 0.5 * kRadius);
  Particles P;
  P.add(Vec3(-kRadius, 0, 0), kRadius, kDensity, Vec3(0.5 * v, 0, 0));
  P.add(Vec3(kRadius, 0, 0), kRadius, kDensity, Vec3(-0.5 * v, 0, 0));
  const ContactTime tc = shortest_contact_time(P, p, {});
  EXPECT_NEAR(tc.tc, M_PI / std::sqrt(kc / m_ij), 1e-12 * tc.tc) << "tc must come from kc";
  Box box;
  box.lower = Vec3::Constant(-10 * kRadius);
  box.upper = Vec3::Constant(10 * kRadius);
  System s(std::move(P), box, {}, p, settings(0.02 * tc.tc, true));
  ASSERT_LT(run_until_separated(s, 1000000), 1000000u);
  const double e_squared = 1 - (1 - k1 / k2) / (chi * chi) -
                           kc * (k2 - k1) * (k2 - k1) / (k1 * k2 * (k2 + kc)) / (chi * chi);
  const double e = (s.particles().velocity[1][0] - s.particles().velocity[0][0]) / v;
  EXPECT_NEAR(e, std::sqrt(e_squared), 1e-3);
  s.step(true);
  const Observables o = observe(s);
  EXPECT_LT(std::abs(o.energy_residual), 1e-9 * 0.5 * m_ij * v * v);
}
