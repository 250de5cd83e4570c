#include "initial_scene.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace fe2dem::dem
{
  namespace
  {
    const char *const kAllow = "Simulation/Allow initial overlaps = true if the packing is meant "
                               "to be dense";

    void check_box(const Particles &P, const Box &box)
    {
      const char axes[] = "xyz";
      for (std::size_t i = 0; i < P.size(); ++i)
        for (int d = 0; d < 3; ++d)
        {
          const double width = box.upper[d] - box.lower[d];
          const bool too_wide = 2 * P.radius[i] > width;
          if (!too_wide && P.position[i][d] >= box.lower[d] && P.position[i][d] <= box.upper[d])
            continue;
          std::ostringstream s;
          if (too_wide)
            s << "the Box is " << width << " m wide in " << axes[d] << ", less than the diameter "
              << 2 * P.radius[i] << " m of particle " << i << ": enlarge the Box";
          else
            s << "particle " << i << " (centre " << P.position[i].transpose()
              << ") lies outside the Box (" << axes[d] << " from " << box.lower[d] << " to "
              << box.upper[d] << " m): move it inside or enlarge the Box";
          throw std::invalid_argument(s.str());
        }
    }

    void check_pairs(const System &system)
    {
      const auto &pairs = system.neighbours().pairs;
      const Particles &P = system.particles();
      for (std::size_t c = 0; c < pairs.size(); ++c)
        if (pairs.history.touching[c])
        {
          const auto i = pairs.i[c], j = pairs.j[c];
          const double overlap = P.radius[i] + P.radius[j] - (P.position[i] - P.position[j]).norm();
          std::ostringstream s;
          s << "particles " << i << " and " << j << " overlap by " << overlap << " m ("
            << 100 * overlap / std::min(P.radius[i], P.radius[j])
            << " % of the smaller radius) at the start; fix the particle file, or set " << kAllow;
          throw std::invalid_argument(s.str());
        }
    }

    void check_walls(const System &system)
    {
      const Particles &P = system.particles();
      for (const Wall &w : system.walls())
        for (std::size_t i = 0; i < P.size(); ++i)
          if (const double overlap = P.radius[i] - w.side * (P.position[i][w.axis] - w.position);
              overlap > 0)
          {
            std::ostringstream s;
            s << "particle " << i << " overlaps wall " << w.name() << " by " << overlap << " m ("
              << 100 * overlap / P.radius[i]
              << " % of its radius) at the start; move the particle or the Box face, or set "
              << kAllow;
            throw std::invalid_argument(s.str());
          }
    }
  } // namespace

  void check_initial_scene(const System &system, bool allow_overlaps)
  {
    check_box(system.particles(), system.box());
    if (allow_overlaps)
      return;
    check_pairs(system);
    check_walls(system);
  }
} // namespace fe2dem::dem
