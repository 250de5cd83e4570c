// Adaptive FE², shared points (Material/RVE/Adaptivity/Sharing): a homogeneous element (2D, 3D) is
// answered by one RVE and equals the full run (with the replica's consistent tangent) to
// round-off (in 2D bit for bit);
// a member the check finds beyond the tolerance runs its own RVE from the shared state (its gap
// first, at the loading rate), exactly as a standalone material point run that way; a restart
// from a checkpoint that holds a split cluster, a run on two ranks, and its checkpoint continued
// on one, all continue bit for bit.
#include "coupling/rve_material.h"
#include "coupling/shared_points.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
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
      steps.push_back({{std::stoi((*m)[1]), std::stoi((*m)[2]), std::stoi((*m)[3])}});
    return steps;
  }

  int most_rves(const std::vector<std::array<int, 3>> &steps)
  {
    int most = 0;
    for (const auto &step : steps)
      most = std::max(most, step[2]);
    return most;
  }

  /// Its points of two samples (so that their strains differ and members leave), with @p extra
  /// lines of Material/RVE.
  std::string two_sample_bar_material(const std::string &extra)
  {
    std::string m = rve_material(extra);
    m.replace(m.find("set Seeds = 1"), 13, "set Seeds = 1, 2");
    return m;
  }
  /// A 4 x 1 bar of 8 x 2 cells (64 points: clusters large enough to split) pulled to 2e-3.
  std::string pulled_further()
  {
    std::string bar = pulled_bar();
    bar.replace(bar.find("1: x: 0 0, 1 4e-4"), 17, "1: x: 0 0, 1 8e-3");
    bar.replace(bar.find("set Length = 2"), 14, "set Length = 4");
    bar.replace(bar.find("set Coarse cell size = 1"), 24, "set Coarse cell size = 0.5");
    return bar;
  }

  /// The bar pulled further, at a tolerance at which a cluster splits and its offspring lives
  /// on: the material, and the time of the first converged step that has one (a checkpoint
  /// there holds it). Which members leave together is a cascade of the checks' errors,
  /// sensitive to round-off (a machine's libraries move it), so the scenario is chosen among a
  /// few tolerances, the same on every rank (the runs are serial and bit-for-bit reproducible).
  struct SplitScenario
  {
    std::string material;
    double split_time = 0;
  };
  SplitScenario split_scenario()
  {
    const std::string rank =
        std::to_string(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
    for (const char *tolerance : {"3e-4", "2.5e-4", "4e-4", "7e-4", "2e-4", "5e-4"})
    {
      const std::string material = two_sample_bar_material(sharing(tolerance));
      std::ostringstream log;
      fem::Solid<2> solid(job(pulled_further(), material, ".scenario" + rank), MPI_COMM_SELF, log);
      if (!solid.run().completed)
        continue;
      const auto steps = shared_modes(log.str()); // the initial state, then steps of 0.25
      for (std::size_t k = 1; k + 1 < steps.size(); ++k)
        if (steps[k][2] > 2 && steps.back()[0] > 0)
          return {material, 0.25 * double(k)};
    }
    ADD_FAILURE() << "no tolerance splits a cluster of the pulled bar before its last step";
    return {};
  }
} // namespace

namespace
{
  template <int dim>
  void expect_a_homogeneous_element_shared_equals_the_full_run()
  {
    // (a bar with free nodes is not homogeneous: a DEM sample's normal strains carry shear
    // stresses, which the symmetry faces cannot take, so its points' strains differ)
    // the full run with the tangent a replica uses (its first-order corrections need the
    // derivative of its own increment), so that both Newton iterations take the same path
    const std::string tangent = "  set Tangent = consistent\n";
    const fem::Parameters full_job = job(one_element(dim), rve_material(tangent), ".full");
    const fem::Parameters shared_job =
        job(one_element(dim), rve_material(tangent + sharing()), ".shared");
    auto full_material = rve_material_of<dim>(full_job);
    auto shared_material = rve_material_of<dim>(shared_job);
    const coupling::RveMaterial<dim> &rve_full = *full_material, &rve_shared = *shared_material;
    fem::Solid<dim> full(full_job, std::move(full_material), MPI_COMM_SELF, quiet());
    ASSERT_TRUE(full.run().completed);
    std::ostringstream log;
    fem::Solid<dim> shared(shared_job, std::move(shared_material), MPI_COMM_SELF, log);
    ASSERT_TRUE(shared.run().completed);
    const auto steps = shared_modes(log.str());
    ASSERT_EQ(steps.size(), 5u); // the initial state and 4 steps
    for (const auto &[dem, followers, rves] : steps)
    {
      EXPECT_EQ(dem, 0);
      EXPECT_EQ(followers, 1 << dim); // the element's points
      EXPECT_EQ(rves, 1);
    }
    // the answers are the replica's, corrected by gaps of round-off
    const auto a = stresses(full), b = stresses(shared);
    ASSERT_EQ(a.size(), b.size());
    double largest = 0;
    for (const double v : a)
      largest = std::max(largest, std::abs(v));
    for (std::size_t k = 0; k < a.size(); ++k)
      EXPECT_NEAR(b[k], a[k], 1e-12 * largest) << k;
    // one RVE instead of 2^dim: the DEM work of one point, and of the check (two runs a step)
    // where round-off leaves a gap
    const auto per_point = rve_full.statistics().updates >> dim;
    EXPECT_GE(rve_shared.statistics().updates, per_point);
    EXPECT_LE(rve_shared.statistics().updates, per_point + 2 * 4);
    if constexpr (dim == 2) // there the points' strains are equal to the bit: no gap, no check
    {
      EXPECT_EQ(b, a);
      EXPECT_EQ(rve_shared.statistics().updates, per_point);
    }
  }
} // namespace

