#include "kicks.h"

#include "kernel_isa.h"

#include <algorithm>
#include <utility>

namespace fe2dem::dem
{
  namespace
  {
    template <bool Drift, bool Speed>
    [[gnu::always_inline]] inline double kick_body(Particles &P, double half, double dt)
    {
      // locals, so that the stores cannot alias them (the loop would reload them)
      const std::size_t n = P.size();
      Vec3 *const x = P.position.data(), *const v = P.velocity.data(), *const w = P.spin.data();
      const Vec3 *const f = P.force.data(), *const t = P.torque.data();
      const double *const inv_m = P.inv_mass.data(), *const inv_I = P.inv_inertia.data();
      double max_speed_sq = 0;
      for (std::size_t i = 0; i < n; ++i)
      {
        v[i] += half * inv_m[i] * f[i];
        w[i] += half * inv_I[i] * t[i];
        if constexpr (Drift)
          x[i] += dt * v[i];
        if constexpr (Speed)
          max_speed_sq = std::max(max_speed_sq, v[i].squaredNorm());
      }
      return max_speed_sq;
    }

    template <bool Drift, bool Speed>
    __attribute__((noinline)) double kick_baseline(Particles &P, double half, double dt)
    {
      return kick_body<Drift, Speed>(P, half, dt);
    }
    template <bool Drift, bool Speed>
    __attribute__((noinline)) FE2DEM_AVX2_TARGET double kick_avx2(Particles &P, double half,
                                                                  double dt)
    {
      return kick_body<Drift, Speed>(P, half, dt);
    }

    template <bool Drift, bool Speed>
    double run(Particles &P, double half, double dt, bool avx2)
    {
      return avx2 ? kick_avx2<Drift, Speed>(P, half, dt) : kick_baseline<Drift, Speed>(P, half, dt);
    }
  } // namespace

  double kick_and_drift(Particles &P, double half, double dt, bool drift, bool avx2)
  {
    return drift ? run<true, true>(P, half, dt, avx2) : run<false, true>(P, half, dt, avx2);
  }

  void kick(Particles &P, double half, bool avx2)
  {
    run<false, false>(P, half, 0, avx2);
  }
} // namespace fe2dem::dem
