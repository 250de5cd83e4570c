#include "generate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace fe2dem::dem
{
  void assign_materials(Particles &P, const std::vector<double> &densities,
                        const std::vector<double> &fractions, std::uint64_t seed)
  {
    if (densities.empty() || densities.size() != fractions.size() || densities.size() > 255)
      throw std::invalid_argument("materials: give one fraction per density (at most 255)");
    double total = 0;
    for (double f : fractions)
      total += f;
    if (!(total > 0))
      throw std::invalid_argument("materials: the fractions must not all be zero");
    Random rng(seed ^ 0x5eed);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
      double u = rng.uniform() * total;
      std::size_t m = 0;
      while (m + 1 < fractions.size() && u >= fractions[m])
        u -= fractions[m++];
      P.material[i] = std::uint8_t(m);
      P.set_density(i, densities[m]);
    }
  }

  std::uint64_t Random::next()
  {
    // splitmix64
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }

  double Random::normal()
  {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

  namespace
  {
    /// Hash grid of placed spheres for overlap queries.
    class PlacementGrid
    {
    public:
      PlacementGrid(double cell)
          : inv_(1.0 / cell)
      {
      }

      bool overlaps(const Particles &P, const Vec3 &x, double a) const
      {
        const auto c = cell_of(x);
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
            {
              const auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
              if (it == cells_.end())
                continue;
              for (std::size_t p : it->second)
              {
                const double s = a + P.radius[p];
                if ((P.position[p] - x).squaredNorm() < s * s)
                  return true;
              }
            }
        return false;
      }

      void insert(const Vec3 &x, std::size_t p) { cells_[key(cell_of(x))].push_back(p); }

    private:
      std::array<long, 3> cell_of(const Vec3 &x) const
      {
        return {long(std::floor(x[0] * inv_)), long(std::floor(x[1] * inv_)),
                long(std::floor(x[2] * inv_))};
      }
      static long long key(const std::array<long, 3> &c)
      {
        return ((long long)(c[0] & 0xfffff) << 40) | ((long long)(c[1] & 0xfffff) << 20) |
               (long long)(c[2] & 0xfffff);
      }
      double inv_;
      std::unordered_map<long long, std::vector<std::size_t>> cells_;
    };
    /// The spec's radii, largest first (random sequential addition jams later for big ones).
    std::vector<double> draw_radii(const PackingSpec &spec, Random &rng)
    {
      const RadiusDistribution &r = spec.radii;
      auto require = [](bool ok, const std::string &what)
      {
        if (!ok)
          throw std::invalid_argument("packing: " + what);
      };
      require(spec.count > 0, "'Count' must be > 0");
      require(r.mean > 0, "'Mean radius' must be > 0");
      require(spec.density > 0, "'Density' must be > 0 (a particle needs a mass)");
      require(r.std >= 0, "'Radius standard deviation' must be >= 0");
      if (r.std > 0)
      {
        // radii are redrawn until they lie within mean +- truncation std: that range must exist
        // and hold positive radii only
        require(r.truncation > 0, "'Radius truncation' must be > 0 when 'Radius standard "
                                  "deviation' > 0 (radii are drawn within mean +- truncation std)");
        std::ostringstream s;
        s << "the smallest radius allowed, mean - truncation std = "
          << r.mean - r.truncation * r.std
          << " m, must be > 0: lower 'Radius standard deviation' (relative to the mean) or "
             "'Radius truncation' so that their product is below 1";
        require(r.mean - r.truncation * r.std > 0, s.str());
      }
      std::vector<double> radii(spec.count);
      for (double &a : radii)
        do
          a = r.mean + r.std * rng.normal();
        while (r.std > 0 && std::abs(a - r.mean) > r.truncation * r.std);
      std::sort(radii.begin(), radii.end(), std::greater<>());
      return radii;
    }

    double sphere_volume(const std::vector<double> &radii)
    {
      double v = 0;
      for (double a : radii)
        v += 4.0 / 3.0 * M_PI * a * a * a;
      return v;
    }

    Vec3 random_velocity(const PackingSpec &spec, Random &rng)
    {
      Vec3 v;
      for (int d = 0; d < 3; ++d)
        v[d] = spec.initial_speed * (2 * rng.uniform() - 1);
      return v;
    }

    [[noreturn]] void jammed(std::size_t k, const PackingSpec &spec, std::size_t attempts,
                             double fraction)
    {
      std::ostringstream s;
      s << "packing: could not place sphere " << k + 1 << " of " << spec.count << " after "
        << attempts << " attempts (solid fraction reached " << fraction
        << "); random sequential addition jams near 0.35: ask for a looser packing (a "
           "lower 'Solid fraction' or a larger box) and compress it";
      throw std::invalid_argument(s.str());
    }
  } // namespace

  Particles generate_random_packing(const PackingSpec &spec, Box &box)
  {
    Random rng(spec.seed);
    const std::vector<double> radii = draw_radii(spec, rng);
    const double particle_volume = sphere_volume(radii);
    if (spec.solid_fraction > 0)
    {
      const Vec3 centre = 0.5 * (box.lower + box.upper);
      const Vec3 half = 0.5 * (box.upper - box.lower);
      const double scale = std::cbrt(particle_volume / spec.solid_fraction / (8 * half.prod()));
      box.lower = centre - scale * half;
      box.upper = centre + scale * half;
    }
    const Vec3 size = box.upper - box.lower;
    if (!(size.minCoeff() > 2 * radii.front()))
      throw std::invalid_argument("packing: the box is smaller than the largest sphere");

    Particles P;
    PlacementGrid grid(2 * radii.front());
    const std::size_t max_attempts = 20000;
    for (std::size_t k = 0; k < radii.size(); ++k)
    {
      const double a = radii[k];
      std::size_t attempt = 0;
      Vec3 x;
      do
      {
        if (++attempt > max_attempts)
          jammed(k, spec, max_attempts, P.total_volume() / size.prod());
        for (int d = 0; d < 3; ++d)
          x[d] = box.lower[d] + a + (size[d] - 2 * a) * rng.uniform();
      } while (grid.overlaps(P, x, a));
      grid.insert(x, P.size());
      P.add(x, a, spec.density, random_velocity(spec, rng));
    }
    return P;
  }

  Particles generate_periodic_packing(const PackingSpec &spec, PeriodicCell &cell)
  {
    if (!(spec.solid_fraction > 0 && spec.solid_fraction < 1))
      throw std::invalid_argument("periodic packing: the solid fraction must be in (0, 1)");
    Random rng(spec.seed);
    const std::vector<double> radii = draw_radii(spec, rng);
    const double edge = std::cbrt(sphere_volume(radii) / spec.solid_fraction);
    if (!(edge > 2 * radii.front()))
      throw std::invalid_argument("periodic packing: the cell is smaller than the largest sphere "
                                  "(use more spheres or a lower solid fraction)");
    cell = PeriodicCell::box(Vec3::Constant(edge));

    // Minimum-image overlap test against every placed sphere: O(N^2), ample for RVE sizes
    // (a few thousand spheres at a loose fraction need few attempts each).
    Particles P;
    const std::size_t max_attempts = 20000;
    for (std::size_t k = 0; k < radii.size(); ++k)
    {
      const double a = radii[k];
      std::size_t attempt = 0;
      Vec3 x;
      bool overlaps;
      do
      {
        if (++attempt > max_attempts)
          jammed(k, spec, max_attempts, P.total_volume() / cell.volume());
        for (int d = 0; d < 3; ++d)
          x[d] = edge * rng.uniform();
        overlaps = false;
        for (std::size_t p = 0; p < P.size() && !overlaps; ++p)
        {
          Vec3 d = x - P.position[p];
          for (int c = 0; c < 3; ++c)
            d[c] -= edge * std::round(d[c] / edge);
          const double s = a + P.radius[p];
          overlaps = d.squaredNorm() < s * s;
        }
      } while (overlaps);
      P.add(x, a, spec.density, random_velocity(spec, rng));
    }
    return P;
  }
} // namespace fe2dem::dem