TEST(Sharing, AHomogeneousElementIsAnsweredByOneRVEAndEqualsTheFullRunToRoundOff2D)
{
  expect_a_homogeneous_element_shared_equals_the_full_run<2>();
}

TEST(Sharing, AHomogeneousElementIsAnsweredByOneRVEAndEqualsTheFullRunToRoundOff3D)
{
  expect_a_homogeneous_element_shared_equals_the_full_run<3>();
}

TEST(Sharing, ACheckedMemberBeyondTheToleranceRunsItsOwnRVEFromTheSharedState)
{
  // a tolerance no answer meets: the first check sends its member away, with the state that
  // ran its gap
  const fem::Parameters p = job(pulled_bar(), rve_material(sharing("1e-12")));
  const auto material = rve_material_of<2>(p);
  using Strain = dealii::SymmetricTensor<2, 2>;
  // six points (a cluster must serve at least as many as its replica's 4 runs per iterate); the one
  // the check picks among equally far members (the smallest position key) gets the odd strain
  std::vector<dealii::Point<2>> at;
  for (int k = 0; k < 6; ++k)
    at.emplace_back(0.1 + 0.15 * k, 0.5);
  std::sort(at.begin(), at.end(),
            [&](const auto &a, const auto &b)
            { return material->position_key(a) < material->position_key(b); });
  std::vector<std::unique_ptr<fem::MaterialPoint<2>>> points;
  for (const auto &x : at)
    points.push_back(material->create_point({x, 1.0}));
  // binary fractions, so that the centre and the gaps are exact and every member equally far
  Strain e1, delta;
  e1[0][0] = std::ldexp(1.0, -13);
  e1[1][1] = -std::ldexp(1.0, -15);
  delta[0][0] = std::ldexp(1.0, -19);
  std::vector<Strain> step1(points.size(), e1);
  step1[0] += delta;
  std::vector<fem::MaterialResponse<2>> responses(points.size());
  auto evaluate = [&](const std::vector<Strain> &increments, const double time)
  {
    std::vector<fem::EvaluationRequest<2>> batch;
    for (std::size_t k = 0; k < points.size(); ++k)
      batch.push_back({points[k].get(), increments[k], &responses[k]});
    const fem::EvaluationContext context{time, 1, 1};
    ASSERT_TRUE(material->evaluate(context, batch).accepted);
    for (auto &point : points)
      point->commit(context);
    material->finish_commit(context);
  };
  auto mode = [&](std::size_t k) { return points[k]->internal_variables().end()[-2]; };
  evaluate(step1, 1);
  EXPECT_NE(material->step_report().find("0 DEM, 0 frozen, 6 shared by 1 RVEs"), std::string::npos);
  // step 2: the same increment everywhere; the check before it sends the odd point away, and
  // the five left have equal strains (no gap, whatever the reach)
  evaluate(std::vector<Strain>(points.size(), e1), 2);
  const std::string report = material->step_report();
  EXPECT_NE(report.find("1 DEM, 0 frozen, 5 shared by 1 RVEs"), std::string::npos) << report;
  EXPECT_NE(report.find("shared answers checked by DEM"), std::string::npos) << report;
  EXPECT_EQ(mode(0), 1);
  for (std::size_t k = 1; k < points.size(); ++k)
    EXPECT_EQ(mode(k), 2) << k;
  // The odd point as a standalone material point: the cluster's state after step 1 (its
  // replica ran the midrange of the strains), its gap run in one increment's DEM steps (the gap
  // is smaller than the cluster's last step), then its own increment.
  const Strain centre = e1 + 0.5 * delta;
  const dem::rve::LoadSettings load = material->get_parameters().load;
  auto cell = [](const Strain &e)
  {
    dem::Mat3 dG = dem::Mat3::Zero();
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int j = 0; j < 2; ++j)
        dG(i, j) = e[i][j];
    return dG;
  };
  dem::rve::MaterialPoint standalone = material->samples()[0];
  standalone.apply(cell(centre), load);
  standalone.commit();
  standalone.apply(cell(step1[0] - centre), load);
  standalone.commit();
  const dem::Mat3 sigma = standalone.apply(cell(e1), load);
  for (unsigned int i = 0; i < 2; ++i)
    for (unsigned int j = i; j < 2; ++j)
      EXPECT_EQ(responses[0].stress[i][j], sigma(i, j)) << i << j;
}

