#pragma once
// Threads over the pair loop of one large system (a standalone RVE of thousands of spheres; an
// FE2 point keeps one thread). Each listed pair's contact is evaluated, on any thread, into its
// own slot; then each particle adds its pairs' slots in the order of the list, which is the
// order the one-thread loop adds them in. So forces, torques, positions and the stress are bit
// for bit those of one thread, whatever the thread count; only the energy tallies are summed
// over fixed blocks of pairs (the same blocks for every thread count), so they agree with one
// thread to round-off and with each other exactly.
#include "contact_tally.h"
#include "neighbour_list.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fe2dem::dem
{
  struct PairThreads
  {
    /// Pairs per block of the energy tallies (and per unit of work shared out).
    static constexpr std::size_t kBlock = 1024;

    int threads = 1;
    std::vector<Vec3> force, torque_i, torque_j, branch; ///< per listed pair, this evaluation
    std::vector<ContactTally> block_tally;
    std::vector<std::uint64_t> block_broken;
    /// Per particle p, its entries first[p] .. first[p + 1] of `entry`: 2 c for the pairs c
    /// where it is i, 2 c + 1 where it is j, in the list's order.
    std::vector<std::uint32_t> first, entry;
    bool lists_current = false; ///< false after every rebuild or restore of the lists

    /// Sizes the slots for `list` and, after a rebuild, redoes the particles' entries.
    void prepare(const PairList &list, std::size_t particles);
  };
} // namespace fe2dem::dem
