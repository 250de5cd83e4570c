// Binary collisions against the analytic results of contact-model.md.
#include "dem/contact_law.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace fe2dem::dem;
using namespace fe2dem::dem::test;

namespace
{
  double relative_speed(const System &s)
  {
    return s.particles().velocity[1][0] - s.particles().velocity[0][0];
  }
} // namespace

TEST(LinearCollision, ContactTimeAndRestitution)
{
  const double k = 1e3, gamma = 2e-3, v = 0.1;
  const double m_ij = 0.5 * sphere_mass();
  const double eta = gamma / (2 * m_ij);
  const double omega = std::sqrt(k / m_ij - eta * eta);
  const double tc = M_PI / omega;
  const double dt = tc / 2000;
  System s = head_on_pair(linear_law(k, gamma), v, dt);
  const std::uint64_t steps = run_until_separated(s, 10000);
  // The contact starts at step 1 (touching at t = 0) and opens within the last step.
  EXPECT_NEAR(steps * dt, tc, 2 * dt);
  EXPECT_NEAR(relative_speed(s) / v, std::exp(-eta * tc), 2e-4);
}

namespace
{
  /// Elasto-plastic impact without viscosity: k1 = k^_2/5, kc = 0.4 k^_2 (a set for which
  /// chi = 0.69 and 1.1 stick while chi = 0.34 and 1.37 bounce).
  constexpr double k2 = 1e3, ratio = 0.2, kc_ratio = 0.4, phi_f = 0.05;

  double expected_e_squared(double chi)
  {
    const double k1 = ratio * k2, kc = kc_ratio * k2;
    if (chi <= 1)
    {
      const double k2c = k1 + (k2 - k1) * chi;
      return k1 / k2c - kc * (k2c - k1) * (k2c - k1) / (k1 * k2c * (k2c + kc));
    }
    return 1 - (1 - k1 / k2) / (chi * chi) -
           kc * (k2 - k1) * (k2 - k1) / (k1 * k2 * (k2 + kc)) / (chi * chi);
  }

  /// Impact speed for a given chi = v / (omega_1 delta_max*).
  double impact_speed(double chi)
  {
    const double m_ij = 0.5 * sphere_mass();
    const double k1 = ratio * k2;
    const double d_star = luding_delta_max_star(k1, k2, phi_f, 0.5 * kRadius);
    return chi * std::sqrt(k1 / m_ij) * d_star;
  }

  System impact(double chi)
  {
    const double m_ij = 0.5 * sphere_mass();
    const double dt = M_PI / std::sqrt(std::max(k2, kc_ratio * k2) / m_ij) / 4000;
    return head_on_pair(luding_law(k2, ratio, kc_ratio * k2, phi_f), impact_speed(chi), dt);
  }
} // namespace

class PlasticImpact : public testing::TestWithParam<double>
{
};

// e^2 > 0: the pair separates with the analytic restitution; e^2 < 0: adhesion holds it.
TEST_P(PlasticImpact, RestitutionOrStickingAsAnalytic)
{
  const double chi = GetParam(), e_squared = expected_e_squared(chi);
  ASSERT_EQ(e_squared < 0, chi == 0.69 || chi == 1.1) << "the parameter set must make these stick";
  System s = impact(chi);
  const std::uint64_t steps = run_until_separated(s, 200000);
  if (e_squared > 0)
  {
    ASSERT_LT(steps, 200000u) << "the pair should have separated";
    EXPECT_NEAR(relative_speed(s) / impact_speed(chi), std::sqrt(e_squared), 5e-4);
  }
  else
  {
    EXPECT_EQ(steps, 200000u) << "the pair separated after " << steps << " steps";
    EXPECT_EQ(s.neighbours().pairs.history.touching.at(0), 1);
  }
}

// 0.34 and 1.37 bounce, 0.69 and 1.1 stick (contact-model.md)
INSTANTIATE_TEST_SUITE_P(Chi, PlasticImpact, testing::Values(0.34, 0.69, 1.1, 1.37));

