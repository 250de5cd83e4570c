// Run on 2 MPI ranks (ctest fem.Parallel): the distributed solution equals a serial solution,
// computed on each rank alone (MPI_COMM_SELF): to round-off with the distributed Krylov solvers,
// bit for bit with the direct one.
#include "fem/solid.h"
#include "helpers.h"

#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>

using namespace fe2dem::fem;
using fe2dem::fem::testing::contents;

namespace
{
  const std::string notched_bar_job =
      "set Dimension = 2\nsubsection Mesh\n set Type = notched bar\n set Length = 1\n"
      " set Width = 0.4\n set Coarse cell size = 0.1\n set Notch depth = 0.1\n"
      " set Notch width = 0.2\n set Global refinements = 2\nend\n"
      "subsection Boundary conditions\n set Displacement = 0: xy: 0; 1: x: 0 0, 1 2.5e-4\nend\n"
      "subsection Material\n set Model = damage\n set Young's modulus = 1e9\n"
      " subsection Damage\n  set Threshold strain = 1e-4\n  set Peak strain = 2e-3\n end\nend\n"
      "subsection Load stepping\n set Initial step = 0.25\n set Maximum step = 0.25\nend\n"
      "subsection Newton\n set Residual tolerance = 1e-11\n set Increment tolerance = 1e-11\nend\n"
      "subsection Linear solver\n set Type = GMRES\n set Relative tolerance = 1e-12\nend\n";

  struct Summary
  {
    double force, mean_damage, displacement_norm;
  };

  Summary solve(MPI_Comm comm, const std::string &suffix)
  {
    Solid<2> solid(fe2dem::fem::testing::job(notched_bar_job, suffix), comm,
                   fe2dem::fem::testing::quiet());
    EXPECT_TRUE(solid.run().completed);
    const auto &tria = solid.get_dof_handler().get_triangulation();
    dealii::Vector<double> cells(tria.n_active_cells());
    dealii::VectorTools::integrate_difference(solid.get_mapping(), solid.get_dof_handler(),
                                              solid.get_solution(),
                                              dealii::Functions::ZeroFunction<2>(2), cells,
                                              dealii::QGauss<2>(3), dealii::VectorTools::L2_norm);
    return {solid.boundary_results()[1].force[0], solid.mean_internal_variable(0),
            dealii::VectorTools::compute_global_error(tria, cells, dealii::VectorTools::L2_norm)};
  }

  struct Continuation
  {
    dealii::Tensor<1, 2> force, reference_force;
    double damage, reference_damage;
    std::string curve, reference_curve;
  };

