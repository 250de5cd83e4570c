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

    /// Moves the history of entries present in both the old and the new sorted key lists;
    /// `start` sets up each new entry first (its adhesion), before the carried ones are copied.
    template <class Key, class Start = void (*)(ContactHistory &)>
    void carry_history(
        const std::vector<Key> &old_keys, const ContactHistory &old_history,
        const std::vector<Key> &new_keys, ContactHistory &new_history,
        Start start = [](ContactHistory &) {})
    {
      new_history.resize(new_keys.size());
      start(new_history);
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

  namespace
  {
    /// A listed pair: particles i < j and the image of j (zero outside periodic cells).
    struct PairKey
    {
      std::uint64_t ij;
      std::uint32_t image;

      static PairKey of(std::uint32_t i, std::uint32_t j, const Image &s)
      {
        return {std::uint64_t(i) << 32 | j, std::uint32_t(std::uint8_t(s[0])) |
                                                std::uint32_t(std::uint8_t(s[1])) << 8 |
                                                std::uint32_t(std::uint8_t(s[2])) << 16};
      }
      std::uint32_t i() const { return std::uint32_t(ij >> 32); }
      std::uint32_t j() const { return std::uint32_t(ij & 0xffffffffu); }
      Image unpacked_image() const
      {
        return {std::int8_t(image & 0xff), std::int8_t(image >> 8 & 0xff),
                std::int8_t(image >> 16 & 0xff)};
      }
      bool operator<(const PairKey &o) const
      {
        return ij < o.ij || (ij == o.ij && image < o.image);
      }
      bool operator==(const PairKey &o) const { return ij == o.ij && image == o.image; }
    };

    /// Replaces the pair list by `keys` (sorted), carrying the history of pairs listed before.
    /// With local adhesion and `new_kc` (one per pair of materials, row by row), a pair entering
    /// the list takes the adhesion of its materials' law, otherwise history.new_kc.
    void set_pairs(PairList &pairs, const std::vector<PairKey> &keys, bool periodic,
                   const std::vector<double> &new_kc, std::size_t n, const Particles &P)
    {
      std::vector<PairKey> old_keys(pairs.size());
      for (std::size_t c = 0; c < pairs.size(); ++c)
        old_keys[c] = PairKey::of(pairs.i[c], pairs.j[c],
                                  pairs.image.empty() ? Image{0, 0, 0} : pairs.image[c]);
      ContactHistory history = pairs.history.empty_like();
      carry_history(old_keys, pairs.history, keys, history,
                    [&](ContactHistory &h)
                    {
                      if (h.effects.local_adhesion && !new_kc.empty())
                        for (std::size_t c = 0; c < keys.size(); ++c)
                          h.kc[c] = new_kc[P.material[keys[c].i()] * n + P.material[keys[c].j()]];
                    });
      pairs.history = std::move(history);
      pairs.i.resize(keys.size());
      pairs.j.resize(keys.size());
      pairs.image.resize(periodic ? keys.size() : 0);
      for (std::size_t c = 0; c < keys.size(); ++c)
      {
        pairs.i[c] = keys[c].i();
        pairs.j[c] = keys[c].j();
        if (periodic)
          pairs.image[c] = keys[c].unpacked_image();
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
    std::vector<PairKey> new_keys;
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
          new_keys.push_back(PairKey::of(i, j, {0, 0, 0}));
      }
    }
    set_pairs(pairs, new_keys, false, new_pair_kc, materials, particles);

    // walls
    for (std::size_t w = 0; w < wall_list.size(); ++w)
    {
      const Wall &wall = wall_list[w];
      std::vector<std::uint32_t> candidates;
      for (std::uint32_t i = 0; i < n; ++i)
        if (wall.side * (x[i][wall.axis] - wall.position) < a[i] + skin_)
          candidates.push_back(i);
      WallList &list = walls[w];
      ContactHistory wall_history = list.history.empty_like();
      carry_history(list.particle, list.history, candidates, wall_history);
      list.history = std::move(wall_history);
      list.particle = std::move(candidates);
    }

    reference_position = x;
    reference_wall_position.resize(wall_list.size());
    for (std::size_t w = 0; w < wall_list.size(); ++w)
      reference_wall_position[w] = wall_list[w].position;
  }

  namespace
  {
    /// Uniform grid over the cell in scaled coordinates: n_d = floor(w_d / cutoff) bins across
    /// face pair d (w_d: its width). A sphere of radius `cutoff` spans at most cutoff / w_d in
    /// scaled coordinate d, so the 27 neighbouring bins (wrapped) hold every partner, whatever the
    /// cell's shear. With fewer than 3 bins along d, wrapped neighbours repeat a bin with another
    /// image, which is still a distinct candidate.
    struct ScaledGrid
    {
      std::array<int, 3> dims;
      std::vector<std::uint32_t> start, members;
      std::vector<std::array<int, 3>> bin_of, base_image;

      ScaledGrid(const std::vector<Vec3> &x, const PeriodicCell &cell, double cutoff)
      {
        const Vec3 w = cell.widths();
        for (int d = 0; d < 3; ++d)
          dims[d] = std::max(1, int(std::floor(w[d] / cutoff)));
        // At most about 8 bins per particle (the same cap as the walled grid).
        while (double(dims[0]) * dims[1] * dims[2] > 8.0 * double(x.size()) + 27)
          for (int d = 0; d < 3; ++d)
            dims[d] = std::max(1, int(dims[d] / 1.5));
        const Mat3 H_inv = cell.H.inverse();
        const std::size_t n_bins = std::size_t(dims[0]) * dims[1] * dims[2];
        start.assign(n_bins + 1, 0);
        bin_of.resize(x.size());
        base_image.resize(x.size());
        std::vector<std::uint32_t> index_of(x.size());
        for (std::size_t p = 0; p < x.size(); ++p)
        {
          const Vec3 s = H_inv * x[p];
          for (int d = 0; d < 3; ++d)
          {
            const double whole = std::floor(s[d]);
            base_image[p][d] = int(whole);
            bin_of[p][d] = std::min(int((s[d] - whole) * dims[d]), dims[d] - 1);
          }
          index_of[p] = std::uint32_t(index(bin_of[p]));
          ++start[index_of[p] + 1];
        }
        for (std::size_t b = 0; b < n_bins; ++b)
          start[b + 1] += start[b];
        members.resize(x.size());
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t p = 0; p < x.size(); ++p)
          members[fill[index_of[p]]++] = std::uint32_t(p);
      }

      std::size_t index(const std::array<int, 3> &b) const
      {
        return (std::size_t(b[2]) * dims[1] + b[1]) * dims[0] + b[0];
      }
    };
  } // namespace

  void NeighbourList::build(const Particles &particles, const PeriodicCell &cell)
  {
    const auto &x = particles.position;
    const auto &a = particles.radius;
    const std::size_t n = particles.size();
    const double cutoff = 2 * particles.max_radius() + skin_;
    cell.check(cutoff);
    ++builds;

    const ScaledGrid grid(x, cell, cutoff);
    std::vector<PairKey> new_keys, found;
    for (std::uint32_t i = 0; i < n; ++i)
    {
      found.clear();
      const auto &c = grid.bin_of[i];
      for (int oz = -1; oz <= 1; ++oz)
        for (int oy = -1; oy <= 1; ++oy)
          for (int ox = -1; ox <= 1; ++ox)
          {
            // the neighbouring bin, wrapped, and the wrap as an image offset k
            std::array<int, 3> b = {c[0] + ox, c[1] + oy, c[2] + oz}, k;
            for (int d = 0; d < 3; ++d)
            {
              k[d] = b[d] < 0 ? -1 : (b[d] >= grid.dims[d] ? 1 : 0);
              b[d] -= k[d] * grid.dims[d];
            }
            const std::size_t bin = grid.index(b);
            for (std::uint32_t m = grid.start[bin]; m < grid.start[bin + 1]; ++m)
            {
              const std::uint32_t j = grid.members[m];
              if (j <= i)
                continue;
              // j's copy in that bin sits at x_j + H (k - n_j) + H n_i relative to i's binning
              Image s;
              for (int d = 0; d < 3; ++d)
              {
                const int v = grid.base_image[j][d] - grid.base_image[i][d] - k[d];
                if (v < -127 || v > 127)
                  throw std::runtime_error("periodic neighbour search: particles " +
                                           std::to_string(i) + " and " + std::to_string(j) +
                                           " are more than 127 cells apart (unwrapped positions)");
                s[d] = std::int8_t(v);
              }
              const double cut = a[i] + a[j] + skin_;
              if ((x[i] - x[j] + cell.shift(s)).squaredNorm() < cut * cut)
                found.push_back(PairKey::of(i, j, s));
            }
          }
      std::sort(found.begin(), found.end());
      new_keys.insert(new_keys.end(), found.begin(), found.end());
    }
    set_pairs(pairs, new_keys, true, new_pair_kc, materials, particles);
    walls.clear();
    reference_position = x;
    reference_wall_position.clear();
    reference_cell = cell.H;
  }

  namespace
  {
    /// max_p |x_p - reference(x_ref_p)|, NaN if any position is not finite.
    template <class Reference>
    double max_deviation(const Particles &particles, const std::vector<Vec3> &ref,
                         const Reference &reference)
    {
      double max_sq = 0;
      bool finite = true;
      for (std::size_t p = 0; p < particles.size(); ++p)
      {
        const double d_sq = (particles.position[p] - reference(ref[p])).squaredNorm();
        finite &= std::isfinite(d_sq);
        max_sq = std::max(max_sq, d_sq);
      }
      return finite ? std::sqrt(max_sq) : std::numeric_limits<double>::quiet_NaN();
    }
  } // namespace

  double NeighbourList::max_displacement(const Particles &particles) const
  {
    return max_deviation(particles, reference_position, [](const Vec3 &r) { return r; });
  }

  double NeighbourList::max_displacement(const Particles &particles, const PeriodicCell &cell) const
  {
    const Mat3 F = cell.H * reference_cell.inverse();
    return max_deviation(particles, reference_position,
                         [&F](const Vec3 &r) -> Vec3 { return F * r; });
  }

  double NeighbourList::max_cell_stretch(const PeriodicCell &cell, double max_radius) const
  {
    const Mat3 F = cell.H * reference_cell.inverse();
    return (F - Mat3::Identity()).norm() * (2 * max_radius + skin_);
  }

  double NeighbourList::max_wall_displacement(const std::vector<Wall> &wall_list) const
  {
    double m = 0;
    for (std::size_t w = 0; w < wall_list.size(); ++w)
      m = std::max(m, std::abs(wall_list[w].position - reference_wall_position[w]));
    return m;
  }
} // namespace fe2dem::dem
