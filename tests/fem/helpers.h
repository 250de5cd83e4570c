#pragma once
// Shared by the fem tests: jobs from .prm text, a silent log, scratch directories.
#include "fem/parameters.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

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
    const auto dir = std::filesystem::temp_directory_path() / "fe2dem_fem_tests" /
                     (std::string(info->test_suite_name()) + "." + info->name() + suffix);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::filesystem::remove_all(dir);
    MPI_Barrier(MPI_COMM_WORLD);
    return dir.string();
  }

  /// The whole text of a file ("" if it cannot be read).
  inline std::string contents(const std::string &path)
  {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  /// The columns of a curve.csv by name.
  inline std::map<std::string, std::vector<double>> columns(const std::string &path)
  {
    std::istringstream in(contents(path));
    std::string line, name;
    std::getline(in, line);
    std::vector<std::string> names;
    std::istringstream header(line);
    while (std::getline(header, name, ','))
      names.push_back(name);
    std::map<std::string, std::vector<double>> table;
    while (std::getline(in, line))
    {
      std::istringstream row(line);
      std::string value;
      for (unsigned int i = 0; std::getline(row, value, ','); ++i)
        table[names.at(i)].push_back(std::stod(value));
    }
    return table;
  }

  /// Parameters from .prm text; output goes to a scratch directory without VTU files.
  inline Parameters job(const std::string &prm_text, const std::string &suffix = "")
  {
    Parameters p = parameters_from_string(
        prm_text + "\nsubsection Output\n set Directory = " + scratch_directory(suffix) +
        "\n set VTU interval = 0\nend\n");
    return p;
  }

  /// A notched bar with damage: pulled to 3e-4 at t = 0.4, unloaded at 0.6 (when it heals),
  /// pulled again to 3e-4 at t = 1. The steps land on 0.4 (a kink), where restart tests stop.
  inline std::string notched_bar_with_healing()
  {
    return "set Dimension = 2\nsubsection Mesh\n set Type = notched bar\n set Length = 1\n"
           " set Width = 0.4\n set Coarse cell size = 0.1\n set Notch depth = 0.1\n"
           " set Notch width = 0.2\n set Global refinements = 1\nend\n"
           "subsection Boundary conditions\n"
           " set Displacement = 0: xy: 0; 1: x: 0 0, 0.4 3e-4, 0.6 0, 1 3e-4\nend\n"
           "subsection Material\n set Model = damage\n set Young's modulus = 1e9\n"
           " subsection Damage\n  set Threshold strain = 1e-4\n  set Peak strain = 2e-3\n"
           "  set Healing trigger = time\n  set Healing time = 0.6\n  set Healing fraction = 0.5\n"
           " end\nend\n"
           "subsection Load stepping\n set Initial step = 0.1\n set Maximum step = 0.2\nend\n"
           "subsection Linear solver\n set Type = GMRES\n set Relative tolerance = 1e-12\nend\n";
  }

  /// A double-notched bar under path following (1.05 x 0.4, notches one coarse cell wide and
  /// 0.1 deep at x = 0.5..0.55) whose right grip is free in y, so that of the two notch corners
  /// one localises first; the opening is that of the upper notch's lips, to 6e-4 at t = 1.
  /// Law: E = 1e9, k0 = 2.5e-4, kp = 3e-4, ks = 5e-3, crack band l = 0.0125: it snaps back (the
  /// crack opens by about ks l = 6e-5 while the bar recovers kp L = 3e-4).
  inline std::string notched_bar_past_snap_back(unsigned int refinements)
  {
    return "set Dimension = 2\nsubsection Mesh\n set Type = notched bar\n set Length = 1.05\n"
           " set Width = 0.4\n set Coarse cell size = 0.05\n set Notch depth = 0.1\n"
           " set Notch width = 0.05\n set Global refinements = " +
           std::to_string(refinements) +
           "\nend\n"
           "subsection Boundary conditions\n set Displacement = 0: xy: 0; 1: x: 0 0, 1 1e-3\nend\n"
           "subsection Material\n set Model = damage\n set Young's modulus = 1e9\n"
           " set Poisson's ratio = 0.2\n subsection Damage\n  set Threshold strain = 2.5e-4\n"
           "  set Peak strain = 3e-4\n  set Softening strain = 5e-3\n"
           "  set Crack band length = 0.0125\n  set Maximum damage = 0.9999\n end\nend\n"
           "subsection Path following\n set Control = opening\n"
           " set Opening points = 0.5, 0.4; 0.55, 0.4\n set Opening = 0 0, 0.5 3e-4, 1 6e-4\nend\n"
           "subsection Load stepping\n set Initial step = 0.01\n set Maximum step = 0.01\n"
           " set Minimum step = 1e-5\nend\n"
           "subsection Linear solver\n set Type = direct\nend\n";
  }
} // namespace fe2dem::fem::testing
