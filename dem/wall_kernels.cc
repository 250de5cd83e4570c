#include "force_kernels.h"
#include "kernel_isa.h"
#include "kernel_table.h"

#include <utility>

namespace fe2dem::dem
{
  namespace
  {
    template <unsigned Bits>
    struct WallForces
    {
      using Law = ContactLaw<Bits &(kAllEffectBits - 1)>;
      static constexpr bool species = Bits & kWallSpecies;

      /// The kernel: its loop in the encoding laws.avx2 asks for (kernel_isa.h).
      static void run(const KernelLaws &laws, WallList &list, Wall &wall, Particles &P, double dt,
                      ContactTally &tally, std::uint64_t &broken)
      {
        if (laws.avx2)
          run_avx2(laws, list, wall, P, dt, tally, broken);
        else
          run_baseline(laws, list, wall, P, dt, tally, broken);
      }
      template <class... Args>
      __attribute__((noinline)) static void run_baseline(Args &&...args)
      {
        body(std::forward<Args>(args)...);
      }
      template <class... Args>
      __attribute__((noinline)) FE2DEM_AVX2_TARGET static void run_avx2(Args &&...args)
      {
        body(std::forward<Args>(args)...);
      }

      FE2DEM_ALWAYS_INLINE static void body(const KernelLaws &laws, WallList &list, Wall &wall,
                                            Particles &P, double dt, ContactTally &tally,
                                            std::uint64_t &broken)
      {
        const KernelLaw *const table = laws.laws; // a local: no reload per contact
        [[maybe_unused]] const std::uint8_t *const material = P.material.data();
        const auto law_of = [&]([[maybe_unused]] std::uint32_t i)
        {
          if constexpr (species)
            return Law{table[material[i]]};
          else
            return Law{table[0]};
        };
        ContactHistory &history = list.history;
        const typename Law::HistoryArrays h = Law::history_arrays(history);
        // locals, so that the force stores cannot alias them (the loop would reload them)
        const std::uint32_t *const particle = list.particle.data();
        const Vec3 *const x = P.position.data();
        const Vec3 *const v = P.velocity.data();
        [[maybe_unused]] const Vec3 *const w = P.spin.data();
        const double *const radius = P.radius.data();
        const double *const inv_radius = P.inv_radius.data();
        Vec3 *const f = P.force.data();
        [[maybe_unused]] Vec3 *const t = P.torque.data();
        const int axis = wall.axis;
        const double side = wall.side, plane = wall.position;
        const std::size_t candidates = list.size();
        const Vec3 n = wall.normal();
        const Vec3 wall_velocity = wall.velocity * Vec3::Unit(wall.axis);
        double normal_force = 0;
        for (std::size_t c = 0; c < candidates; ++c)
        {
          const std::uint32_t i = particle[c];
          const Law law = law_of(i);
          const double a = radius[i];
          const double distance = side * (x[i][axis] - plane);
          if (distance >= a)
          {
            if (h.touching[c])
            {
              if constexpr (Law::measure)
              {
                const double n_step = dt * (v[i] - wall_velocity).dot(n);
                law.tally_opening(a - distance + n_step, n_step, -n_step / dt, inv_radius[i],
                                  h.at(c), dt, tally);
              }
              history.clear(c);
              ++broken;
            }
            continue;
          }
          ContactGeometry g;
          g.fresh = !h.touching[c];
          h.touching[c] = 1;
          g.n = n;
          g.delta = a - distance;
          g.inv_R = inv_radius[i];
          g.R = a;
          // The contact point lies on the (rigid, flat) wall plane.
          g.arm_i = distance;
          g.arm_j = 0;
          g.R_roll = distance;
          g.dv = v[i] - wall_velocity;
          if constexpr (Law::measure)
          {
            g.step = dt * g.dv;
            g.n_prev = n;
            g.delta_prev = g.delta + n.dot(g.step);
          }
          if constexpr (Law::friction)
          {
            g.w_i = w[i];
            g.w_j.setZero();
          }
          const ContactResponse r = law.evaluate(g, h.at(c), dt, tally);
          f[i] += r.force_i;
          if constexpr (Law::friction)
            t[i] += r.torque_i;
          normal_force += r.force_i.dot(n);
          if constexpr (Law::measure)
          {
            tally.moment += r.force_i * (distance * n).transpose();
            ++tally.wall_touching;
            if (tally.contacts_of)
              ++(*tally.contacts_of)[i];
          }
        }
        wall.normal_force = normal_force;
      }
    };
  } // namespace

  WallKernel select_wall_kernel(const Effects &effects, bool measure, bool species)
  {
    return select_kernel<WallKernel, WallForces, kAllWallKernelBits>(effect_bits(effects, measure) |
                                                                     (species ? kWallSpecies : 0));
  }
} // namespace fe2dem::dem
