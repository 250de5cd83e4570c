// Adaptive FE², shared points (Material/RVE/Adaptivity/Sharing): a homogeneous element is
// answered by one RVE and equals the full run (with the replica's consistent tangent) bit for bit; a
// member beyond the reach leaves with the shared state, runs its gap at the loading rate and
// then its own increments, exactly as a standalone material point run that way; a restart and a
// run on two ranks continue bit for bit, with members leaving on the way.
#include "coupling/rve_material.h"
#include "coupling/shared_points.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

using namespace fe2dem;
using namespace fe2dem::coupling::testing;

namespace
{
  std::string sharing(const std::string &tolerance = "0.01")
  {
    return "  subsection Adaptivity\n   set Enabled = true\n   set Sharing = true\n"
           "   set Tolerance = " +
           tolerance + "\n  end\n";
  }

  /// Per converged step: points answered by DEM, shared points, and the RVEs they shared.
  std::vector<std::array<int, 3>> shared_modes(const std::string &log)
  {
    std::vector<std::array<int, 3>> steps;
    const std::regex line(R"(RVEs: (\d+) DEM, \d+ frozen, (\d+) shared by (\d+) RVEs)");
    for (std::sregex_iterator m(log.begin(), log.end(), line), end; m != end; ++m)
      steps.push_back({std::stoi((*m)[1]), std::stoi((*m)[2]), std::stoi((*m)[3])});
    return steps;
  }

  /// The 2 x 1 bar pulled to 1e-3 in 4 steps, its points of two samples (so that their strains
  /// differ and members leave), with @p extra lines of Material/RVE.
  std::string two_sample_bar_material(const std::string &extra)
  {
    std::string m = rve_material(extra);
    m.replace(m.find("set Seeds = 1"), 13, "set Seeds = 1, 2");
    return m;
  }
  std::string pulled_further()
  {
    std::string bar = pulled_bar();
    bar.replace(bar.find("1: x: 0 0, 1 4e-4"), 17, "1: x: 0 0, 1 4e-3");
    return bar;
  }
} // namespace

TEST(Sharing, AHomogeneousElementIsAnsweredByOneRVEAndEqualsTheFullRunBitForBit)
{
  // (a bar with free nodes is not homogeneous: a DEM sample's normal strains carry shear
  // stresses, which the symmetry faces cannot take, so its points' strains differ)
  // the full run with the tangent a replica uses (its first-order corrections need the
  // derivative of its own increment), so that both Newton iterations take the same path
  const std::string tangent = "  set Tangent = consistent\n";
  const fem::Parameters full_job = job(one_element(2), rve_material(tangent), ".full");
  const fem::Parameters shared_job =
      job(one_element(2), rve_material(tangent + sharing()), ".shared");
  auto full_material = rve_material_of<2>(full_job);
  auto shared_material = rve_material_of<2>(shared_job);
  const coupling::RveMaterial<2> &rve_full = *full_material, &rve_shared = *shared_material;
  fem::Solid<2> full(full_job, std::move(full_material), MPI_COMM_SELF, quiet());
  ASSERT_TRUE(full.run().completed);
  std::ostringstream log;
  fem::Solid<2> shared(shared_job, std::move(shared_material), MPI_COMM_SELF, log);
  ASSERT_TRUE(shared.run().completed);
  const auto steps = shared_modes(log.str());
  ASSERT_EQ(steps.size(), 5u); // the initial state and 4 steps
  for (const auto &[dem, followers, rves] : steps)
  {
    EXPECT_EQ(dem, 0);
    EXPECT_EQ(followers, 4); // the element's points
    EXPECT_EQ(rves, 1);
  }
  // the points' strains are equal here, so the gaps are zero and the answers the replica's
  EXPECT_EQ(stresses(shared), stresses(full));
  EXPECT_TRUE(read_file(shared_job.output.directory + "/curve.csv") ==
              read_file(full_job.output.directory + "/curve.csv"));
  // one RVE instead of four: the DEM work of one point (no check: no gap)
  EXPECT_EQ(4 * rve_shared.statistics().updates, rve_full.statistics().updates);
  EXPECT_EQ(4 * rve_shared.statistics().particle_steps, rve_full.statistics().particle_steps);
}