TEST(Sharing, ARestartContinuesBitForBitWithMembersLeavingOnTheWay)
{
  const auto [material, split_time] = split_scenario();
  ASSERT_GT(split_time, 0);
  const fem::Parameters whole_job = job(pulled_further(), material, ".whole");
  std::ostringstream log;
  fem::Solid<2> whole(whole_job, MPI_COMM_SELF, log);
  ASSERT_TRUE(whole.run().completed);
  const auto steps = shared_modes(log.str());
  ASSERT_EQ(steps.size(), 5u);
  EXPECT_EQ(steps[0][1], 64); // all shared at first, by the two samples' RVEs
  EXPECT_EQ(steps[0][2], 2);
  EXPECT_GT(steps.back()[0], 0);  // by the end some run their own RVEs ...
  EXPECT_GT(most_rves(steps), 2); // ... and a cluster split on the way
  fem::Parameters first = job(pulled_further(), material, ".first");
  first.stepping.end_time = split_time; // its checkpoint holds a split cluster
  {
    fem::Solid<2> solid(first, MPI_COMM_SELF, quiet());
    ASSERT_TRUE(solid.run().completed);
  }
  expect_restart_ends_as(pulled_further(), material, first, whole, whole_job);
}

TEST(Ranks, SharedPointsOnTwoRanksEqualOneRankBitForBitAlsoAfterARestartOnOne)
{
  const int rank = int(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
    GTEST_SKIP() << "run with mpirun -np 2 (ctest coupling.Ranks)";
  const std::string bar = pulled_further();
  const auto [material, split_time] = split_scenario();
  ASSERT_GT(split_time, 0);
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
    EXPECT_GT(steps.back()[0], 0);  // ... members that left ...
    EXPECT_GT(most_rves(steps), 2); // ... and a split cluster
  }
  EXPECT_EQ(distributed.boundary_results()[1].force, serial.boundary_results()[1].force);
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_EQ(read_file(world.output.directory + "/curve.csv"),
            read_file(alone.output.directory + "/curve.csv"));
  // a checkpoint of the two ranks, holding a split cluster, continued on each alone
  fem::Parameters first = job(bar, material, ".first");
  first.stepping.end_time = split_time;
  {
    fem::Solid<2> solid(first, MPI_COMM_WORLD, quiet());
    ASSERT_TRUE(solid.run().completed);
  }
  fem::Parameters continued = job(bar, material, ".continued" + std::to_string(rank));
  continued.output.restart_from = first.output.directory + "/checkpoint";
  fem::Solid<2> on_one(continued, MPI_COMM_SELF, quiet());
  ASSERT_TRUE(on_one.run().completed);
  EXPECT_EQ(read_file(continued.output.directory + "/curve.csv"),
            read_file(alone.output.directory + "/curve.csv"));
}

TEST(Sharing, ACheckpointOfSharedPointsRefusesARestartWithoutSharing)
{
  const fem::Parameters first = job(pulled_bar(), rve_material(sharing()), ".first");
  {
    fem::Solid<2> solid(first, MPI_COMM_SELF, quiet());
    ASSERT_TRUE(solid.run().completed);
  }
  fem::Parameters second = job(pulled_bar(), rve_material(), ".second");
  second.output.restart_from = first.output.directory + "/checkpoint";
  try
  {
    fem::Solid<2> solid(second, MPI_COMM_SELF, quiet());
    FAIL() << "restarted without sharing";
  }
  catch (const std::exception &e)
  {
    EXPECT_NE(std::string(e.what()).find("Material/RVE/Adaptivity/Sharing = true"),
              std::string::npos)
        << e.what();
  }
}

TEST(Sharing, HealingAtATimeHealsTheReplicaAndWithItEveryMember)
{
  const std::string healing =
      "  subsection Healing\n   set Trigger = time\n   set Time = 0.5\n   set Adhesion = 5e6\n"
      "  end\n";
  std::ostringstream log;
  fem::Solid<2> solid(job(pulled_bar(), rve_material(healing + sharing())), MPI_COMM_SELF, log);
  ASSERT_TRUE(solid.run().completed);
  const auto steps = shared_modes(log.str());
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.back()[1], 8); // still shared after healing: one sample, one cluster
  for (const auto &v : solid.point_internal_variables()) // ..., kc, ..., healed, sample, mode
  {
    EXPECT_EQ(v[7], 5e6) << "kc";
    EXPECT_EQ(v[9], 1.0) << "healed";
    EXPECT_EQ(v[11], 2.0) << "mode";
  }
}
