#pragma once
// The files of `fe2dem curves`: curves.h5 (every path on every sample, with statistics over the
// seeds of each RVE size) and one curves_<path>.csv per path (mean, and spread columns when a
// size has several seeds). Written by one process only.
#include "curve_path.h"

#include <string>
#include <vector>

namespace fe2dem::apps
{
  /// `results` of all paths and samples, in any order; every result's path is in `paths`.
  void write_curves_h5(const std::string &file, const std::vector<PathSpec> &paths,
                       const std::vector<PathResult> &results);
  void write_curves_csv(const std::string &file, const PathSpec &path,
                        const std::vector<PathResult> &results);
} // namespace fe2dem::apps
