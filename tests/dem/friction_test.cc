// Sliding, rolling and torsion spring-dashpot-sliders: frequencies, Coulomb limits, spring reset
// and objectivity, against analytic values.
#include "dem/contact_law.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fe2dem::dem;
using namespace fe2dem::dem::test;

TEST(Slider, SlidingForceIsExactlyTheCoulombLimitAndSpringIsReset)
{
  SliderParameters p{100, 0.5, 0.3};
  Vec3 xi(2e-3, 1e-3, 0);
  const Vec3 v(0.01, -0.02, 0);
  bool slipped = false;
  const double fc = 0.05;
  const Vec3 f0 = -p.k * (xi + 1e-6 * v) - p.gamma * v; // trial force of the advanced spring
  const Vec3 f = slider_force(p, fc, v, 1e-6, xi, slipped);
  EXPECT_TRUE(slipped);
  EXPECT_NEAR(f.norm(), fc, 1e-15);
  EXPECT_NEAR(f.normalized().dot(f0.normalized()), 1.0, 1e-15);
  // reset: the spring now gives exactly the applied force
  EXPECT_NEAR((-p.k * xi - p.gamma * v - f).norm(), 0.0, 1e-15);
}

TEST(Slider, StickingAdvancesSpring)
{
  SliderParameters p{100, 0.0, 0.3};
  Vec3 xi(1e-4, 0, 0);
  const Vec3 v(0.01, 0.02, 0);
  bool slipped = true;
  const Vec3 f = slider_force(p, 1.0, v, 1e-3, xi, slipped);
  EXPECT_FALSE(slipped);
  EXPECT_NEAR((xi - Vec3(1e-4 + 1e-5, 2e-5, 0)).norm(), 0.0, 1e-18);
  EXPECT_NEAR((f + p.k * xi).norm(), 0.0, 1e-15) << "the force of the advanced spring";
}

TEST(Slider, RigidRotationOfAStuckPairCreatesNoForce)
{
  ContactParameters p = linear_law(1e3);
  p.sliding = {200, 0.1, 0.5};
  const KernelLaw kernel_law{p};
  const ContactLaw<kSliding> law{kernel_law};
  // a stuck pair with a loaded spring, rotating rigidly about z at Omega
  const Vec3 omega(0, 0, 30.0);
  const double a = kRadius, delta = 1e-6;
  const Vec3 d(2 * a - delta, 0, 0);
  ContactGeometry g;
  g.n = d.normalized();
  g.delta = delta;
  g.R = 0.5 * a;
  g.arm_i = g.arm_j = a - 0.5 * delta;
  g.R_roll = 0.5 * g.arm_i;
  g.dv = omega.cross(d); // v_i - v_j of the rigid motion
  g.w_i = g.w_j = omega;
  Vec3 xi(0, 2e-6, 1e-6);
  HistoryRef h{nullptr, &xi, nullptr, nullptr, nullptr};
  ContactTally tally;
  const Vec3 xi_before = xi;
  law.evaluate(g, h, 1e-6, tally);
  EXPECT_NEAR((xi - xi_before).norm(), 0.0, 1e-20) << "rigid motion must not slide";

  // the configuration rotated by 0.1 rad: the spring turns with the normal, keeping its length
  const Eigen::AngleAxisd rot(0.1, Vec3::UnitZ());
  g.n = rot * g.n;
  g.dv = omega.cross(rot * d);
  const ContactResponse r = law.evaluate(g, h, 1e-6, tally);
  EXPECT_NEAR(xi.norm(), xi_before.norm(), 1e-18);
  EXPECT_NEAR(xi.dot(g.n), 0.0, 1e-20);
  const Vec3 ft = r.force_i - r.force_i.dot(g.n) * g.n;
  EXPECT_NEAR(ft.norm(), p.sliding.k * xi_before.norm(), 1e-12);
}

