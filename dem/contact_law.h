#pragma once
// A contact law composed at compile time from parts, each of which may be absent (the
// MercuryDPM idea of normal x friction x adhesion species): Luding's plastic-adhesive normal
// law or a linear spring, optional normal viscosity, and three optional spring-dashpot-sliders
// (sliding, rolling, torsion). An absent part is not evaluated at all.
#include "contact_history.h"
#include "contact_parameters.h"
#include "contact_tally.h"
#include "kernel_law.h"
#include "normal_luding.h"
#include "slider.h"

#include <algorithm>

namespace fe2dem::dem
{
  /// Bit set of compiled-in effects; kMeasure adds the stress/energy tally.
  inline constexpr unsigned kPlastic = 1, kViscous = 2, kSliding = 4, kRolling = 8, kTorsion = 16,
                            kMeasure = 32, kLocalAdhesion = 64, kAllEffectBits = 128;

  inline unsigned effect_bits(const Effects &e, bool measure)
  {
    return (e.plastic ? kPlastic : 0) | (e.viscous ? kViscous : 0) | (e.sliding ? kSliding : 0) |
           (e.rolling ? kRolling : 0) | (e.torsion ? kTorsion : 0) | (measure ? kMeasure : 0) |
           (e.local_adhesion ? kLocalAdhesion : 0);
  }

  /// Kinematics of one touching contact, seen from particle i (j is the other particle or a wall).
  struct ContactGeometry
  {
    Vec3 n;              ///< unit normal, from j towards i
    double delta;        ///< overlap > 0
    double inv_R;        ///< curvature 1/a_i + 1/a_j (1/a_i for a wall); plastic
    double R;            ///< reduced radius a_i a_j/(a_i + a_j), a_i for a wall; torsion
    double arm_i, arm_j; ///< centre-to-contact-point distances (arm_j = 0 for a wall); sliding
    double R_roll;       ///< reduced radius of the arms; rolling
    Vec3 dv;             ///< v_i - v_j (v_j: the wall's velocity)
    Vec3 w_i, w_j;       ///< spins (w_j = 0 for a wall); only read by friction modes
    // read when measuring only:
    bool fresh;        ///< not touching at the previous step
    Vec3 step;         ///< relative displacement of the centres over the step, dt (v_i - v_j)
    Vec3 n_prev;       ///< normal at the step's start
    double delta_prev; ///< overlap at the step's start
  };

  struct ContactResponse
  {
    Vec3 force_i;  ///< on i; -force_i acts on j
    Vec3 torque_i; ///< on i
    Vec3 torque_j; ///< on j
  };

  template <unsigned Bits>
  struct ContactLaw
  {
    static constexpr bool plastic = Bits & kPlastic;
    static constexpr bool viscous = Bits & kViscous;
    static constexpr bool sliding = Bits & kSliding;
    static constexpr bool rolling = Bits & kRolling;
    static constexpr bool torsion = Bits & kTorsion;
    static constexpr bool measure = Bits & kMeasure;
    static constexpr bool local = (Bits & kLocalAdhesion) && plastic;
    static constexpr bool friction = sliding || rolling || torsion;

    const ContactParameters &p;
    const double inv_delta_max_star_per_curvature;

    explicit ContactLaw(const KernelLaw &law)
        : p(law.p)
        , inv_delta_max_star_per_curvature(law.inv_delta_max_star_per_curvature)
    {
    }

    /// 1/delta_max* of a contact of curvature inv_R.
    double inv_delta_max_star(double inv_R) const
    {
      return inv_delta_max_star_per_curvature * inv_R;
    }

    /// The history arrays this law uses, taken once per loop: through the vectors every contact
    /// would reload them (its stores, of bytes too, may alias the vectors' pointers).
    struct HistoryArrays
    {
      std::uint8_t *touching;
      double *delta_max;
      Vec3 *xi_t, *xi_r;
      double *xi_o, *kc;

      /// The entries of contact c (no run-time test of the effects).
      HistoryRef at(std::size_t c) const
      {
        return {plastic ? &delta_max[c] : nullptr, sliding ? &xi_t[c] : nullptr,
                rolling ? &xi_r[c] : nullptr, torsion ? &xi_o[c] : nullptr,
                local ? &kc[c] : nullptr};
      }
    };
    static HistoryArrays history_arrays(ContactHistory &h)
    {
      return {h.touching.data(), h.delta_max.data(), h.xi_t.data(),
              h.xi_r.data(),     h.xi_o.data(),      h.kc.data()};
    }

    /// The adhesion of this contact: its own with local adhesion, the law's otherwise.
    double kc(const HistoryRef &h) const
    {
      if constexpr (local)
        return *h.kc;
      else
        return p.kc;
    }

