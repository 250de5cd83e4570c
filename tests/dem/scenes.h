#pragma once
// Small scenes shared by the DEM tests.
#include "dem/system.h"

#include <gtest/gtest.h>

#include <vector>

namespace fe2dem::dem::test
{
  inline constexpr double kRadius = 1e-3;  // [m]
  inline constexpr double kDensity = 2000; // [kg/m^3]

  inline double sphere_mass(double a = kRadius)
  {
    return kDensity * 4.0 / 3.0 * M_PI * a * a * a;
  }

  /// Linear spring (k1 = k^_2 = k), optional viscosity, no friction.
  inline ContactParameters linear_law(double k, double gamma = 0)
  {
    ContactParameters p;
    p.k1 = p.k2_max = k;
    p.gamma = gamma;
    return p;
  }

  /// Luding's law with k1 = ratio * k^_2.
  inline ContactParameters luding_law(double k2, double ratio, double kc, double phi_f)
  {
    ContactParameters p;
    p.k2_max = k2;
    p.k1 = ratio * k2;
    p.kc = kc;
    p.phi_f = phi_f;
    return p;
  }

  inline SimulationSettings settings(double dt, bool track_energy = false)
  {
    SimulationSettings s;
    s.time_step = dt;
    s.track_energy = track_energy;
    return s;
  }

  /// Two equal spheres on the x axis, just touching, approaching head-on at relative speed v.
  inline System head_on_pair(const ContactParameters &p, double v, const SimulationSettings &s)
  {
    Particles P;
    P.add(Vec3(-kRadius, 0, 0), kRadius, kDensity, Vec3(0.5 * v, 0, 0));
    P.add(Vec3(kRadius, 0, 0), kRadius, kDensity, Vec3(-0.5 * v, 0, 0));
    Box box;
    box.lower = Vec3::Constant(-10 * kRadius);
    box.upper = Vec3::Constant(10 * kRadius);
    return System(std::move(P), box, {}, p, s);
  }
  inline System head_on_pair(const ContactParameters &p, double v, double dt)
  {
    return head_on_pair(p, v, settings(dt));
  }

  /// A floor wall at z = 0 with the given law.
  inline Wall floor_wall(const ContactParameters &p)
  {
    Wall w;
    w.axis = 2;
    w.side = 1;
    w.contact = p;
    return w;
  }

  /// Runs until the pair has separated (after touching) or max_steps; returns the steps taken.
  inline std::uint64_t run_until_separated(System &s, std::uint64_t max_steps)
  {
    bool touched = false;
    for (std::uint64_t n = 0; n < max_steps; ++n)
    {
      s.step(false);
      const bool touching = s.neighbours().pairs.history.touching.at(0) != 0;
      touched |= touching;
      if (touched && !touching)
        return n + 1;
    }
    return max_steps;
  }
} // namespace fe2dem::dem::test

#include "dem/generate.h"
#include "dem/observables.h"

namespace fe2dem::dem::test
{
  /// A simple cubic lattice of n^3 equal spheres with spacing s in a cubic periodic cell.
  inline Particles cubic_lattice(int n, double s, double a, double jitter, std::uint64_t seed)
  {
    Random rng(seed);
    Particles P;
    for (int x = 0; x < n; ++x)
      for (int y = 0; y < n; ++y)
        for (int z = 0; z < n; ++z)
        {
          const Vec3 j(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
          P.add(s * (Vec3(x, y, z) + Vec3::Constant(0.5)) + jitter * s * j, a, kDensity);
        }
    return P;
  }

  /// A cubic cell of edge `edge` sheared in x-y at 200/s with z held at 1e5 Pa by the servo.
  inline PeriodicCell sheared_servo_cell(double edge)
  {
    PeriodicCell cell = PeriodicCell::box(Vec3::Constant(edge));
    cell.control.velocity_gradient(0, 1) = 200;
    cell.control.stress_controlled(2, 2) = true;
    cell.control.target_stress(2, 2) = 1e5;
    return cell;
  }

  /// Luding's law with adhesion and sliding friction (the periodic tests' frictional law).
  inline ContactParameters frictional_luding_law()
  {
    ContactParameters law = luding_law(1e4, 0.5, 2e3, 0.05);
    law.sliding = {3e3, 1e-3, 0.5};
    return law;
  }

  /// Random loose packing (solid fraction 0.3, radii 1 mm +- 10 %) in a cube with six walls.
  struct PackingScene
  {
    Particles particles;
    Box box;
    std::vector<Wall> walls;
  };

  inline PackingScene loose_packing(std::size_t n, const ContactParameters &wall_law,
                                    std::uint64_t seed = 7)
  {
    PackingSpec spec;
    spec.count = n;
    spec.radii = {kRadius, 0.1 * kRadius, 2};
    spec.density = kDensity;
    spec.seed = seed;
    spec.solid_fraction = 0.3;
    PackingScene scene;
    scene.box.upper = Vec3::Ones();
    scene.particles = generate_random_packing(spec, scene.box);
    scene.walls = box_walls(wall_law, scene.box);
    return scene;
  }

  /// All six walls servo-controlled to `pressure`; steps with background damping until static
  /// (kinetic below 1e-6 of the stored energy) or max_steps.
  inline void compress_to(System &s, double pressure, std::uint64_t max_steps)
  {
    for (Wall &w : s.walls())
    {
      w.programme.control = WallControl::stress;
      w.programme.target_stress = pressure;
    }
    for (std::uint64_t n = 0; n < max_steps; ++n)
    {
      const bool check = n % 500 == 499;
      s.step(check);
      if (check)
      {
        const Observables o = observe(s);
        if (o.kinetic + o.rotational < 1e-6 * o.stored_normal && o.stored_normal > 0)
          break;
      }
    }
  }

  /// Two runs that must agree bit for bit: cell, stress, broken contacts, coordination, and every
  /// particle's position, velocity and spin.
  inline void expect_same_trajectory(const System &a, const System &b)
  {
    EXPECT_EQ(a.cell().H, b.cell().H);
    EXPECT_EQ(a.stress(), b.stress());
    EXPECT_EQ(a.broken_contacts(), b.broken_contacts());
    EXPECT_EQ(a.contacts_per_particle(), b.contacts_per_particle());
    for (std::size_t p = 0; p < a.particles().size(); ++p)
    {
      ASSERT_EQ(a.particles().position[p], b.particles().position[p]) << p;
      ASSERT_EQ(a.particles().velocity[p], b.particles().velocity[p]) << p;
      ASSERT_EQ(a.particles().spin[p], b.particles().spin[p]) << p;
    }
  }
} // namespace fe2dem::dem::test