namespace
{
  /// Torque magnitude after a long constant relative spin, for a law with one mode active.
  template <unsigned Bits>
  double saturated_torque(const ContactParameters &p, const Vec3 &relative_spin, double &f_n)
  {
    const KernelLaw kernel_law{p};
    const ContactLaw<Bits> law{kernel_law};
    ContactGeometry g;
    g.n = Vec3::UnitX();
    g.delta = 1e-6;
    g.R = 0.5 * kRadius;
    g.arm_i = g.arm_j = kRadius - 0.5 * g.delta;
    g.R_roll = 0.5 * g.arm_i;
    g.dv.setZero();
    g.w_i = relative_spin;
    g.w_j.setZero();
    Vec3 xi_r = Vec3::Zero();
    double xi_o = 0;
    HistoryRef h{nullptr, nullptr, &xi_r, &xi_o, nullptr};
    ContactTally tally;
    ContactResponse r{};
    for (int n = 0; n < 20000; ++n)
      r = law.evaluate(g, h, 1e-6, tally);
    f_n = r.force_i.dot(g.n);
    return r.torque_i.norm();
  }
} // namespace

TEST(Slider, RollingTorqueSaturatesAtMuRfn)
{
  ContactParameters p = linear_law(1e3);
  p.kc = 200; // the Coulomb limit is measured from the adhesive line
  p.rolling = {100, 0.0, 0.2};
  double f_n = 0;
  const double q = saturated_torque<kRolling>(p, Vec3(0, 0, 5.0), f_n);
  const double R_roll = 0.5 * (kRadius - 0.5e-6);
  EXPECT_NEAR(q, p.rolling.mu * R_roll * (f_n + p.kc * 1e-6), 1e-15);
}

TEST(Slider, TorsionTorqueSaturatesAtMuRfn)
{
  ContactParameters p = linear_law(1e3);
  p.torsion = {100, 0.0, 0.2};
  double f_n = 0;
  const double q = saturated_torque<kTorsion>(p, Vec3(5.0, 0, 0), f_n);
  EXPECT_NEAR(q, p.torsion.mu * 0.5 * kRadius * f_n, 1e-15);
}

namespace
{
  /// Sphere resting on a floor under gravity (linear law, kt = 2k/7, sticking), started either
  /// with a normal or a tangential velocity perturbation; returns the measured period.
  double resting_sphere_period(bool tangential)
  {
    const double k = 1e3, m = sphere_mass(), g = 9.81;
    ContactParameters p = linear_law(k);
    p.sliding = {2 * k / 7, 0, 10.0};
    const double omega = std::sqrt(k / m);
    Particles P;
    const double delta_eq = m * g / k;
    P.add(Vec3(0, 0, kRadius - delta_eq), kRadius, kDensity,
          tangential ? Vec3(1e-5, 0, 0) : Vec3(0, 0, 1e-5));
    Box box;
    box.upper = Vec3::Constant(1);
    SimulationSettings s = settings(2 * M_PI / omega / 2000);
    s.gravity = Vec3(0, 0, -g);
    System sys(std::move(P), box, {floor_wall(p)}, p, s);
    // normal: the centre's vertical speed; tangential: the slip speed of the contact point (the
    // centre also drifts in the rolling mode, which has no restoring force)
    auto speed = [&]()
    {
      const Particles &Q = sys.particles();
      return tangential ? Q.velocity[0][0] - kRadius * Q.spin[0][1] : Q.velocity[0][2];
    };
    // period from the first and the fifth upward zero crossing
    double previous = speed(), first = -1;
    int crossings = 0;
    for (int n = 0; n < 20000; ++n)
    {
      sys.step(false);
      const double now = speed();
      if (previous < 0 && now >= 0)
      {
        const double t = sys.time() - s.time_step * now / (now - previous);
        if (crossings == 0)
          first = t;
        if (++crossings == 5)
          return (t - first) / 4;
      }
      previous = now;
    }
    return 0;
  }
} // namespace

TEST(Slider, StickingTangentialFrequencyEqualsNormalForTwoSeventhsStiffness)
{
  const double normal = resting_sphere_period(false);
  const double tangential = resting_sphere_period(true);
  ASSERT_GT(normal, 0);
  EXPECT_NEAR(normal / (2 * M_PI * std::sqrt(sphere_mass() / 1e3)), 1.0, 1e-4);
  // the lever arm is a - delta, not a: a relative difference of order delta/a = 2e-6
  EXPECT_NEAR(tangential / normal, 1.0, 1e-4);
}

