#pragma once
// The pair force loop, compiled once per effect set: by pair_kernels.cc for the scenes of one
// law and by pair_kernels_species.cc for those with a law per pair of materials. Two units,
// because in one unit of all 512 variants GCC stops inlining the contact law into the loop
// (+26 % instructions per step of bench-A, docs/performance.md).
#include "force_kernels.h"
#include "kernel_isa.h"
#include "pair_arrays.h"
#include "pair_lanes.h"
#include "pair_threads.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fe2dem::dem::detail
{
  template <unsigned Bits>
  struct PairForces
  {
    using Law = ContactLaw<Bits &(kAllEffectBits - 1)>;
    static constexpr bool periodic = Bits & kPeriodic;
    static constexpr bool species = Bits & kSpecies;
    /// The laws pair_lanes.h evaluates four pairs at a time.
    static constexpr bool lanes = !Law::rolling && !Law::torsion && !species;

    static void run(const KernelLaws &laws, PairList &list, Particles &P, const PeriodicCell &cell,
                    double dt, ContactTally &tally, std::uint64_t &broken, PairThreads *threads)
    {
      if (!threads || threads->threads <= 1)
        pairs<false>(laws, list, P, cell, dt, tally, broken, 0, list.size(), nullptr);
      else
        run_threaded(laws, list, P, cell, dt, tally, broken, *threads);
    }

    /// pair_threads.h: the contacts into their slots on all threads, then each particle's
    /// slots in the list's order, the stress in the list's order, the energies by blocks.
    static void run_threaded(const KernelLaws &laws, PairList &list, Particles &P,
                             const PeriodicCell &cell, double dt, ContactTally &tally,
                             std::uint64_t &broken, PairThreads &par)
    {
      par.prepare(list, P.size());
      const std::size_t n = list.size(), blocks = par.block_tally.size();
#pragma omp parallel for schedule(static) num_threads(par.threads)
      for (std::size_t b = 0; b < blocks; ++b)
      {
        par.block_tally[b] = ContactTally{};
        par.block_broken[b] = 0;
        pairs<true>(laws, list, P, cell, dt, par.block_tally[b], par.block_broken[b],
                    b * PairThreads::kBlock, std::min(n, (b + 1) * PairThreads::kBlock), &par);
      }
      const std::uint8_t *touching = list.history.touching.data();
      Vec3 *f = P.force.data();
      Vec3 *t = P.torque.data();
      std::vector<std::uint32_t> *contacts_of = Law::measure ? tally.contacts_of : nullptr;
      const std::size_t particles = P.size();
#pragma omp parallel for schedule(static) num_threads(par.threads)
      for (std::size_t p = 0; p < particles; ++p)
        for (std::uint32_t e = par.first[p]; e < par.first[p + 1]; ++e)
        {
          const std::uint32_t c = par.entry[e] >> 1;
          if (!touching[c])
            continue;
          const bool is_j = par.entry[e] & 1;
          if (is_j)
            f[p] -= par.force[c];
          else
            f[p] += par.force[c];
          if constexpr (Law::friction)
            t[p] += is_j ? par.torque_j[c] : par.torque_i[c];
          if (contacts_of)
            ++(*contacts_of)[p];
        }
      for (std::size_t b = 0; b < blocks; ++b)
      {
        broken += par.block_broken[b];
        if constexpr (Law::measure)
          tally.add_energies_and_counts(par.block_tally[b]);
      }
      if constexpr (Law::measure)
        for (std::size_t c = 0; c < n; ++c)
          if (touching[c])
            tally.moment += par.force[c] * par.branch[c].transpose();
    }

    /// Pairs begin .. end, in the encoding laws.avx2 asks for (kernel_isa.h); Buffered: each
    /// contact into its slot of `par`, else added to the particles at once.
    template <bool Buffered, class... Args>
    static void pairs(const KernelLaws &laws, Args &&...args)
    {
      if (laws.avx2)
        pairs_avx2<Buffered>(laws, std::forward<Args>(args)...);
      else
        pairs_baseline<Buffered>(laws, std::forward<Args>(args)...);
    }

    // Each its own function, not grown into the threads' region (there GCC stopped inlining the
    // contact law: +30 % instructions).
    template <bool Buffered, class... Args>
    __attribute__((noinline)) static void pairs_baseline(Args &&...args)
    {
      pairs_body<Buffered>(std::forward<Args>(args)...);
    }
    template <bool Buffered, class... Args>
    __attribute__((noinline)) FE2DEM_AVX2_TARGET static void pairs_avx2(Args &&...args)
    {
      pairs_body<Buffered>(std::forward<Args>(args)...);
    }

    template <bool Buffered>
    FE2DEM_ALWAYS_INLINE static void
    pairs_body(const KernelLaws &laws, PairList &list, Particles &P,
               [[maybe_unused]] const PeriodicCell &cell, double dt, ContactTally &tally,
               std::uint64_t &broken, std::size_t begin, std::size_t end,
               [[maybe_unused]] PairThreads *par)
    {
      // locals, so that the force stores cannot alias them (the loop would reload them)
      const KernelLaw *const table = laws.laws;
      [[maybe_unused]] const std::size_t materials = laws.materials;
      [[maybe_unused]] const std::uint8_t *const material = P.material.data();
      const auto law_of = [&]([[maybe_unused]] std::uint32_t i, [[maybe_unused]] std::uint32_t j)
      {
        if constexpr (species)
          return Law{table[material[i] * materials + material[j]]};
        else
          return Law{table[0]};
      };
      ContactHistory &history = list.history;
      [[maybe_unused]] const auto [h, list_i, list_j, image, x, v, w, a, inv_a, f, t] =
          pair_arrays<Law>(list, P);
      if constexpr (lanes)
        if (laws.lanes)
          begin = PairLanes<Law, periodic>::template run<Buffered>(law_of(0, 0), list, P, cell, dt,
                                                                   tally, broken, begin, end, par);
      for (std::size_t c = begin; c < end; ++c)
      {
        const std::uint32_t i = list_i[c], j = list_j[c];
        const Law law = law_of(i, j);
        Vec3 d = x[i] - x[j];
        if constexpr (periodic)
        {
          const Image &s = image[c];
          if (s[0] | s[1] | s[2]) // most pairs lie inside the cell
            d += cell.shift(s);
        }
        const double touch = a[i] + a[j];
        const double r_sq = d.squaredNorm();
        if (r_sq >= touch * touch)
        {
          if (h.touching[c])
          {
            if constexpr (Law::measure)
              tally_opening<periodic>(law, d, r_sq, touch, i, j, P, cell, h.at(c), dt, tally);
            history.clear(c);
            ++broken;
          }
          continue;
        }
        ContactGeometry g;
        g.fresh = !h.touching[c];
        h.touching[c] = 1;
        const double r = std::sqrt(r_sq);
        g.n = d * (1 / r); // one division, not three
        g.delta = touch - r;
        if constexpr (Law::plastic)
          g.inv_R = inv_a[i] + inv_a[j];
        if constexpr (Law::torsion)
          g.R = a[i] * a[j] / touch;
        if constexpr (Law::sliding || Law::rolling)
        {
          g.arm_i = a[i] - 0.5 * g.delta;
          g.arm_j = a[j] - 0.5 * g.delta;
          if constexpr (Law::rolling)
            g.R_roll = g.arm_i * g.arm_j / (g.arm_i + g.arm_j);
        }
        g.dv = relative_velocity<periodic>(v[i], v[j], d, cell);
        if constexpr (Law::measure)
        {
          g.step = dt * g.dv;
          const Vec3 d_prev = d - g.step;
          const double r_prev = d_prev.norm();
          g.n_prev = d_prev / r_prev;
          g.delta_prev = touch - r_prev;
        }
        if constexpr (Law::friction)
        {
          g.w_i = w[i];
          g.w_j = w[j];
        }
        const ContactResponse r_ij = law.evaluate(g, h.at(c), dt, tally);
        if constexpr (Buffered)
        {
          par->force[c] = r_ij.force_i;
          if constexpr (Law::friction)
          {
            par->torque_i[c] = r_ij.torque_i;
            par->torque_j[c] = r_ij.torque_j;
          }
          if constexpr (Law::measure)
          {
            par->branch[c] = d;
            ++tally.touching;
          }
          continue;
        }
        f[i] += r_ij.force_i;
        f[j] -= r_ij.force_i;
        if constexpr (Law::friction)
        {
          t[i] += r_ij.torque_i;
          t[j] += r_ij.torque_j;
        }
        if constexpr (Law::measure)
        {
          tally.moment += r_ij.force_i * d.transpose();
          ++tally.touching;
          if (tally.contacts_of)
          {
            ++(*tally.contacts_of)[i];
            ++(*tally.contacts_of)[j];
          }
        }
      }
    }
  };
} // namespace fe2dem::dem::detail
