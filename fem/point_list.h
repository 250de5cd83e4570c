// Points in .prm text: "x1, y1[, z1]; x2, y2[, z2]; ..." (';' between points, ',' between
// coordinates), as the opening of path following and the healing region give them.
#pragma once

#include <string>
#include <vector>

namespace fe2dem::fem
{
  /// The coordinates of each point, as many as written; throws std::runtime_error naming
  /// @p what and showing the syntax for a malformed entry or when the count is not @p count.
  std::vector<std::vector<double>> parse_point_list(const std::string &text, unsigned int count,
                                                    unsigned int dim, const std::string &what);
} // namespace fe2dem::fem