  // A checkpoint written by 2 ranks at t = 0.4, continued by each rank alone to t = 1, against
  // one rank from t = 0.
  Continuation continue_on_one_rank(const std::string &job)
  {
    using fe2dem::fem::testing::quiet;
    auto first = fe2dem::fem::testing::job(job, ".first");
    first.stepping.end_time = 0.4;
    {
      Solid<2> solid(first, MPI_COMM_WORLD, quiet());
      EXPECT_TRUE(solid.run().completed);
    }
    const std::string suffix =
        ".rank" + std::to_string(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
    const auto whole = fe2dem::fem::testing::job(job, suffix + ".whole");
    Solid<2> reference(whole, MPI_COMM_SELF, quiet());
    EXPECT_TRUE(reference.run().completed);
    auto second = fe2dem::fem::testing::job(job, suffix + ".second");
    second.output.restart_from = first.output.directory + "/checkpoint";
    Solid<2> continued(second, MPI_COMM_SELF, quiet());
    EXPECT_EQ(continued.time(), 0.4);
    EXPECT_TRUE(continued.run().completed);
    return {continued.boundary_results()[1].force,
            reference.boundary_results()[1].force,
            continued.mean_internal_variable(0),
            reference.mean_internal_variable(0),
            contents(second.output.directory + "/curve.csv"),
            contents(whole.output.directory + "/curve.csv")};
  }
} // namespace

TEST(Parallel, TwoRanksEqualOneRank)
{
  const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
    GTEST_SKIP() << "run with mpirun -np 2 (ctest fem.Parallel)";
  const Summary distributed = solve(MPI_COMM_WORLD, ".world");
  const Summary serial = solve(MPI_COMM_SELF, ".rank" + std::to_string(rank));
  EXPECT_GT(serial.mean_damage, 1e-3) << "the test needs active damage";
  EXPECT_NEAR(distributed.force, serial.force, 1e-10 * std::abs(serial.force));
  EXPECT_NEAR(distributed.mean_damage, serial.mean_damage, 1e-10 * serial.mean_damage);
  EXPECT_NEAR(distributed.displacement_norm, serial.displacement_norm,
              1e-10 * serial.displacement_norm);
}

TEST(Parallel, RestartOnAnotherRankCount)
{
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
    GTEST_SKIP() << "run with mpirun -np 2 (ctest fem.Parallel)";
  const Continuation c = continue_on_one_rank(fe2dem::fem::testing::notched_bar_with_healing());
  EXPECT_NEAR(c.force[0], c.reference_force[0], 1e-10 * std::abs(c.reference_force[0]));
  EXPECT_NEAR(c.damage, c.reference_damage, 1e-12);
}

namespace
{
  std::string with_direct_solver(std::string job)
  {
    const std::string gmres = "set Type = GMRES";
    job.replace(job.find(gmres), gmres.size(), "set Type = direct");
    return job;
  }
} // namespace

TEST(Parallel, DirectSolverTwoRanksEqualOneRankBitForBit)
{
  // Linear solver/Type = direct sums and solves in an order no partition changes
  // (fem/ordered_system.h): the curve, the Newton iterations and the damage are the same to
  // the last bit. The damage job is its own test case: its points have no history the RVE
  // tests would share.
  const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
    GTEST_SKIP() << "run with mpirun -np 2 (ctest fem.Parallel)";
  const std::string job = with_direct_solver(notched_bar_job);
  const auto world = fe2dem::fem::testing::job(job, ".world");
  Solid<2> distributed(world, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  ASSERT_TRUE(distributed.run().completed);
  const auto alone = fe2dem::fem::testing::job(job, ".rank" + std::to_string(rank));
  Solid<2> serial(alone, MPI_COMM_SELF, fe2dem::fem::testing::quiet());
  ASSERT_TRUE(serial.run().completed);
  EXPECT_GT(serial.mean_internal_variable(0), 1e-3) << "the test needs active damage";
  EXPECT_EQ(distributed.mean_internal_variable(0), serial.mean_internal_variable(0));
  EXPECT_EQ(distributed.boundary_results()[1].force, serial.boundary_results()[1].force);
  EXPECT_EQ(distributed.boundary_results()[1].mean_displacement,
            serial.boundary_results()[1].mean_displacement);
  MPI_Barrier(MPI_COMM_WORLD); // rank 0 has written the distributed run's curve
  const std::string curve = contents(alone.output.directory + "/curve.csv");
  EXPECT_FALSE(curve.empty());
  EXPECT_EQ(contents(world.output.directory + "/curve.csv"), curve);
}

TEST(Parallel, DirectSolverRestartOnAnotherRankCountBitForBit)
{
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
    GTEST_SKIP() << "run with mpirun -np 2 (ctest fem.Parallel)";
  const Continuation c =
      continue_on_one_rank(with_direct_solver(fe2dem::fem::testing::notched_bar_with_healing()));
  EXPECT_EQ(c.force, c.reference_force);
  EXPECT_EQ(c.damage, c.reference_damage);
  EXPECT_FALSE(c.curve.empty());
  EXPECT_EQ(c.curve, c.reference_curve);
}

TEST(Parallel, PathFollowingTwoRanksEqualOneRankBitForBit)
{
  // The opening is read where its nodes are owned and the load factor follows from it: the
  // same curve, load factors included, to the last bit on 2 ranks as on 1, past the snap-back.
  const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
    GTEST_SKIP() << "run with mpirun -np 2 (ctest fem.Parallel)";
  auto world =
      fe2dem::fem::testing::job(fe2dem::fem::testing::notched_bar_past_snap_back(1), ".world");
  world.stepping.end_time = 0.3; // past the snap-back (t = 0.2)
  Solid<2> distributed(world, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  ASSERT_TRUE(distributed.run().completed);
  auto alone = fe2dem::fem::testing::job(fe2dem::fem::testing::notched_bar_past_snap_back(1),
                                         ".rank" + std::to_string(rank));
  alone.stepping.end_time = 0.3;
  Solid<2> serial(alone, MPI_COMM_SELF, fe2dem::fem::testing::quiet());
  ASSERT_TRUE(serial.run().completed);
  MPI_Barrier(MPI_COMM_WORLD); // rank 0 has written the distributed run's curve
  const std::string curve = contents(alone.output.directory + "/curve.csv");
  EXPECT_NE(curve.find("load_factor,opening"), std::string::npos);
  EXPECT_EQ(contents(world.output.directory + "/curve.csv"), curve);
}
