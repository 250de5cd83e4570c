#pragma once
// The spring-dashpot-slider used three times (sliding, rolling, torsion; GM08 eqs. 15-20).
// T is Vec3 for sliding and rolling, double for torsion (the spring along the normal).
#include "contact_parameters.h"
#include "vec3.h"

#include <cmath>

// The force loops are instantiated for every effect set (kernel_table.h); in so large a unit the
// compiler stops inlining these small per-contact helpers on its own (a call per contact cost
// 6 % of bench-A, docs/performance.md), so they are inlined by force.
#define FE2DEM_ALWAYS_INLINE inline __attribute__((always_inline))

namespace fe2dem::dem
{
  inline double squared_norm(double x)
  {
    return x * x;
  }
  inline double squared_norm(const Vec3 &x)
  {
    return x.squaredNorm();
  }

  /// Advances the spring xi by the relative displacement of the step (v dt) and returns the
  /// mode's force at the step's end for relative velocity v and Coulomb limit f_coulomb >= 0.
  /// While sliding, the force is f_coulomb along the trial force and the spring is reset to
  /// xi = -(f + gamma v)/k, consistent with the applied force. `slipped` tells which branch ran.
  /// (Updating xi before the force matters: a force from the spring of the previous step lags
  /// the motion and pumps energy into a stuck contact.)
  template <class T>
  FE2DEM_ALWAYS_INLINE T slider_force(const SliderParameters &p, double f_coulomb, const T &v,
                                      double dt, T &xi, bool &slipped)
  {
    xi += v * dt;
    const T f0 = -p.k * xi - p.gamma * v;
    const double f0_sq = squared_norm(f0);
    slipped = f0_sq > f_coulomb * f_coulomb;
    if (!slipped)
      return f0;
    const T f = f0 * (f_coulomb / std::sqrt(f0_sq));
    xi = -(f + p.gamma * v) / p.k;
    return f;
  }

  /// Keeps a tangential spring in the contact plane of normal n without changing its length, so
  /// that a rigid rotation of the pair creates no force.
  FE2DEM_ALWAYS_INLINE void project_spring(Vec3 &xi, const Vec3 &n)
  {
    const double len_sq = xi.squaredNorm();
    if (len_sq == 0)
      return;
    xi -= n * n.dot(xi);
    const double proj_sq = xi.squaredNorm();
    if (proj_sq > 0)
      xi *= std::sqrt(len_sq / proj_sq);
  }
} // namespace fe2dem::dem
