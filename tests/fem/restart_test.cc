// Checkpoint/restart: stopping at t = 0.4 and continuing from the checkpoint gives the same
// state at t = 1 as one uninterrupted run, bit for bit (same rank count), healing included.
#include "fem/solid.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace fe2dem::fem;
using fe2dem::fem::testing::notched_bar_with_healing;

TEST(Restart, ContinuesExactly)
{
  auto whole = fe2dem::fem::testing::job(notched_bar_with_healing(), ".whole");
  Solid<2> reference(whole, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  ASSERT_TRUE(reference.run().completed);

  auto first = fe2dem::fem::testing::job(notched_bar_with_healing(), ".first");
  first.stepping.end_time = 0.4; // a breakpoint: the step sequence is the same as in one run
  {
    Solid<2> solid(first, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    ASSERT_TRUE(solid.run().completed);
  }
  auto second = fe2dem::fem::testing::job(notched_bar_with_healing(), ".second");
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
  auto read = [](const std::string &path)
  {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  };
  EXPECT_EQ(read(second.output.directory + "/curve.csv"),
            read(whole.output.directory + "/curve.csv"));
}
