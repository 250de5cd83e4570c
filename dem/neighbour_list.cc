#include "neighbour_list.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fe2dem::dem
{
  void NeighbourList::init(double skin, const Effects &pair_effects,
                           const std::vector<Effects> &wall_effects)
  {
    if (!(skin > 0))
      throw std::invalid_argument("neighbour list: the skin must be > 0");
    skin_ = skin;
    pairs = PairList{};
    pairs.history.effects = pair_effects;
    walls.assign(wall_effects.size(), WallList{});
    for (std::size_t w = 0; w < walls.size(); ++w)
      walls[w].history.effects = wall_effects[w];
    reference_position.clear();
    reference_wall_position.clear();
  }

  namespace
  {
    /// Uniform grid of cells at least `min_size` wide over the particles' bounding box, with a
    /// cell-sorted index (counting sort).
    struct CellGrid
    {
      Vec3 origin;
      double inv_size;
      std::array<int, 3> dims;
      std::vector<std::uint32_t> start, members;

      CellGrid(const std::vector<Vec3> &x, double min_size)
      {
        Vec3 lo = x[0], hi = x[0];
        for (const Vec3 &p : x)
        {
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
        // Never more cells than about 8 per particle (a dilute gas would otherwise need huge
        // grids).
        double size = min_size;
        const Vec3 span = hi - lo;
        while ((span / size).array().floor().max(1.0).prod() > 8.0 * double(x.size()) + 27)
          size *= 1.5;
        origin = lo;
        inv_size = 1.0 / size;
        for (int d = 0; d < 3; ++d)
          dims[d] = std::max(1, int(std::floor(span[d] * inv_size)));
        const std::size_t n_cells = std::size_t(dims[0]) * dims[1] * dims[2];
        start.assign(n_cells + 1, 0);
        std::vector<std::uint32_t> cell_of(x.size());
        for (std::size_t p = 0; p < x.size(); ++p)
        {
          cell_of[p] = std::uint32_t(index(coordinates(x[p])));
          ++start[cell_of[p] + 1];
        }
        for (std::size_t c = 0; c < n_cells; ++c)
          start[c + 1] += start[c];
        members.resize(x.size());
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t p = 0; p < x.size(); ++p)
          members[fill[cell_of[p]]++] = std::uint32_t(p);
      }

      std::array<int, 3> coordinates(const Vec3 &p) const
      {
        std::array<int, 3> c;
        for (int d = 0; d < 3; ++d)
          c[d] = std::clamp(int((p[d] - origin[d]) * inv_size), 0, dims[d] - 1);
        return c;
      }
      std::size_t index(const std::array<int, 3> &c) const
      {
        return (std::size_t(c[2]) * dims[1] + c[1]) * dims[0] + c[0];
      }
    };

    /// Moves the history of entries present in both the old and the new sorted key lists.
    template <class Key>
    void carry_history(const std::vector<Key> &old_keys, const ContactHistory &old_history,
                       const std::vector<Key> &new_keys, ContactHistory &new_history)
    {
      new_history.resize(new_keys.size());
      std::size_t o = 0;
      for (std::size_t n = 0; n < new_keys.size() && o < old_keys.size(); ++n)
      {
        while (o < old_keys.size() && old_keys[o] < new_keys[n])
          ++o;
        if (o < old_keys.size() && old_keys[o] == new_keys[n])
          new_history.copy_entry(old_history, o, n);
      }
    }
  } // namespace

  void NeighbourList::build(const Particles &particles, const std::vector<Wall> &wall_list)
  {
    const auto &x = particles.position;
    const auto &a = particles.radius;
    const std::size_t n = particles.size();
    ++builds;

    // particle pairs
    std::vector<std::uint64_t> new_keys;
    if (n > 1)
    {
      const CellGrid grid(x, 2 * particles.max_radius() + skin_);
      std::vector<std::uint32_t> found;
      for (std::uint32_t i = 0; i < n; ++i)
      {
        found.clear();
        const auto c = grid.coordinates(x[i]);
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
            {
              const std::array<int, 3> nc = {c[0] + dx, c[1] + dy, c[2] + dz};
              if (nc[0] < 0 || nc[1] < 0 || nc[2] < 0 || nc[0] >= grid.dims[0] ||
                  nc[1] >= grid.dims[1] || nc[2] >= grid.dims[2])
                continue;
              const std::size_t cell = grid.index(nc);
              for (std::uint32_t m = grid.start[cell]; m < grid.start[cell + 1]; ++m)
              {
                const std::uint32_t j = grid.members[m];
                if (j <= i)
                  continue;
                const double cut = a[i] + a[j] + skin_;
                if ((x[i] - x[j]).squaredNorm() < cut * cut)
                  found.push_back(j);
              }
            }
        std::sort(found.begin(), found.end());
        for (std::uint32_t j : found)
          new_keys.push_back(std::uint64_t(i) << 32 | j);
      }
    }
    std::vector<std::uint64_t> old_keys(pairs.size());
    for (std::size_t c = 0; c < pairs.size(); ++c)
      old_keys[c] = std::uint64_t(pairs.i[c]) << 32 | pairs.j[c];
    ContactHistory history{pairs.history.effects, {}, {}, {}, {}, {}};
    carry_history(old_keys, pairs.history, new_keys, history);
    pairs.history = std::move(history);
    pairs.i.resize(new_keys.size());
    pairs.j.resize(new_keys.size());
    for (std::size_t c = 0; c < new_keys.size(); ++c)
    {
      pairs.i[c] = std::uint32_t(new_keys[c] >> 32);
      pairs.j[c] = std::uint32_t(new_keys[c] & 0xffffffffu);
    }

    // walls
    for (std::size_t w = 0; w < wall_list.size(); ++w)
    {
      const Wall &wall = wall_list[w];
      std::vector<std::uint32_t> candidates;
      for (std::uint32_t i = 0; i < n; ++i)
        if (wall.side * (x[i][wall.axis] - wall.position) < a[i] + skin_)
          candidates.push_back(i);
      WallList &list = walls[w];
      ContactHistory wall_history{list.history.effects, {}, {}, {}, {}, {}};
      carry_history(list.particle, list.history, candidates, wall_history);
      list.history = std::move(wall_history);
      list.particle = std::move(candidates);
    }

    reference_position = x;
    reference_wall_position.resize(wall_list.size());
    for (std::size_t w = 0; w < wall_list.size(); ++w)
      reference_wall_position[w] = wall_list[w].position;
  }

  double NeighbourList::max_displacement(const Particles &particles) const
  {
    double max_sq = 0;
    bool finite = true;
    for (std::size_t p = 0; p < particles.size(); ++p)
    {
      const double d_sq = (particles.position[p] - reference_position[p]).squaredNorm();
      finite &= std::isfinite(d_sq);
      max_sq = std::max(max_sq, d_sq);
    }
    return finite ? std::sqrt(max_sq) : std::numeric_limits<double>::quiet_NaN();
  }

  double NeighbourList::max_wall_displacement(const std::vector<Wall> &wall_list) const
  {
    double m = 0;
    for (std::size_t w = 0; w < wall_list.size(); ++w)
      m = std::max(m, std::abs(wall_list[w].position - reference_wall_position[w]));
    return m;
  }
} // namespace fe2dem::dem
