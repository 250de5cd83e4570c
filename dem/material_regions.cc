#include "material_regions.h"

#include <sstream>
#include <stdexcept>

namespace fe2dem::dem
{
  std::size_t assign_material_regions(Particles &P, const std::vector<MaterialRegion> &regions,
                                      const std::vector<double> &densities)
  {
    if (regions.empty() || P.size() == 0)
      return 0;
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
      lo = lo.cwiseMin(P.position[i] - Vec3::Constant(P.radius[i]));
      hi = hi.cwiseMax(P.position[i] + Vec3::Constant(P.radius[i]));
    }
    const Vec3 extent = hi - lo;
    std::vector<bool> inside(P.size(), false);
    for (const MaterialRegion &r : regions)
    {
      if (r.material >= densities.size())
        throw std::invalid_argument("a material region gives material " +
                                    std::to_string(r.material) + ", but the scene has " +
                                    std::to_string(densities.size()) +
                                    " materials (0-based, one per Particles/Density entry)");
      for (std::size_t i = 0; i < P.size(); ++i)
      {
        const Vec3 f = (P.position[i] - lo).cwiseQuotient(extent);
        if ((f.array() >= r.lower.array()).all() && (f.array() <= r.upper.array()).all())
        {
          P.material[i] = r.material;
          P.set_density(i, densities[r.material]);
          inside[i] = true;
        }
      }
    }
    std::size_t n = 0;
    for (bool b : inside)
      n += b;
    return n;
  }

  std::vector<MaterialRegion> parse_material_regions(const std::string &text)
  {
    std::vector<MaterialRegion> regions;
    std::stringstream all(text);
    for (std::string item; std::getline(all, item, ';');)
    {
      if (item.find_first_not_of(" \t") == std::string::npos)
        continue;
      const auto fail = [&](const std::string &why)
      {
        return std::invalid_argument("material region '" + item + "': " + why +
                                     " (expected 'm: x0, y0, z0, x1, y1, z1', the material and "
                                     "the box's lower and upper corners as fractions of the "
                                     "sample's extent)");
      };
      const auto colon = item.find(':');
      if (colon == std::string::npos)
        throw fail("no ':' after the material");
      MaterialRegion r;
      std::istringstream m(item.substr(0, colon));
      int material = -1;
      if (!(m >> material) || material < 0 || material > 254 || !(m >> std::ws).eof())
        throw fail("the material must be an integer in [0, 254]");
      r.material = std::uint8_t(material);
      std::istringstream corners(item.substr(colon + 1));
      double v[6];
      for (int k = 0; k < 6; ++k)
      {
        std::string number;
        if (!std::getline(corners, number, ','))
          throw fail("six numbers needed");
        std::istringstream n(number);
        if (!(n >> v[k]) || !(n >> std::ws).eof())
          throw fail("'" + number + "' is not a number");
        if (v[k] < 0 || v[k] > 1)
          throw fail("the corners must be fractions in [0, 1]");
      }
      if (std::string rest; std::getline(corners, rest))
        throw fail("more than six numbers");
      r.lower = Vec3(v[0], v[1], v[2]);
      r.upper = Vec3(v[3], v[4], v[5]);
      if (!(r.upper.array() > r.lower.array()).all())
        throw fail("the upper corner must exceed the lower one in x, y and z");
      regions.push_back(r);
    }
    return regions;
  }
} // namespace fe2dem::dem