TEST(Slider, SlidingSphereDeceleratesAtMuG)
{
  const double k = 1e4, m = sphere_mass(), g = 9.81, mu = 0.3, v0 = 0.05;
  ContactParameters p = linear_law(k);
  p.sliding = {2 * k / 7, 0, mu};
  Particles P;
  P.add(Vec3(0, 0, kRadius - m * g / k), kRadius, kDensity, Vec3(v0, 0, 0));
  Box box;
  box.upper = Vec3::Constant(1);
  SimulationSettings s = settings(M_PI * std::sqrt(m / k) / 200);
  s.gravity = Vec3(0, 0, -g);
  System sys(std::move(P), box, {floor_wall(p)}, p, s);
  // while sliding: dv/dt = -mu g, d(spin)/dt = mu m g a / I; it rolls once v = a w (t = 2 v0/(7 mu
  // g))
  const double t_roll = 2 * v0 / (7 * mu * g);
  while (sys.time() < 0.5 * t_roll)
    sys.step(false);
  EXPECT_NEAR(sys.particles().velocity[0][0], v0 - mu * g * sys.time(), 1e-4 * v0);
  while (sys.time() < 2 * t_roll)
    sys.step(false);
  // Rolling at 5/7 v0; the stuck spring keeps an undamped oscillation whose slip-speed amplitude
  // is at most f_C / (m_t omega_t), m_t = 2/7 m the tangential effective mass.
  const double omega_t = std::sqrt(k / m);
  const double bound = mu * m * g / (2.0 / 7.0 * m * omega_t);
  const auto &P2 = sys.particles();
  EXPECT_NEAR(P2.velocity[0][0], 5.0 / 7.0 * v0, bound) << "rolling speed 5/7 v0";
  EXPECT_NEAR(P2.velocity[0][0] - P2.spin[0][1] * kRadius, 0, bound);
}

TEST(Slider, PairFrictionSetToZeroLeavesOnlyTheNormalForceAndNeedsTheModeToBeRaised)
{
  // Two overlapping spheres on the x axis, sliding past each other along y.
  const double k = 1e4;
  ContactParameters p = linear_law(k);
  p.sliding = {2 * k / 7, 0, 0.5};
  Particles P;
  P.add(Vec3(-0.99 * kRadius, 0, 0), kRadius, kDensity, Vec3(0, 0.01, 0));
  P.add(Vec3(0.99 * kRadius, 0, 0), kRadius, kDensity, Vec3(0, -0.01, 0));
  Box box;
  box.lower = Vec3::Constant(-10 * kRadius);
  box.upper = Vec3::Constant(10 * kRadius);
  System sys(std::move(P), box, {}, p, settings(1e-6));
  for (int n = 0; n < 20; ++n)
    sys.step(false);
  const Vec3 &f = sys.particles().force[0];
  EXPECT_GT(std::abs(f[1]), 1e-3 * std::abs(f[0])) << "sliding friction acts";
  sys.set_pair_sliding_friction(0);
  sys.step(false);
  const Vec3 &g = sys.particles().force[0];
  const Vec3 n = (sys.particles().position[0] - sys.particles().position[1]).normalized();
  EXPECT_LT((g - g.dot(n) * n).norm(), 1e-12 * g.norm()) << "only the normal force is left";
  EXPECT_EQ(sys.pair_contact().sliding.mu, 0.0);

  ContactParameters frictionless = linear_law(k);
  Particles Q;
  Q.add(Vec3(0, 0, 0), kRadius, kDensity);
  System plain(std::move(Q), box, {}, frictionless, settings(1e-6));
  EXPECT_NO_THROW(plain.set_pair_sliding_friction(0));
  EXPECT_THROW(plain.set_pair_sliding_friction(0.5), std::invalid_argument);
}
