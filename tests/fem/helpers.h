#pragma once
// Shared by the fem tests: jobs from .prm text, a silent log, scratch directories.
#include "fem/parameters.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <string>

namespace fe2dem::fem::testing
{
  /// A stream that discards the solver's step report.
  inline std::ostream &quiet()
  {
    static std::ostream null(nullptr);
    return null;
  }

  /// A fresh scratch directory named after the running test (and @p suffix).
  inline std::string scratch_directory(const std::string &suffix = "")
  {
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto  dir  = std::filesystem::temp_directory_path() / "fe2dem_fem_tests" /
                      (std::string(info->test_suite_name()) + "." + info->name() + suffix);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::filesystem::remove_all(dir);
    MPI_Barrier(MPI_COMM_WORLD);
    return dir.string();
  }

  /// Parameters from .prm text; output goes to a scratch directory without VTU files.
  inline Parameters job(const std::string &prm_text, const std::string &suffix = "")
  {
    Parameters p = parameters_from_string(prm_text + "\nsubsection Output\n set Directory = " +
                                          scratch_directory(suffix) +
                                          "\n set VTU interval = 0\nend\n");
    return p;
  }
} // namespace fe2dem::fem::testing
