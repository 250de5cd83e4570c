// Threads and ranks: the RVEs' results do not depend on how many run at once, and a restart
// continues exactly (also on another rank count).
#include "helpers.h"

#include <gtest/gtest.h>

using namespace fe2dem;
using namespace fe2dem::coupling::testing;

namespace
{
  const std::string two_seeds = "  subsection Sample\n   set Seeds = 1, 2\n  end\n";

  std::string threads(unsigned int n)
  {
    return two_seeds + "  set Threads = " + std::to_string(n) + "\n";
  }

  /// A run stopped at t = 0.5 and continued from its checkpoint equals the run done at once.
  void expect_restart_continues_bit_for_bit(const std::string &material)
  {
    const fem::Parameters whole_job = job(pulled_bar(), rve_material(material), ".whole");
    fem::Solid<2> whole(whole_job, MPI_COMM_SELF, quiet());
    ASSERT_TRUE(whole.run().completed);
    fem::Parameters first = job(pulled_bar(), rve_material(material), ".first");
    first.stepping.end_time = 0.5;
    {
      fem::Solid<2> solid(first, MPI_COMM_SELF, quiet());
      ASSERT_TRUE(solid.run().completed);
    }
    fem::Parameters second = job(pulled_bar(), rve_material(material), ".second");
    second.output.restart_from = first.output.directory + "/checkpoint";
    fem::Solid<2> continued(second, MPI_COMM_SELF, quiet());
    EXPECT_EQ(continued.time(), 0.5);
    ASSERT_TRUE(continued.run().completed);
    EXPECT_EQ(stresses(continued), stresses(whole));
    EXPECT_EQ(continued.boundary_results()[1].force, whole.boundary_results()[1].force);
    EXPECT_EQ(bits(continued.point_internal_variables()), bits(whole.point_internal_variables()));
    EXPECT_EQ(read_file(second.output.directory + "/curve.csv"),
              read_file(whole_job.output.directory + "/curve.csv"));
  }
} // namespace

TEST(RveParallel, RestartContinuesBitForBit)
{
  expect_restart_continues_bit_for_bit(two_seeds);
}

TEST(RveParallel, RestartWithTheConsistentTangentContinuesBitForBit)
{
  // its tangents are of each iterate, not of the committed state the checkpoint holds
  expect_restart_continues_bit_for_bit(two_seeds + "  set Tangent = consistent\n");
}


TEST(RveParallel, TwoThreadsEqualOneThreadBitForBit)
{
  fem::Solid<2> one(job(pulled_bar(), rve_material(threads(1)), ".1"), MPI_COMM_SELF, quiet());
  ASSERT_TRUE(one.run().completed);
  fem::Solid<2> two(job(pulled_bar(), rve_material(threads(2)), ".2"), MPI_COMM_SELF, quiet());
  ASSERT_TRUE(two.run().completed);
  EXPECT_EQ(stresses(one), stresses(two));
  EXPECT_EQ(one.boundary_results()[1].force, two.boundary_results()[1].force);
  EXPECT_EQ(bits(one.point_internal_variables()), bits(two.point_internal_variables()));
  const std::string dir = "/fe2dem_coupling_tests/RveParallel.TwoThreadsEqualOneThreadBitForBit";
  EXPECT_EQ(read_file(std::filesystem::temp_directory_path().string() + dir + ".1/curve.csv"),
            read_file(std::filesystem::temp_directory_path().string() + dir + ".2/curve.csv"));
}