    FE2DEM_ALWAYS_INLINE ContactResponse evaluate(const ContactGeometry &g, const HistoryRef &h,
                                                  double dt, ContactTally &tally) const
    {
      const Vec3 &n = g.n;
      const double vn = -g.dv.dot(n); // approach speed (spin adds nothing along n)

      double f_hys;
      [[maybe_unused]] double f_prev = 0; // the hysteretic force at the step's start
      if constexpr (plastic)
      {
        const double inv_d_star = inv_delta_max_star(g.inv_R);
        if constexpr (measure)
        {
          // the law at the start's overlap with the start's history reproduces that force
          double delta_max_before = *h.delta_max;
          if (!g.fresh)
            f_prev =
                luding_force(p.k1, p.k2_max, kc(h), inv_d_star, g.delta_prev, delta_max_before).f;
        }
        f_hys = luding_force(p.k1, p.k2_max, kc(h), inv_d_star, g.delta, *h.delta_max).f;
        if constexpr (measure)
          tally.stored_normal +=
              luding_stored_energy(p.k1, p.k2_max, inv_d_star, g.delta, *h.delta_max);
      }
      else
      {
        f_hys = p.k2_max * g.delta;
        if constexpr (measure)
        {
          f_prev = g.fresh ? 0.0 : p.k2_max * g.delta_prev;
          tally.stored_normal += 0.5 * p.k2_max * g.delta * g.delta;
        }
      }
      double f_n = f_hys;
      if constexpr (viscous)
        f_n += p.gamma * vn;
      // Work over the step with the trapezoidal rule that velocity Verlet applies to the
      // particles (no force at the start of a contact that was open then).
      [[maybe_unused]] const double weight = g.fresh ? 0.5 : 1.0;
      if constexpr (measure)
      {
        tally.work_normal -= 0.5 * (f_prev * g.n_prev.dot(g.step) + f_hys * n.dot(g.step));
        if constexpr (viscous)
          tally.viscous += weight * p.gamma * vn * vn * dt;
      }

      ContactResponse r{f_n * n, Vec3::Zero(), Vec3::Zero()};
      if constexpr (friction)
      {
        // Coulomb limit measured from the adhesive line: mu (f_n + kc delta)
        const double f_ref = std::max(0.0, f_n + kc(h) * g.delta);
        bool slipped;
        if constexpr (sliding)
        {
          // the spins' sum evaluated first (Eigen does so anyway): a cross product of an
          // expression was not inlined in the rolling kernels (a call per contact)
          const Vec3 arm_spin = g.arm_i * g.w_i + g.arm_j * g.w_j;
          const Vec3 v = g.dv + n.cross(arm_spin);
          const Vec3 vt = v + vn * n;
          Vec3 xi = *h.xi_t; // a local: stored once, not after each update
          project_spring(xi, n);
          const Vec3 ft = slider_force(p.sliding, p.sliding.mu * f_ref, vt, dt, xi, slipped);
          *h.xi_t = xi;
          const Vec3 nxf = n.cross(ft);
          r.force_i += ft;
          r.torque_i -= g.arm_i * nxf;
          r.torque_j -= g.arm_j * nxf;
          if constexpr (measure)
            tally_slider(p.sliding, ft, vt, *h.xi_t, dt, weight, slipped, tally.work_sliding,
                         tally.stored_sliding, tally.viscous);
        }
        if constexpr (rolling)
        {
          const Vec3 relative_spin = g.w_i - g.w_j;
          const Vec3 vr = -g.R_roll * n.cross(relative_spin);
          Vec3 xi = *h.xi_r;
          project_spring(xi, n);
          const Vec3 fr = slider_force(p.rolling, p.rolling.mu * f_ref, vr, dt, xi, slipped);
          *h.xi_r = xi;
          const Vec3 q = g.R_roll * n.cross(fr);
          r.torque_i += q;
          r.torque_j -= q;
          if constexpr (measure)
            tally_slider(p.rolling, fr, vr, *h.xi_r, dt, weight, slipped, tally.work_rolling,
                         tally.stored_rolling, tally.viscous);
        }
        if constexpr (torsion)
        {
          const double vo = g.R * n.dot(g.w_i - g.w_j);
          const double fo = slider_force(p.torsion, p.torsion.mu * f_ref, vo, dt, *h.xi_o, slipped);
          r.torque_i += (g.R * fo) * n;
          r.torque_j -= (g.R * fo) * n;
          if constexpr (measure)
            tally_slider(p.torsion, fo, vo, *h.xi_o, dt, weight, slipped, tally.work_torsion,
                         tally.stored_torsion, tally.viscous);
        }
      }
      return r;
    }

    /// A contact that opened during the step (overlap delta_prev > 0 and normal n_prev at its
    /// start, centres displaced by `step`, approach speed vn, curvature inv_R): the force it had
    /// at the start did half its work on the particles (trapezoidal rule).
    void tally_opening(double delta_prev, double n_prev_dot_step, double vn, double inv_R,
                       const HistoryRef &h, double dt, ContactTally &tally) const
    {
      if (!(delta_prev > 0))
        return;
      double f_prev;
      if constexpr (plastic)
      {
        double delta_max = *h.delta_max;
        f_prev =
            luding_force(p.k1, p.k2_max, kc(h), inv_delta_max_star(inv_R), delta_prev, delta_max).f;
      }
      else
        f_prev = p.k2_max * delta_prev;
      tally.work_normal -= 0.5 * f_prev * n_prev_dot_step;
      if constexpr (viscous)
        tally.viscous += 0.5 * p.gamma * vn * vn * dt;
    }

  private:
    /// Splits the work a slider absorbs over the step into its viscous part and the part
    /// entering the spring (at the mid-step spring force while sticking: exact for the spring,
    /// k (xi_new^2 - xi_old^2)/2 with xi_new = xi_old + v dt).
    template <class T>
    static void tally_slider(const SliderParameters &s, const T &f, const T &v, const T &xi,
                             double dt, double weight, bool slipped, double &spring_work,
                             double &stored, double &viscous)
    {
      const T f_spring = f + s.gamma * v;
      spring_work -= dot(f_spring, v) * dt;
      if (!slipped)
        spring_work -= 0.5 * s.k * squared_norm(v) * dt * dt;
      viscous += weight * s.gamma * squared_norm(v) * dt;
      stored += 0.5 * s.k * squared_norm(xi);
    }
    static double dot(const Vec3 &a, const Vec3 &b) { return a.dot(b); }
    static double dot(double a, double b) { return a * b; }
  };
} // namespace fe2dem::dem
