#include "force_kernels.h"
#include "kernel_table.h"

namespace fe2dem::dem
{
  namespace
  {
    template <unsigned Bits>
    struct WallForces
    {
      using Law = ContactLaw<Bits &(kAllEffectBits - 1)>;
      static constexpr bool species = Bits & kWallSpecies;

      static void run(const KernelLaws &laws, WallList &list, Wall &wall, Particles &P, double dt,
                      ContactTally &tally, std::uint64_t &broken)
      {
        const ContactParameters *const table = laws.laws; // a local: no reload per contact
        [[maybe_unused]] const std::uint8_t *const material = P.material.data();
        const auto law_of = [&]([[maybe_unused]] std::uint32_t i)
        {
          if constexpr (species)
            return Law{table[material[i]]};
          else
            return Law{table[0]};
        };
        ContactHistory &history = list.history;
        const Vec3 n = wall.normal();
        const Vec3 wall_velocity = wall.velocity * Vec3::Unit(wall.axis);
        double normal_force = 0;
        for (std::size_t c = 0; c < list.size(); ++c)
        {
          const std::uint32_t i = list.particle[c];
          const Law law = law_of(i);
          const double a = P.radius[i];
          const double distance = wall.side * (P.position[i][wall.axis] - wall.position);
          if (distance >= a)
          {
            if (history.touching[c])
            {
              if constexpr (Law::measure)
              {
                const double n_step = dt * (P.velocity[i] - wall_velocity).dot(n);
                law.tally_opening(a - distance + n_step, n_step, -n_step / dt, a,
                                  Law::history(history, c), dt, tally);
              }
              history.clear(c);
              ++broken;
            }
            continue;
          }
          ContactGeometry g;
          g.fresh = !history.touching[c];
          history.touching[c] = 1;
          g.n = n;
          g.delta = a - distance;
          g.R = a;
          // The contact point lies on the (rigid, flat) wall plane.
          g.arm_i = distance;
          g.arm_j = 0;
          g.R_roll = distance;
          g.dv = P.velocity[i] - wall_velocity;
          if constexpr (Law::measure)
          {
            g.step = dt * g.dv;
            g.n_prev = n;
            g.delta_prev = g.delta + n.dot(g.step);
          }
          if constexpr (Law::friction)
          {
            g.w_i = P.spin[i];
            g.w_j.setZero();
          }
          const ContactResponse r = law.evaluate(g, Law::history(history, c), dt, tally);
          P.force[i] += r.force_i;
          if constexpr (Law::friction)
            P.torque[i] += r.torque_i;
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
