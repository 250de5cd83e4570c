// Accuracy against cost of the time step at the contact level: restitution coefficient of a
// head-on elasto-plastic impact (Luding's law, paper ratios k1/k2 = 1/2, kc/k2 = 1/5, no
// viscosity) and of a linear spring-dashpot (e = exp(-eta tc)) against their analytic values,
// for dt = tc/N. Cost is proportional to N. A benchmark-style report, not a test.
#include "dem/normal_luding.h"
#include "dem/system.h"

#include <cmath>
#include <cstdio>

using namespace fe2dem::dem;

namespace
{
  constexpr double a = 5e-6, rho = 2000, k2 = 5e6;

  System pair(const ContactParameters &p, double v, double dt)
  {
    Particles P;
    P.add(Vec3(-a, 0, 0), a, rho, Vec3(0.5 * v, 0, 0));
    P.add(Vec3(a, 0, 0), a, rho, Vec3(-0.5 * v, 0, 0));
    Box box;
    box.lower = Vec3::Constant(-10 * a);
    box.upper = Vec3::Constant(10 * a);
    SimulationSettings s;
    s.time_step = dt;
    return System(std::move(P), box, {}, p, s);
  }

  /// Steps until the pair separates; returns the relative speed after / before.
  double collide(System s, double v)
  {
    bool touched = false;
    for (int n = 0; n < 10000000; ++n)
    {
      s.step(false);
      const bool touching = s.neighbours().pairs.history.touching[0];
      touched |= touching;
      if (touched && !touching)
        return (s.particles().velocity[1][0] - s.particles().velocity[0][0]) / v;
    }
    return NAN;
  }
} // namespace

int main()
{
  const double m_ij = 0.5 * rho * 4.0 / 3.0 * M_PI * a * a * a;
  ContactParameters p;
  p.k2_max = k2;
  p.k1 = 0.5 * k2;
  p.kc = 0.2 * k2;
  p.phi_f = 0.05;
  const double chi = 0.5;
  const double d_star = luding_delta_max_star(p.k1, p.k2_max, p.phi_f, 0.5 * a);
  const double v = chi * std::sqrt(p.k1 / m_ij) * d_star;
  const double k2c = p.k1 + (k2 - p.k1) * chi;
  const double e_exact =
    std::sqrt(p.k1 / k2c - p.kc * (k2c - p.k1) * (k2c - p.k1) / (p.k1 * k2c * (k2c + p.kc)));
  const double tc = M_PI / std::sqrt(k2 / m_ij);

  ContactParameters linear;
  linear.k1 = linear.k2_max = k2;
  linear.gamma = 5e-5;
  const double eta = linear.gamma / (2 * m_ij);
  const double e_lin_exact = std::exp(-eta * M_PI / std::sqrt(k2 / m_ij - eta * eta));

  std::printf("tc = %.4g s (k2, mean pair); elasto-plastic impact chi = %.2f, e_exact = %.6f\n", tc,
              chi, e_exact);
  std::printf("%8s %14s %16s %20s\n", "dt/tc", "e (plastic)", "|e - e_exact|",
              "|e - e_exact| linear");
  for (double n : {10.0, 25.0, 50.0, 100.0, 200.0, 400.0})
  {
    const double dt = tc / n;
    const double e = collide(pair(p, v, dt), v);
    const double e_lin = collide(pair(linear, 0.1, dt), 0.1);
    std::printf("  1/%-5.0f %14.6f %16.2e %20.2e\n", n, e, std::abs(e - e_exact),
                std::abs(e_lin - e_lin_exact));
  }
  return 0;
}
