// Checkpoint/restart: stopping at t = 0.4 and continuing from the checkpoint gives the same
// state at t = 1 as one uninterrupted run, bit for bit (same rank count), healing included.
#include "fem/solid.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace fe2dem::fem;

namespace
{
  const std::string job_text =
    "set Dimension = 2\nsubsection Mesh\n set Type = notched bar\n set Length = 1\n"
    " set Width = 0.4\n set Coarse cell size = 0.1\n set Notch depth = 0.1\n"
    " set Notch width = 0.2\n set Global refinements = 1\nend\n"
    "subsection Boundary conditions\n set Displacement = 0: xy: 0; 1: x: 0 0, 0.4 3e-4, 0.6 0, 1 3e-4\n"
    "end\nsubsection Material\n set Model = damage\n set Young's modulus = 1e9\n"
    " subsection Damage\n  set Threshold strain = 1e-4\n  set Peak strain = 2e-3\n"
    "  set Healing trigger = time\n  set Healing time = 0.6\n  set Healing fraction = 0.5\n"
    " end\nend\n"
    "subsection Load stepping\n set Initial step = 0.1\n set Maximum step = 0.2\nend\n";
} // namespace

TEST(Restart, ContinuesExactly)
{
  auto whole = fe2dem::fem::testing::job(job_text, ".whole");
  Solid<2> reference(whole, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  ASSERT_TRUE(reference.run().completed);

  auto first = fe2dem::fem::testing::job(job_text, ".first");
  first.stepping.end_time = 0.4; // a breakpoint: the step sequence is the same as in one run
  {
    Solid<2> solid(first, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    ASSERT_TRUE(solid.run().completed);
  }
  auto second = fe2dem::fem::testing::job(job_text, ".second");
  second.output.restart_from = first.output.directory + "/checkpoint";
  Solid<2> continued(second, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  EXPECT_EQ(continued.time(), 0.4);
  ASSERT_TRUE(continued.run().completed);

  EXPECT_EQ(continued.time(), reference.time());
  auto difference = continued.get_solution();
  difference -= reference.get_solution();
  EXPECT_EQ(difference.linfty_norm(), 0.0);
  EXPECT_EQ(continued.boundary_results()[1].force, reference.boundary_results()[1].force);
  EXPECT_EQ(continued.mean_internal_variable(0), reference.mean_internal_variable(0));
  EXPECT_EQ(continued.mean_internal_variable(3), 1.0) << "healing happened after the restart";
  // The curve continues the first part's rows: identical to the uninterrupted one.
  auto read = [](const std::string &path) {
    std::ifstream      in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  };
  EXPECT_EQ(read(second.output.directory + "/curve.csv"), read(whole.output.directory + "/curve.csv"));
}
