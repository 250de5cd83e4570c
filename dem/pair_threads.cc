#include "pair_threads.h"

namespace fe2dem::dem
{
  void PairThreads::prepare(const PairList &list, std::size_t particles)
  {
    const std::size_t n = list.size();
    force.resize(n);
    torque_i.resize(n);
    torque_j.resize(n);
    branch.resize(n);
    block_tally.resize((n + kBlock - 1) / kBlock);
    block_broken.resize(block_tally.size());
    if (lists_current && first.size() == particles + 1)
      return;
    first.assign(particles + 1, 0);
    for (std::size_t c = 0; c < n; ++c)
    {
      ++first[list.i[c] + 1];
      ++first[list.j[c] + 1];
    }
    for (std::size_t p = 0; p < particles; ++p)
      first[p + 1] += first[p];
    entry.resize(2 * n);
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t c = 0; c < n; ++c)
    {
      entry[fill[list.i[c]]++] = std::uint32_t(2 * c);
      entry[fill[list.j[c]]++] = std::uint32_t(2 * c + 1);
    }
    lists_current = true;
  }
} // namespace fe2dem::dem
