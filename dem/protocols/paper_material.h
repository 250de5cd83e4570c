#pragma once
// The self-healing study's material (shared/spec/paper.md) as a preset for C++ callers (tests,
// benchmarks): Luding's law with k^_2 = 5e6 N/m, k1/k^_2 = 1/2, phi_f = 0.05, sliding/rolling/
// torsion springs k^_2/5, k^_2/10, k^_2/10 with mu = 1, 0, 0, radii 5 um +- 10 %, density 2000,
// background damping gamma_b/gamma = 1, gamma_br/gamma = 4; nearly frictionless walls, the two
// axial ones adhesive (kc = 20 k^_2). The .prm inputs in examples/ say the same in their own words.
#include "../generate.h"
#include "../stability.h"
#include "../system.h"

namespace fe2dem::dem::protocols::paper
{
  inline constexpr double kRadius = 5e-6;                    ///< mean radius a [m]
  inline constexpr double kStiffness = 5e6;                  ///< k^_2 [N/m]
  inline constexpr double kSigma0 = kStiffness / kRadius;    ///< stress unit k^_2 / a [Pa]
  inline constexpr double kRelaxedPressure = 1e-5 * kSigma0; ///< p_r
  inline constexpr double kWeakKc = kStiffness / 5;          ///< the relaxed sample's kc
  inline constexpr double kAxialWallKc = 20 * kStiffness;    ///< kc of the two axial walls

  inline ContactParameters pair_law()
  {
    ContactParameters c;
    c.k1 = 0.5 * kStiffness;
    c.k2_max = kStiffness;
    c.phi_f = 0.05;
    c.gamma = 5e-5;
    c.sliding = {0.2 * kStiffness, 1e-5, 1.0};
    c.rolling = {0.1 * kStiffness, 5e-6, 0.0};
    c.torsion = {0.1 * kStiffness, 5e-6, 0.0};
    return c;
  }

  /// Nearly frictionless walls (mu 0.01), no rolling or torsion.
  inline ContactParameters wall_law()
  {
    ContactParameters w = pair_law();
    w.sliding.mu = 0.01;
    w.rolling = w.torsion = {};
    return w;
  }

  /// The six walls of `box` with wall_law(); the two normal to `axis` hold the end layers with
  /// kc = 20 k^_2 from the sintering on (the paper: "except for the particle-wall contacts in the
  /// loading direction"), so that they follow the loading wall in tension.
  inline std::vector<Wall> walls(const Box &box, int axis = 2)
  {
    std::vector<Wall> w = box_walls(wall_law(), box);
    for (Wall &wall : w)
      if (wall.axis == axis)
        wall.contact.kc = kAxialWallKc;
    return w;
  }

  /// n spheres of the paper's radius distribution at a loose solid fraction (0.3).
  inline PackingSpec loose_packing(std::size_t n, std::uint64_t seed)
  {
    PackingSpec spec;
    spec.count = n;
    spec.radii = {kRadius, 0.1 * kRadius, 2};
    spec.density = 2000;
    spec.seed = seed;
    spec.solid_fraction = 0.3;
    return spec;
  }

  /// Damping of the paper, dt = dt_fraction * tc of these particles' pairs on `law` (the paper's
  /// choice: the adhesive axial walls' shorter tc does not set dt), skin 0.2 of the smallest
  /// radius.
  inline SimulationSettings settings(const Particles &P, const ContactParameters &law,
                                     double dt_fraction)
  {
    SimulationSettings s;
    s.background_damping = 5e-5;      // gamma_b / gamma = 1
    s.background_spin_damping = 2e-4; // gamma_br / gamma = 4
    s.time_step = dt_fraction * shortest_contact_time(P, law, {}).tc;
    s.skin = 0.2 * P.min_radius();
    return s;
  }
} // namespace fe2dem::dem::protocols::paper