TEST(Sharing, AMemberThatLeavesRunsItsGapFromTheSharedStateThenItsOwnIncrements)
{
  // a tolerance no answer meets: the first check sends its member away, and the reach shrinks
  // so that members whose strains differ leave too
  const fem::Parameters p = job(pulled_bar(), rve_material(sharing("1e-12")));
  const auto material = rve_material_of<2>(p);
  std::vector<std::unique_ptr<fem::MaterialPoint<2>>> points;
  for (const double x : {0.2, 0.5, 0.8})
    points.push_back(material->create_point({dealii::Point<2>(x, 0.5), 1.0}));
  using Strain = dealii::SymmetricTensor<2, 2>;
  Strain e1;
  e1[0][0] = 1e-4;
  e1[1][1] = -2e-5;
  Strain delta;
  delta[0][0] = 2e-6; // the third point's strain differs by this
  const std::vector<Strain> step1 = {e1, e1, e1 + delta}, step2 = {2 * e1, 2 * e1 + delta, 3 * e1};
  std::vector<fem::MaterialResponse<2>> responses(points.size());
  auto evaluate = [&](const std::vector<Strain> &increments)
  {
    std::vector<fem::EvaluationRequest<2>> batch;
    for (std::size_t k = 0; k < points.size(); ++k)
      batch.push_back({points[k].get(), increments[k], &responses[k]});
    ASSERT_TRUE(material->evaluate({}, batch).accepted);
    for (auto &point : points)
      point->commit({});
  };
  auto mode = [&](std::size_t k) { return points[k]->internal_variables().end()[-2]; };
  evaluate(step1);
  for (std::size_t k = 0; k < points.size(); ++k)
    EXPECT_EQ(mode(k), 2) << k; // shared: no check yet, every member follows
  std::vector<Strain> increments(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    increments[k] = step2[k] - step1[k];
  evaluate(increments);
  EXPECT_NE(material->step_report().find("shared answers checked by DEM"), std::string::npos);
  // The cluster's state after step 1: its replica ran the midrange of the three strains.
  const Strain centre = 0.5 * (e1 + (e1 + delta));
  const dem::rve::LoadSettings load = material->get_parameters().load;
  auto cell = [](const Strain &e)
  {
    dem::Mat3 dG = dem::Mat3::Zero();
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int j = 0; j < 2; ++j)
        dG(i, j) = e[i][j];
    return dG;
  };
  int left = 0;
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    if (mode(k) != 1)
      continue;
    ++left;
    // a point that left: the shared state, its gap run in one increment's DEM steps (the gap
    // is smaller than the cluster's last step), then its own increment
    dem::rve::MaterialPoint standalone = material->samples()[0];
    standalone.apply(cell(centre), load);
    standalone.commit();
    standalone.apply(cell(step1[k] - centre), load);
    standalone.commit();
    const dem::Mat3 sigma = standalone.apply(cell(increments[k]), load);
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int j = i; j < 2; ++j)
        EXPECT_EQ(responses[k].stress[i][j], sigma(i, j)) << k << ": " << i << j;
  }
  EXPECT_GE(left, 2); // the checked member, and the one whose step 2 strain is far from the rest
}

TEST(Sharing, ARestartContinuesBitForBitWithMembersLeavingOnTheWay)
{
  const std::string material = two_sample_bar_material(sharing("1e-4"));
  const fem::Parameters whole_job = job(pulled_further(), material, ".whole");
  std::ostringstream log;
  fem::Solid<2> whole(whole_job, MPI_COMM_SELF, log);
  ASSERT_TRUE(whole.run().completed);
  const auto steps = shared_modes(log.str());
  ASSERT_EQ(steps.size(), 5u);
  EXPECT_EQ(steps[0][1], 8); // all shared at first, by the two samples' RVEs
  EXPECT_EQ(steps[0][2], 2);
  EXPECT_GT(steps.back()[0], 0); // and some left by the end
  fem::Parameters first = job(pulled_further(), material, ".first");
  first.stepping.end_time = 0.5;
  {
    fem::Solid<2> solid(first, MPI_COMM_SELF, quiet());
    ASSERT_TRUE(solid.run().completed);
  }
  fem::Parameters second = job(pulled_further(), material, ".second");
  second.output.restart_from = first.output.directory + "/checkpoint";
  fem::Solid<2> continued(second, MPI_COMM_SELF, quiet());
  ASSERT_TRUE(continued.run().completed);
  EXPECT_EQ(stresses(continued), stresses(whole));
  EXPECT_EQ(bits(continued.point_internal_variables()), bits(whole.point_internal_variables()));
  EXPECT_TRUE(read_file(second.output.directory + "/curve.csv") ==
              read_file(whole_job.output.directory + "/curve.csv"));
}

TEST(Ranks, SharedPointsOnTwoRanksEqualOneRankBitForBit)
{
  const int rank = int(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
    GTEST_SKIP() << "run with mpirun -np 2 (ctest coupling.Ranks)";
  std::string bar = pulled_further();
  bar.replace(bar.find("set Length = 2"), 14, "set Length = 4"); // 4 cells: both ranks own some
  bar.replace(bar.find("1 4e-3"), 6, "1 8e-3"); // the same strain
  const std::string material = two_sample_bar_material(sharing("1e-4"));
  const fem::Parameters world = job(bar, material, ".world");
  std::ostringstream log;
  fem::Solid<2> distributed(world, MPI_COMM_WORLD, log);
  ASSERT_TRUE(distributed.run().completed);
  const fem::Parameters alone = job(bar, material, ".rank" + std::to_string(rank));
  fem::Solid<2> serial(alone, MPI_COMM_SELF, quiet());
  ASSERT_TRUE(serial.run().completed);
  if (rank == 0)
  {
    const auto steps = shared_modes(log.str());
    ASSERT_FALSE(steps.empty());
    EXPECT_GT(steps.front()[1], 0); // the comparison covers shared points ...
    EXPECT_GT(steps.back()[0], 0);  // ... and members that left
  }
  EXPECT_EQ(distributed.boundary_results()[1].force, serial.boundary_results()[1].force);
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_EQ(read_file(world.output.directory + "/curve.csv"),
            read_file(alone.output.directory + "/curve.csv"));
}