TEST(WallImpact, LinearRestitutionUsesParticleMass)
{
  const double k = 1e3, gamma = 2e-3, v = 0.1;
  const double m = sphere_mass();
  const double eta = gamma / (2 * m);
  const double tc = M_PI / std::sqrt(k / m - eta * eta);
  Particles P;
  P.add(Vec3(0, 0, kRadius), kRadius, kDensity, Vec3(0, 0, -v));
  Box box;
  box.upper = Vec3::Constant(1);
  System s(std::move(P), box, {floor_wall(linear_law(k, gamma))}, linear_law(k),
           settings(tc / 2000));
  std::uint64_t n = 0;
  for (; n < 10000 && s.particles().position[0][2] <= kRadius * (1 + 1e-12); ++n)
    s.step(false);
  EXPECT_NEAR(n * s.settings().time_step, tc, 2 * s.settings().time_step);
  EXPECT_NEAR(s.particles().velocity[0][2] / v, std::exp(-eta * tc), 2e-4);
}

// Each parameter of the law is refused outside the range where the law is defined: phi_f is a
// share of the reduced diameter (0: no plasticity), k1 <= k2, no negative stiffness or viscosity.
TEST(ContactParameters, EachParameterRefusedOutsideItsRange)
{
  const ContactParameters good = luding_law(1e3, 0.5, 100, 0.05);
  EXPECT_NO_THROW(good.check("test"));
  auto refused = [](ContactParameters p, const char *expected)
  {
    try
    {
      p.check("particle contact");
    }
    catch (const std::invalid_argument &e)
    {
      return std::string(e.what()).find(expected) != std::string::npos;
    }
    return false;
  };
  for (double phi_f : {1.0, 1.5, -0.1})
  {
    ContactParameters p = good;
    p.phi_f = phi_f;
    EXPECT_TRUE(refused(p, "plasticity depth phi_f")) << phi_f;
  }
  ContactParameters p = good;
  p.phi_f = 0.999;
  EXPECT_NO_THROW(p.check("test"));
  p = good;
  p.k1 = 2e3;
  EXPECT_TRUE(refused(p, "0 < k1 <= k2"));
  p = good;
  p.k2_max = 0;
  EXPECT_TRUE(refused(p, "k2 must be > 0"));
  p = good;
  p.gamma = -1;
  EXPECT_TRUE(refused(p, "kc and gamma must be >= 0"));
  p = good;
  p.sliding = {1e3, 0, -0.1};
  EXPECT_TRUE(refused(p, "sliding stiffness, viscosity and friction must be >= 0"));
  p = good;
  p.rolling = {0, 0.1, 0.5};
  EXPECT_TRUE(refused(p, "rolling friction mu > 0 needs a spring stiffness > 0"));
}

TEST(ContactParameters, AdhesionNeedsThePlasticLawAndARefusedChangeLeavesTheWall)
{
  // a linear spring (k1 = k2) has no delta_max to measure the adhesive branch from: kc > 0 there
  // would be ignored silently, so scenes and later changes are refused with the cause
  ContactParameters linear = linear_law(1e3);
  linear.kc = 10;
  EXPECT_THROW(linear.check("test"), std::invalid_argument);
  try
  {
    linear.check("wall z-");
  }
  catch (const std::invalid_argument &e)
  {
    EXPECT_NE(std::string(e.what()).find("wall z-: adhesion kc > 0 needs the plastic normal law"),
              std::string::npos)
        << e.what();
  }
  Particles P;
  P.add(Vec3(0, 0, 2 * kRadius), kRadius, kDensity);
  Box box;
  box.upper = Vec3::Constant(1);
  System s(std::move(P), box, {floor_wall(linear_law(1e3))}, luding_law(1e3, 0.5, 0, 0.05),
           settings(1e-9));
  EXPECT_THROW(s.set_wall_adhesion(0, 10), std::invalid_argument);
  EXPECT_EQ(s.walls()[0].contact.kc, 0);
  s.set_pair_adhesion(10); // the pairs' law is plastic
  EXPECT_EQ(s.pair_contact().kc, 10);
}
