// Where healing may act: everywhere, or only in an axis-aligned box of the component (e.g.
// around a notch, where a healing agent was placed). A point outside never heals, whatever its
// trigger says; one inside heals when its trigger fires.
#pragma once

#include "point_list.h"

#include <deal.II/base/point.h>

#include <algorithm>
#include <string>

namespace fe2dem::fem
{
  template <int dim>
  class HealingRegion
  {
  public:
    HealingRegion() = default; // everywhere
    /// "" (everywhere) or two opposite corners "x1, y1[, z1]; x2, y2[, z2]"; throws
    /// std::runtime_error naming @p what.
    HealingRegion(const std::string &text, const std::string &what)
    {
      if (text.find_first_not_of(" \t") == std::string::npos)
        return;
      const auto corners = parse_point_list(text, 2, dim, what);
      everywhere = false;
      for (unsigned int d = 0; d < dim; ++d)
      {
        lower[d] = std::min(corners[0][d], corners[1][d]);
        upper[d] = std::max(corners[0][d], corners[1][d]);
      }
    }

    bool contains(const dealii::Point<dim> &p) const
    {
      for (unsigned int d = 0; d < dim && !everywhere; ++d)
        if (p[d] < lower[d] || p[d] > upper[d])
          return false;
      return true;
    }

  private:
    bool everywhere = true;
    dealii::Point<dim> lower, upper;
  };
} // namespace fe2dem::fem
