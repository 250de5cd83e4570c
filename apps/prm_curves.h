#pragma once
// The .prm description of `fe2dem curves`: the samples (prepared here or read from files), the
// strain paths run on each of them (one `subsection Path <name>` per name in Paths/Names), and
// their translation into plain structs.
#include "curve_path.h"

#include "dem/generate.h"
#include "dem/rve/material_point.h"
#include "dem/rve/preparation.h"

#include <deal.II/base/parameter_handler.h>

#include <cstdint>
#include <string>
#include <vector>

namespace fe2dem::apps
{
  struct CurvesSetup
  {
    bool prepare = true;             ///< else: the files below
    std::vector<std::string> files;  ///< prepared samples (material-point HDF5 files)
    std::vector<std::size_t> counts; ///< RVE sizes to prepare
    std::vector<std::uint64_t> seeds;
    bool cache = true;
    dem::PackingSpec packing; ///< count and seed set per sample
    dem::rve::PreparationSettings preparation;
    dem::rve::RveScene scene; ///< of prepared samples (files carry their own)
    double time_step_fraction = 0, skin_in_radii = 0;
    bool progress = true;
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
