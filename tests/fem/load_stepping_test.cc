// Adaptive load stepping: softening past the peak of a notched bar snaps back, which no
// displacement step can follow; the run must cut its steps, then stop cleanly with the last
// converged state in a checkpoint that a restart can read.
#include "fem/solid.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

using namespace fe2dem::fem;

TEST(LoadStepping, SnapBackStopsWithTheLastConvergedStateSaved)
{
  auto parameters = fe2dem::fem::testing::job(
      "set Dimension = 2\nsubsection Mesh\n set Type = notched bar\n set Length = 1\n"
      " set Width = 0.4\n set Coarse cell size = 0.1\n set Notch depth = 0.1\n"
      " set Notch width = 0.2\n set Global refinements = 1\nend\n"
      "subsection Boundary conditions\n set Displacement = 0: xy: 0; 1: x: 0 0, 1 1e-3\nend\n"
      "subsection Material\n set Model = damage\n set Young's modulus = 1e9\n"
      " subsection Damage\n  set Threshold strain = 1e-4\n  set Peak strain = 2e-4\n end\nend\n"
      "subsection Load stepping\n set Initial step = 0.05\n set Maximum step = 0.05\n"
      " set Minimum step = 1e-3\nend\n"
      "subsection Linear solver\n set Type = GMRES\nend\n");
  RunSummary summary;
  {
    Solid<2> solid(parameters, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    summary = solid.run();
    EXPECT_FALSE(summary.completed);
    EXPECT_GT(summary.time, 0.0);
    EXPECT_LT(summary.time, 1.0);
    EXPECT_EQ(solid.time(), summary.time);
    const auto &reports = solid.step_reports();
    EXPECT_TRUE(
        std::any_of(reports.begin(), reports.end(), [](const auto &r) { return !r.converged; }));
    EXPECT_FALSE(reports.back().converged);
    EXPECT_LT(reports.back().step_size, 2 * parameters.stepping.min_step);
  }
  EXPECT_NE(summary.message.find("Load stepping/Minimum step"), std::string::npos)
      << summary.message;
  EXPECT_NE(summary.message.find("last converged state"), std::string::npos) << summary.message;

  auto restart = parameters;
  restart.output.restart_from = parameters.output.directory + "/checkpoint";
  restart.output.directory += ".restart";
  Solid<2> resumed(restart, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  EXPECT_EQ(resumed.time(), summary.time);
}
