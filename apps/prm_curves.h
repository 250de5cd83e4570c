#pragma once
// The .prm description of `fe2dem curves`: the samples (prepared here or read from files), the
// strain paths run on each of them (one `subsection Path <name>` per name in Paths/Names), and
// their translation into plain structs.
#include "curve_path.h"

#include "coupling/sample_set.h"

#include <deal.II/base/parameter_handler.h>

#include <cstdint>
#include <string>
#include <vector>

namespace fe2dem::apps
{
  struct CurvesSetup
  {
    coupling::SampleSetup samples;
    double stress_unit = 0; ///< sigma0 [Pa]; 0: k^_2 / mean radius of each sample
    std::vector<PathSpec> paths;
  };

  /// The default of Paths/Names (what --print-parameters shows without a file).
  inline const char *const kDefaultPathNames = "compression";

  /// Declares everything; a `Path <name>` subsection for each name.
  void declare_curves_parameters(dealii::ParameterHandler &prm,
                                 const std::vector<std::string> &path_names);
  /// Paths/Names of a file and overrides, read in a first pass that skips the path sections.
  std::vector<std::string> read_path_names(const std::string &file,
                                           const std::vector<std::string> &overrides);
  /// Throws std::invalid_argument naming the parameter at fault.
  CurvesSetup parse_curves_parameters(dealii::ParameterHandler &prm,
                                      const std::vector<std::string> &path_names);
} // namespace fe2dem::apps
