#pragma once
// The pair loop of the common laws (Luding's normal law or a linear spring, normal viscosity,
// sliding friction; walls or a periodic cell; one law or a contact's own kc) four listed pairs
// at a time: the law's arithmetic in four-wide registers (one AVX register, two SSE2 ones)
// instead of one contact's three components in a two-wide and a one-wide register.
//
// Each lane performs the IEEE operations of ContactLaw::evaluate in the same order (Eigen's dot
// products sum (x + y) + z, its cross product is the textbook one, FMA stays off), and the
// forces are added to the particles in the list's order, so the results equal the one-pair
// loop's bit for bit (tests/dem/pair_lanes_test.cc). Branches become selections: a lane
// computes both sides (a square root and a division more, in four lanes at once) and keeps its
// own. The time falls by more than the instructions do: one pair's law is a chain of dependent
// operations, four independent chains fill the core (docs/performance.md). Measuring, each
// lane's stress and energies are added to the tally in the list's order too. What the lanes do
// not cover (rolling, torsion, species) runs one pair at a time, as does the tail of the list
// (or of a thread's block).
#include "contact_law.h"
#include "neighbour_list.h"
#include "pair_arrays.h"
#include "pair_threads.h"
#include "particles.h"
#include "periodic_cell.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace fe2dem::dem::detail
{
  inline constexpr int kLanes = 4;
  /// GCC's vector extension: element-wise arithmetic on four doubles, comparisons give masks.
  using Lanes = double __attribute__((vector_size(8 * kLanes)));
  using LaneMask = std::int64_t __attribute__((vector_size(8 * kLanes)));
  using Pair = double __attribute__((vector_size(16))); ///< the x and y of one Vec3

  FE2DEM_ALWAYS_INLINE Lanes select(LaneMask m, Lanes a, Lanes b)
  {
    return m ? a : b;
  }
  FE2DEM_ALWAYS_INLINE Lanes lanes_sqrt(Lanes x)
  {
    Lanes r;
#pragma GCC unroll 4
    for (int l = 0; l < kLanes; ++l)
      r[l] = std::sqrt(x[l]);
    return r;
  }
  /// Bit l set where lane l of m is.
  FE2DEM_ALWAYS_INLINE unsigned lane_bits(LaneMask m)
  {
    return unsigned(m[0] & 1) | unsigned(m[1] & 2) | unsigned(m[2] & 4) | unsigned(m[3] & 8);
  }

  /// Four 3-vectors, one per lane.
  struct LaneVec
  {
    Lanes x, y, z;
  };
  FE2DEM_ALWAYS_INLINE LaneVec operator+(const LaneVec &a, const LaneVec &b)
  {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
  }
  FE2DEM_ALWAYS_INLINE LaneVec operator-(const LaneVec &a, const LaneVec &b)
  {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
  }
  FE2DEM_ALWAYS_INLINE LaneVec operator*(Lanes s, const LaneVec &a)
  {
    return {s * a.x, s * a.y, s * a.z};
  }
  FE2DEM_ALWAYS_INLINE LaneVec operator*(double s, const LaneVec &a)
  {
    return {s * a.x, s * a.y, s * a.z};
  }
  FE2DEM_ALWAYS_INLINE Lanes dot(const LaneVec &a, const LaneVec &b)
  {
    return (a.x * b.x + a.y * b.y) + a.z * b.z; // Eigen's order for a 3-vector
  }
  FE2DEM_ALWAYS_INLINE LaneVec cross(const LaneVec &a, const LaneVec &b)
  {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  FE2DEM_ALWAYS_INLINE LaneVec select(LaneMask m, const LaneVec &a, const LaneVec &b)
  {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
  }

  FE2DEM_ALWAYS_INLINE Pair load_pair(const double *p)
  {
    Pair r;
    std::memcpy(&r, p, sizeof r);
    return r;
  }
  FE2DEM_ALWAYS_INLINE void store_pair(double *p, Pair v)
  {
    std::memcpy(p, &v, sizeof v);
  }

  /// The vectors at p[0..3] (each three doubles) as lanes: a transpose in registers.
  FE2DEM_ALWAYS_INLINE LaneVec gather(const double *p0, const double *p1, const double *p2,
                                      const double *p3)
  {
    const Pair a = load_pair(p0), b = load_pair(p1), c = load_pair(p2), d = load_pair(p3);
    return {__builtin_shufflevector(__builtin_shufflevector(a, b, 0, 2),
                                    __builtin_shufflevector(c, d, 0, 2), 0, 1, 2, 3),
            __builtin_shufflevector(__builtin_shufflevector(a, b, 1, 3),
                                    __builtin_shufflevector(c, d, 1, 3), 0, 1, 2, 3),
            Lanes{p0[2], p1[2], p2[2], p3[2]}};
  }
  FE2DEM_ALWAYS_INLINE LaneVec gather(const Vec3 *v, const std::uint32_t *k)
  {
    return gather(v[k[0]].data(), v[k[1]].data(), v[k[2]].data(), v[k[3]].data());
  }
  FE2DEM_ALWAYS_INLINE Lanes gather(const double *v, const std::uint32_t *k)
  {
    return Lanes{v[k[0]], v[k[1]], v[k[2]], v[k[3]]};
  }

  FE2DEM_ALWAYS_INLINE Vec3 lane(const LaneVec &v, int l)
  {
    return {v.x[l], v.y[l], v.z[l]};
  }
  /// The x and y of lane l (z is v.z[l]).
  FE2DEM_ALWAYS_INLINE Pair lane_xy(const LaneVec &v, int l)
  {
    const Pair x =
        l < 2 ? __builtin_shufflevector(v.x, v.x, 0, 1) : __builtin_shufflevector(v.x, v.x, 2, 3);
    const Pair y =
        l < 2 ? __builtin_shufflevector(v.y, v.y, 0, 1) : __builtin_shufflevector(v.y, v.y, 2, 3);
    return l % 2 == 0 ? __builtin_shufflevector(x, y, 0, 2) : __builtin_shufflevector(x, y, 1, 3);
  }
  /// u += lane l of v (Eigen's element-wise sums, in the same order).
  FE2DEM_ALWAYS_INLINE void add_lane(Vec3 &u, const LaneVec &v, int l)
  {
    store_pair(u.data(), load_pair(u.data()) + lane_xy(v, l));
    u.z() += v.z[l];
  }
  FE2DEM_ALWAYS_INLINE void subtract_lane(Vec3 &u, const LaneVec &v, int l)
  {
    store_pair(u.data(), load_pair(u.data()) - lane_xy(v, l));
    u.z() -= v.z[l];
  }
  FE2DEM_ALWAYS_INLINE void store_lane(Vec3 &u, const LaneVec &v, int l)
  {
    store_pair(u.data(), lane_xy(v, l));
    u.z() = v.z[l];
  }

  /// v_i - v_j; in a periodic cell the velocities are fluctuations and the affine field adds
  /// L d (also across the boundary, where the image moves with dH/dt = L H).
  template <bool periodic>
  FE2DEM_ALWAYS_INLINE Vec3 relative_velocity(const Vec3 &v_i, const Vec3 &v_j, const Vec3 &d,
                                              [[maybe_unused]] const PeriodicCell &cell)
  {
    if constexpr (periodic)
      return v_i - v_j + cell.L.lazyProduct(d); // lazy: inlined, not a product call
    else
      return v_i - v_j;
  }

  /// relative_velocity in lanes. Eigen's lazy 3x3 product sums rows 0 and 1 as
  /// (L0 d0 + L1 d1) + L2 d2 (two rows in one register) and row 2 as L0 d0 + (L1 d1 + L2 d2).
  template <bool periodic>
  FE2DEM_ALWAYS_INLINE LaneVec relative_velocity(const LaneVec &v_i, const LaneVec &v_j,
                                                 const LaneVec &d,
                                                 [[maybe_unused]] const PeriodicCell &cell)
  {
    const LaneVec dv = v_i - v_j;
    if constexpr (!periodic)
      return dv;
    const Mat3 &L = cell.L;
    return {dv.x + ((L(0, 0) * d.x + L(0, 1) * d.y) + L(0, 2) * d.z),
            dv.y + ((L(1, 0) * d.x + L(1, 1) * d.y) + L(1, 2) * d.z),
            dv.z + (L(2, 0) * d.x + (L(2, 1) * d.y + L(2, 2) * d.z))};
  }

  /// The work of a contact that opened during the step (ContactLaw::tally_opening), from the
  /// pair's vector d, |d|^2 and touching distance.
  template <bool periodic, class Law>
  void tally_opening(const Law &law, const Vec3 &d, double r_sq, double touch, std::uint32_t i,
                     std::uint32_t j, const Particles &P, const PeriodicCell &cell,
                     const HistoryRef &h, double dt, ContactTally &tally)
  {
    const Vec3 step = dt * relative_velocity<periodic>(P.velocity[i], P.velocity[j], d, cell);
    const Vec3 d_prev = d - step;
    const double r_prev = d_prev.norm();
    const double vn = -step.dot(d) / (dt * std::sqrt(r_sq));
    law.tally_opening(touch - r_prev, d_prev.dot(step) / r_prev, vn,
                      P.inv_radius[i] + P.inv_radius[j], h, dt, tally);
  }

  template <class Law, bool periodic>
  struct PairLanes
  {
    static_assert(!Law::rolling && !Law::torsion);

    /// Pairs begin .. begin + 4k, where k is the most that fit before end; returns where the
    /// one-pair loop takes over. Buffered: each contact into its slot of `par` (pair_threads.h),
    /// else added to the particles at once.
    template <bool Buffered>
    FE2DEM_ALWAYS_INLINE static std::size_t
    run(const Law &law, PairList &list, Particles &P, [[maybe_unused]] const PeriodicCell &cell,
        double dt, [[maybe_unused]] ContactTally &tally, std::uint64_t &broken, std::size_t begin,
        std::size_t end, [[maybe_unused]] PairThreads *par)
    {
      const ContactParameters &p = law.p;
      ContactHistory &history = list.history;
      [[maybe_unused]] const auto [h, list_i, list_j, image, x, v, w, a, inv_a, f, t] =
          pair_arrays<Law>(list, P);
      std::size_t c0 = begin;
      for (; c0 + kLanes <= end; c0 += kLanes)
      {
        const std::uint32_t *i = list_i + c0, *j = list_j + c0;
        LaneVec d = gather(x, i) - gather(x, j);
        if constexpr (periodic)
          add_image_shifts(d, image + c0, cell);
        const Lanes a_i = gather(a, i), a_j = gather(a, j);
        const Lanes touch = a_i + a_j;
        const Lanes r_sq = dot(d, d);
        const unsigned apart = lane_bits(r_sq >= touch * touch);

        // the lanes apart compute garbage that is never stored
        const Lanes r = lanes_sqrt(r_sq);
        const LaneVec n = (1.0 / r) * d;
        const Lanes delta = touch - r;
        const LaneVec dv = relative_velocity<periodic>(gather(v, i), gather(v, j), d, cell);
        Lanes kc;
        if constexpr (Law::local)
          std::memcpy(&kc, h.kc + c0, sizeof kc);
        else
          kc = Lanes{} + p.kc;

        const Lanes vn = -dot(dv, n);
        const Lanes zero{};
        // measuring: the step's start, and what each lane adds to the tally (ContactLaw)
        [[maybe_unused]] LaneMask fresh;
        [[maybe_unused]] LaneVec step, n_prev;
        [[maybe_unused]] Lanes delta_prev, f_prev, stored_n, work_n, viscous_n, weight;
        if constexpr (Law::measure)
        {
          fresh = LaneMask{h.touching[c0] ? 0 : -1, h.touching[c0 + 1] ? 0 : -1,
                           h.touching[c0 + 2] ? 0 : -1, h.touching[c0 + 3] ? 0 : -1};
          step = dt * dv;
          const LaneVec d_prev = d - step;
          const Lanes r_prev = lanes_sqrt(dot(d_prev, d_prev));
          n_prev = {d_prev.x / r_prev, d_prev.y / r_prev, d_prev.z / r_prev};
          delta_prev = touch - r_prev;
          weight = select(fresh, zero + 0.5, zero + 1.0);
        }
        Lanes f_hys;
        [[maybe_unused]] Lanes delta_max;
        if constexpr (Law::plastic)
        {
          std::memcpy(&delta_max, h.delta_max + c0, sizeof delta_max);
          const Lanes inv_R = gather(inv_a, i) + gather(inv_a, j);
          const Lanes inv_d_star = law.inv_delta_max_star_per_curvature * inv_R;
          if constexpr (Law::measure)
          {
            Lanes delta_max_before = delta_max; // the start's force, from the start's history
            f_prev = select(fresh, zero, luding(p, inv_d_star, kc, delta_prev, delta_max_before));
          }
          f_hys = luding(p, inv_d_star, kc, delta, delta_max);
          if constexpr (Law::measure)
          {
            // luding_stored_energy: on the k2 line through (delta0, 0)
            const Lanes k2 = p.k1 + (p.k2_max - p.k1) * (delta_max * inv_d_star);
            const Lanes e = delta - (1.0 - p.k1 / k2) * delta_max;
            stored_n = 0.5 * k2 * e * e;
          }
        }
        else
        {
          f_hys = p.k2_max * delta;
          if constexpr (Law::measure)
          {
            f_prev = select(fresh, zero, p.k2_max * delta_prev);
            stored_n = 0.5 * p.k2_max * delta * delta;
          }
        }
        Lanes f_n = f_hys;
        if constexpr (Law::viscous)
          f_n = f_n + p.gamma * vn;
        if constexpr (Law::measure)
        {
          work_n = 0.5 * (f_prev * dot(n_prev, step) + f_hys * dot(n, step));
          if constexpr (Law::viscous)
            viscous_n = weight * p.gamma * vn * vn * dt;
        }

        LaneVec force = f_n * n;
        [[maybe_unused]] LaneVec torque_i, torque_j, xi;
        [[maybe_unused]] LaneMask slipped;
        [[maybe_unused]] Lanes work_t, work_t_stuck, viscous_t, stored_t;
        if constexpr (Law::sliding)
        {
          const Lanes f_sum = f_n + kc * delta;
          const Lanes f_ref = select(zero < f_sum, f_sum, zero); // std::max(0, f_sum)
          const Lanes arm_i = a_i - 0.5 * delta, arm_j = a_j - 0.5 * delta;
          const LaneVec arm_spin = arm_i * gather(w, i) + arm_j * gather(w, j);
          const LaneVec v_c = dv + cross(n, arm_spin);
          const LaneVec vt = v_c + vn * n;
          const Vec3 *xi_c = h.xi_t + c0;
          xi = gather(xi_c[0].data(), xi_c[1].data(), xi_c[2].data(), xi_c[3].data());
          project(xi, n);
          const LaneVec ft = slide(p.sliding, p.sliding.mu * f_ref, vt, dt, xi, slipped);
          const LaneVec nxf = cross(n, ft);
          force = force + ft;
          const LaneVec none{zero, zero, zero};
          torque_i = none - arm_i * nxf;
          torque_j = none - arm_j * nxf;
          if constexpr (Law::measure)
          {
            // ContactLaw::tally_slider
            const SliderParameters &sl = p.sliding;
            const Lanes vt_sq = dot(vt, vt);
            work_t = dot(ft + sl.gamma * vt, vt) * dt;
            work_t_stuck = 0.5 * sl.k * vt_sq * dt * dt;
            viscous_t = weight * sl.gamma * vt_sq * dt;
            stored_t = 0.5 * sl.k * dot(xi, xi);
          }
        }

        // into the particles, the history and the tally, in the list's order
#pragma GCC unroll 4
        for (int l = 0; l < kLanes; ++l)
        {
          const std::size_t c = c0 + l;
          if (apart & (1u << l))
          {
            if (h.touching[c])
            {
              if constexpr (Law::measure)
                tally_opening<periodic>(law, lane(d, l), r_sq[l], touch[l], i[l], j[l], P, cell,
                                        h.at(c), dt, tally);
              history.clear(c);
              ++broken;
            }
            continue;
          }
          h.touching[c] = 1;
          if constexpr (Law::plastic)
            h.delta_max[c] = delta_max[l];
          if constexpr (Law::sliding)
            store_lane(h.xi_t[c], xi, l);
          if constexpr (Law::measure)
          {
            tally.stored_normal += stored_n[l];
            tally.work_normal -= work_n[l];
            if constexpr (Law::viscous)
              tally.viscous += viscous_n[l];
            if constexpr (Law::sliding)
            {
              tally.work_sliding -= work_t[l];
              if (!slipped[l])
                tally.work_sliding -= work_t_stuck[l];
              tally.viscous += viscous_t[l];
              tally.stored_sliding += stored_t[l];
            }
          }
          if constexpr (Buffered)
          {
            store_lane(par->force[c], force, l);
            if constexpr (Law::sliding)
            {
              store_lane(par->torque_i[c], torque_i, l);
              store_lane(par->torque_j[c], torque_j, l);
            }
            if constexpr (Law::measure)
            {
              par->branch[c] = lane(d, l);
              ++tally.touching;
            }
            continue;
          }
          add_lane(f[i[l]], force, l);
          subtract_lane(f[j[l]], force, l);
          if constexpr (Law::sliding)
          {
            add_lane(t[i[l]], torque_i, l);
            add_lane(t[j[l]], torque_j, l);
          }
          if constexpr (Law::measure)
          {
            tally.moment += lane(force, l) * lane(d, l).transpose();
            ++tally.touching;
            if (tally.contacts_of)
            {
              ++(*tally.contacts_of)[i[l]];
              ++(*tally.contacts_of)[j[l]];
            }
          }
        }
      }
      return c0;
    }

  private:
    /// d += H image for the lanes whose pair crosses the cell's boundary (most do not).
    static void add_image_shifts(LaneVec &d, const Image *image, const PeriodicCell &cell)
    {
      for (int l = 0; l < kLanes; ++l)
      {
        const Image &s = image[l];
        if (s[0] | s[1] | s[2])
        {
          const Vec3 shift = cell.shift(s);
          d.x[l] += shift.x();
          d.y[l] += shift.y();
          d.z[l] += shift.z();
        }
      }
    }

    /// luding_force (normal_luding.h) in lanes: updates delta_max, returns the force.
    FE2DEM_ALWAYS_INLINE static Lanes luding(const ContactParameters &p, Lanes inv_d_star, Lanes kc,
                                             Lanes delta, Lanes &delta_max)
    {
      const LaneMask loading = delta > delta_max;
      delta_max =
          select(loading, select(delta * inv_d_star < 1.0, delta, 1.0 / inv_d_star), delta_max);
      const Lanes k2 = p.k1 + (p.k2_max - p.k1) * (delta_max * inv_d_star);
      const Lanes f = k2 * (delta - delta_max) + p.k1 * delta_max;
      const Lanes f_adhesive = -kc * delta;
      const LaneMask adhesive = f < f_adhesive;
      const Lanes c = (p.k2_max - p.k1) * inv_d_star;
      const Lanes reset = 0.5 * delta + lanes_sqrt(0.25 * delta * delta + (p.k1 + kc) * delta / c);
      delta_max = select(adhesive, reset, delta_max);
      return select(adhesive, f_adhesive, f);
    }

    /// project_spring (slider.h) in lanes.
    FE2DEM_ALWAYS_INLINE static void project(LaneVec &xi, const LaneVec &n)
    {
      const Lanes len_sq = dot(xi, xi);
      const LaneVec projected = xi - dot(n, xi) * n;
      const Lanes proj_sq = dot(projected, projected);
      const LaneVec rescaled =
          select(proj_sq > 0.0, lanes_sqrt(len_sq / proj_sq) * projected, projected);
      xi = select(len_sq == 0.0, xi, rescaled);
    }

    /// slider_force (slider.h) in lanes.
    FE2DEM_ALWAYS_INLINE static LaneVec slide(const SliderParameters &s, Lanes f_coulomb,
                                              const LaneVec &vt, double dt, LaneVec &xi,
                                              LaneMask &slipped)
    {
      xi = xi + dt * vt;
      const LaneVec f0 = -s.k * xi - s.gamma * vt;
      const Lanes f0_sq = dot(f0, f0);
      slipped = f0_sq > f_coulomb * f_coulomb;
      const LaneVec f = (f_coulomb / lanes_sqrt(f0_sq)) * f0;
      const LaneVec sum = f + s.gamma * vt;
      xi = select(slipped, LaneVec{-sum.x / s.k, -sum.y / s.k, -sum.z / s.k}, xi);
      return select(slipped, f, f0);
    }
  };
} // namespace fe2dem::dem::detail
