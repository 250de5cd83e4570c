#pragma once
// Luding's adhesive elasto-plastic normal law (GM08 eqs. 6-8) and its linear special case.
// Compression positive. Only the hysteretic part: viscosity is added by the caller.
//
// The force loop evaluates this law at every contact and step, so it is written without
// divisions on its common branches: the plasticity depth enters as 1/delta_max*, which is a
// law constant times the contact's curvature 1/a_i + 1/a_j (per-particle inverse radii), and
// the force on the k2 line is k2 (delta - delta_max) + k1 delta_max, which needs no delta0.
// (Divisions and square roots share one unit of the core; docs/performance.md, "Division-free".)
#include <algorithm>
#include <cmath>

namespace fe2dem::dem
{
  /// State of the k2 unloading/reloading line for a given history delta_max.
  struct LudingLine
  {
    double k2;     ///< current elastic stiffness
    double delta0; ///< plastic overlap (zero force on the k2 line)
  };

  /// delta_max* = k^_2/(k^_2 - k1) phi_f 2 R: the overlap beyond which loading is elastic.
  inline double luding_delta_max_star(double k1, double k2_max, double phi_f, double R)
  {
    return k2_max / (k2_max - k1) * phi_f * 2.0 * R;
  }

  /// 1/delta_max* per unit curvature: 1/delta_max* = this * (1/a_i + 1/a_j) for a pair, this *
  /// 1/a_i against a wall.
  inline double luding_inverse_delta_max_star_per_curvature(double k1, double k2_max, double phi_f)
  {
    return (k2_max - k1) / (2.0 * phi_f * k2_max);
  }

  /// The k2 line of history delta_max (inv_delta_max_star = 1/delta_max*).
  inline LudingLine luding_line(double k1, double k2_max, double delta_max,
                                double inv_delta_max_star)
  {
    const double k2 = k1 + (k2_max - k1) * (delta_max * inv_delta_max_star);
    return {k2, (1.0 - k1 / k2) * delta_max};
  }

  struct LudingForce
  {
    double f; ///< hysteretic force
    /// on the adhesive branch -kc delta (delta_max was re-set)
    bool adhesive;
  };

  /// Hysteretic force for overlap delta > 0; updates the history delta_max (plastic loading and
  /// the irreversible re-set on the adhesive branch). inv_delta_max_star = 1/delta_max*.
  ///
  /// On the adhesive branch delta_max is re-set so that the k2 line passes through
  /// (delta, -kc delta). Since k2 itself depends on delta_max, that is the positive root of
  /// c D^2 - c delta D - (k1 + kc) delta = 0 with c = (k^_2 - k1)/delta_max*. The closed form
  /// D = (k2 + kc)/(k2 - k1) delta of MercuryDPM holds only for a fixed k2: with the
  /// interpolated k2 its line misses the point and the next step jumps off the branch.
  inline LudingForce luding_force(double k1, double k2_max, double kc, double inv_delta_max_star,
                                  double delta, double &delta_max)
  {
    if (delta > delta_max) // plastic loading, elastic beyond delta_max*
      delta_max = delta * inv_delta_max_star < 1 ? delta : 1 / inv_delta_max_star;
    const double k2 = k1 + (k2_max - k1) * (delta_max * inv_delta_max_star);
    const double f = k2 * (delta - delta_max) + k1 * delta_max; // = k2 (delta - delta0)
    if (f < -kc * delta)
    {
      const double c = (k2_max - k1) * inv_delta_max_star;
      delta_max = 0.5 * delta + std::sqrt(0.25 * delta * delta + (k1 + kc) * delta / c);
      return {-kc * delta, true};
    }
    return {f, false};
  }

  /// Elastic energy recoverable along the current k2 line.
  inline double luding_stored_energy(double k1, double k2_max, double inv_delta_max_star,
                                     double delta, double delta_max)
  {
    const LudingLine line = luding_line(k1, k2_max, delta_max, inv_delta_max_star);
    const double e = delta - line.delta0;
    return 0.5 * line.k2 * e * e;
  }
} // namespace fe2dem::dem