TEST(Ranks, TwoRanksEqualOneRankBitForBit)
{
  const int rank = int(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
    GTEST_SKIP() << "run with mpirun -np 2 (ctest coupling.Ranks)";
  std::string bar = pulled_bar();
  bar.replace(bar.find("set Length = 2"), 14, "set Length = 4"); // 4 cells: 2 per rank
  const fem::Parameters world = job(bar, rve_material(two_seeds), ".world");
  fem::Solid<2> distributed(world, MPI_COMM_WORLD, quiet());
  ASSERT_TRUE(distributed.run().completed);
  const fem::Parameters alone = job(bar, rve_material(two_seeds), ".rank" + std::to_string(rank));
  fem::Solid<2> serial(alone, MPI_COMM_SELF, quiet());
  ASSERT_TRUE(serial.run().completed);
  EXPECT_EQ(distributed.boundary_results()[1].force, serial.boundary_results()[1].force);
  EXPECT_EQ(distributed.mean_internal_variable(0), serial.mean_internal_variable(0));
  MPI_Barrier(MPI_COMM_WORLD); // rank 0 has written the distributed run's curve
  const std::string curve = read_file(alone.output.directory + "/curve.csv");
  EXPECT_FALSE(curve.empty());
  EXPECT_EQ(read_file(world.output.directory + "/curve.csv"), curve);
}

TEST(RveParallel, ABatchOnTwoThreadsEqualsTheSamePointsOneByOne)
{
  const fem::Parameters p = job(pulled_bar(), rve_material(threads(2)));
  const auto material = p.material.factory->create_2d({MPI_COMM_SELF, p.output.directory});
  std::vector<std::unique_ptr<fem::MaterialPoint<2>>> batch_points, single_points;
  std::vector<fem::MaterialResponse<2>> batch_responses(8), single_responses(8);
  std::vector<fem::EvaluationRequest<2>> batch;
  for (int q = 0; q < 8; ++q)
  {
    const fem::PointSite<2> site{dealii::Point<2>(0.1 * q, 0.3), 1.0};
    batch_points.push_back(material->create_point(site));
    single_points.push_back(material->create_point(site));
    dealii::SymmetricTensor<2, 2> de;
    de[0][0] = 1e-5 * (q + 1);
    de[0][1] = -3e-6 * q;
    batch.push_back({batch_points.back().get(), de, &batch_responses[q]});
  }
  const fem::EvaluationContext context{1, 1};
  ASSERT_TRUE(material->evaluate(context, batch).accepted);
  for (int q = 0; q < 8; ++q)
  {
    std::string reason;
    ASSERT_TRUE(single_points[q]->evaluate(context, batch[q].strain_increment, single_responses[q],
                                           reason));
    EXPECT_EQ(batch_responses[q].stress, single_responses[q].stress) << q;
    EXPECT_EQ(batch_responses[q].tangent, single_responses[q].tangent) << q;
  }
}

TEST(Ranks, RestartOnAnotherRankCount)
{
  // A checkpoint written by 2 ranks at t = 0.5, continued on 2 ranks and on each rank alone.
  const int rank = int(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
    GTEST_SKIP() << "run with mpirun -np 2 (ctest coupling.Ranks)";
  std::string bar = pulled_bar();
  bar.replace(bar.find("set Length = 2"), 14, "set Length = 4");
  fem::Parameters first = job(bar, rve_material(two_seeds), ".first");
  first.stepping.end_time = 0.5;
  {
    fem::Solid<2> solid(first, MPI_COMM_WORLD, quiet());
    ASSERT_TRUE(solid.run().completed);
  }
  fem::Parameters both = job(bar, rve_material(two_seeds), ".both");
  both.output.restart_from = first.output.directory + "/checkpoint";
  fem::Solid<2> on_two(both, MPI_COMM_WORLD, quiet());
  ASSERT_TRUE(on_two.run().completed);
  fem::Parameters alone = job(bar, rve_material(two_seeds), ".alone" + std::to_string(rank));
  alone.output.restart_from = first.output.directory + "/checkpoint";
  fem::Solid<2> on_one(alone, MPI_COMM_SELF, quiet());
  EXPECT_EQ(on_one.time(), 0.5);
  ASSERT_TRUE(on_one.run().completed);
  EXPECT_EQ(on_two.boundary_results()[1].force, on_one.boundary_results()[1].force);
  EXPECT_GT(on_one.boundary_results()[1].force[0], 0);
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_EQ(read_file(both.output.directory + "/curve.csv"),
            read_file(alone.output.directory + "/curve.csv"));
}
