#pragma once
// The prepared periodic samples a run uses, as the .prm describes them (`Sample`, `Contact` and
// `Simulation` subsections, shared by `fe2dem curves` and the FE^2 material): read from files,
// or prepared here (RVE sizes x seeds, through dem::rve::SampleRecipe) and cached in a folder
// under names that hold a hash of every input of the preparation.
#include "dem/rve/sample_recipe.h"

#include <deal.II/base/parameter_handler.h>

#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

namespace fe2dem::coupling
{
  struct SampleSetup
  {
    bool prepare = true;             ///< else: the files below
    std::vector<std::string> files;  ///< prepared samples (material-point HDF5 files)
    std::vector<std::size_t> counts; ///< RVE sizes to prepare
    std::vector<std::uint64_t> seeds;
    bool cache = true;
    std::string cache_folder;      ///< empty: OUTPUT/samples
    dem::rve::SampleRecipe recipe; ///< of prepared samples (files carry their own scene)
    bool progress = true;          ///< Simulation/Progress
  };

  /// Declares the subsections Sample, Contact and Simulation in the current section.
  void declare_sample_parameters(dealii::ParameterHandler &prm);
  /// Throws std::invalid_argument naming the parameter at fault.
  SampleSetup parse_sample_parameters(dealii::ParameterHandler &prm);

  struct SampleFile
  {
    std::string label; ///< n<count>_seed<seed> of a prepared one, the file's stem of a given one
    std::string file;
    std::size_t particles = 0; ///< of a prepared one (0: known once loaded)
    std::uint64_t seed = 0;    ///< of a prepared one; the index in Sample/Files of a given one
  };

  /// The samples of @p setup: given files (relative ones resolved against @p folder; checked to
  /// exist), or prepared ones in the cache folder (OUTPUT/samples: @p output_folder/samples
  /// unless Sample/Cache folder says otherwise), preparing (round robin over the ranks of
  /// @p comm, collectively) those not cached yet. Every rank returns the same list.
  std::vector<SampleFile> provide_samples(const SampleSetup &setup, const std::string &folder,
                                          const std::string &output_folder, MPI_Comm comm);
} // namespace fe2dem::coupling
