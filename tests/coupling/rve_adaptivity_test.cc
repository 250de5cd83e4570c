// Adaptive FE², frozen points (Material/RVE/Adaptivity): off and on-but-never-trusting are the
// full FE² run bit for bit; a bar compressed into plasticity, unloaded and reloaded past its
// largest strain freezes its points on the traversed unloading branch only, runs DEM again in the
// step that leaves it, and stays within the tolerance of the full run; a restart inside a frozen
// stretch and a run on two ranks continue exactly.
#include "coupling/rve_material.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

using namespace fe2dem;
using namespace fe2dem::coupling::testing;

namespace
{
  /// The 2 x 1 bar of pulled_bar() compressed along x by the piecewise linear displacement
  /// @p program of face 1 in steps of 0.05.
  std::string cycled_bar(const std::string &program, const std::string &length = "2")
  {
    std::string bar = pulled_bar();
    bar.replace(bar.find("1: x: 0 0, 1 4e-4"), 17, "1: x: " + program);
    bar.replace(bar.find("set Length = 2"), 14, "set Length = " + length);
    for (const std::string step : {"Initial step = ", "Maximum step = "})
      bar.replace(bar.find(step + "0.25"), step.size() + 4, step + "0.05");
    return bar;
  }

  // -1.5 % axial strain (plastic) at t = 0.4, unloaded to -1 % at t = 0.7, reloaded past -1.5 %
  // from t = 0.85 on
  const std::string into_plasticity = "0 0, 0.4 -3e-2, 0.7 -2e-2, 1 -4.5e-2";

  std::string adaptivity(const std::string &tolerance, const std::string &more = "")
  {
    return "  subsection Adaptivity\n   set Enabled = true\n   set Tolerance = " + tolerance +
           "\n" + more + "  end\n";
  }

  /// Per converged step (from step 1): how many points ran DEM and how many were frozen.
  std::vector<std::pair<int, int>> modes(const std::string &log)
  {
    std::vector<std::pair<int, int>> steps;
    const std::regex line(R"(RVEs: (\d+) DEM, (\d+) frozen)");
    for (std::sregex_iterator m(log.begin(), log.end(), line), end; m != end; ++m)
      steps.emplace_back(std::stoi((*m)[1]), std::stoi((*m)[2]));
    return steps;
  }

  std::vector<double> column(const std::string &curve_csv, const std::string &name)
  {
    std::istringstream in(read_file(curve_csv));
    std::string header, row;
    std::getline(in, header);
    std::size_t index = 0, at = 0;
    for (std::size_t c;
         (c = header.find(',', at)) != std::string::npos && header.substr(at, c - at) != name;
         at = c + 1)
      ++index;
    std::vector<double> values;
    while (std::getline(in, row))
    {
      std::istringstream cells(row);
      std::string cell;
      for (std::size_t k = 0; k <= index; ++k)
        std::getline(cells, cell, ',');
      values.push_back(std::stod(cell));
    }
    return values;
  }
} // namespace

namespace
{
  /// The bar loaded into plasticity, unloaded and reloaded, in full FE² and with adaptivity at
  /// @p tolerance (@p extra: lines of Material/RVE for both): both runs' jobs, stresses and the
  /// adaptive run's log.
  struct FullAndAdaptive
  {
    fem::Parameters full_job, adaptive_job;
    std::vector<double> full, adaptive;
    std::string log;
  };

  FullAndAdaptive full_and_adaptive(const std::string &tolerance, const std::string &extra = "",
                                    const std::string &adaptivity_lines = "")
  {
    const std::string bar = cycled_bar(into_plasticity);
    FullAndAdaptive r{
        job(bar, rve_material(extra), ".full"),
        job(bar, rve_material(extra + adaptivity(tolerance, adaptivity_lines)), ".adaptive"),
        {},
        {},
        {}};
    fem::Solid<2> full(r.full_job, MPI_COMM_SELF, quiet());
    EXPECT_TRUE(full.run().completed);
    std::ostringstream log;
    fem::Solid<2> adaptive(r.adaptive_job, MPI_COMM_SELF, log);
    EXPECT_TRUE(adaptive.run().completed);
    r.full = stresses(full);
    r.adaptive = stresses(adaptive);
    r.log = log.str();
    return r;
  }

  /// Per step: the adaptive run's force less the full run's, relative to the full run's peak.
  std::vector<double> force_errors(const FullAndAdaptive &r)
  {
    const auto f = column(r.adaptive_job.output.directory + "/curve.csv", "F1_x");
    const auto f_full = column(r.full_job.output.directory + "/curve.csv", "F1_x");
    EXPECT_EQ(f.size(), f_full.size());
    const double peak = std::abs(*std::min_element(f_full.begin(), f_full.end()));
    std::vector<double> errors;
    for (std::size_t k = 0; k < std::min(f.size(), f_full.size()); ++k)
      errors.push_back(std::abs(f[k] - f_full[k]) / peak);
    return errors;
  }
} // namespace

TEST(Adaptivity, OffAndZeroToleranceAreTheFullRunBitForBit)
{
  // steps cut too (refused increments above 1.5e-3): a cut re-evaluates every point at its
  // committed strain, the one place a zero-width range would cover
  const FullAndAdaptive r = full_and_adaptive("0", "  set Maximum strain increment = 1.5e-3\n");
  EXPECT_NE(r.log.find("cutting the step"), std::string::npos);
  for (const auto &[dem, frozen] : modes(r.log))
    EXPECT_EQ(frozen, 0); // tolerance 0 trusts no range
  EXPECT_EQ(r.adaptive, r.full);
  EXPECT_TRUE(read_file(r.adaptive_job.output.directory + "/curve.csv") ==
              read_file(r.full_job.output.directory + "/curve.csv"));
}

TEST(Adaptivity, LoadingRunsDEMReloadingInsideTheRangeFreezesAndLeavingItRunsDEMInThatStep)
{
  const FullAndAdaptive r = full_and_adaptive("0.01");
  const auto steps = modes(r.log);
  ASSERT_EQ(steps.size(), 21u);
  const std::pair<int, int> dem{8, 0}, frozen{0, 8};
  // Step 0 (the initial state) and steps 1-8 (t = 0.05-0.4), the plastic loading: monotonic,
  // never trusted, DEM, the full run's results bit for bit.
  for (std::size_t k = 0; k <= 8; ++k)
    EXPECT_EQ(steps[k], dem) << "step " << k;
  // Steps 9-14 unload (a point whose reversal the model predicts within the tolerance may
  // freeze there already); steps 15, 16 (t = 0.75, 0.8) reload inside the range: frozen; step 17
  // (t = 0.85) passes the largest strain reached: DEM, as every step after.
  EXPECT_EQ(steps[15], frozen);
  EXPECT_EQ(steps[16], frozen);
  for (std::size_t k = 17; k < steps.size(); ++k)
    EXPECT_EQ(steps[k], dem) << "step " << k;
  // The force within the tolerance of the full run (measured: 0.35 % of the peak)
  const std::vector<double> errors = force_errors(r);
  for (std::size_t k = 0; k < errors.size(); ++k)
  {
    EXPECT_LE(errors[k], 0.01) << "step " << k;
    if (k <= 8)
    {
      EXPECT_EQ(errors[k], 0) << "step " << k; // before any point could freeze: the same run
    }
  }
}

TEST(Adaptivity, ExtrapolatedTheMonotonicUnloadingFreezesAfterTwoPredictedIncrements)
{
  const FullAndAdaptive r = full_and_adaptive("0.01", "", "   set Extrapolate unloading = true\n");
  // (read before the run without extrapolation writes over the same scratch directories)
  const std::vector<double> errors = force_errors(r);
  const FullAndAdaptive plain = full_and_adaptive("0.01");
  const auto steps = modes(r.log), plain_steps = modes(plain.log);
  ASSERT_EQ(steps.size(), 21u);
  ASSERT_EQ(plain_steps.size(), 21u);
  // Steps 1-11: as without extrapolation. The unloading begins at step 9 (t = 0.45); the 6 points
  // whose reversal the model missed open their unloading branches there, and their next two
  // increments (steps 10, 11) run DEM and are predicted.
  for (std::size_t k = 0; k <= 11; ++k)
    EXPECT_EQ(steps[k], plain_steps[k]) << "step " << k;
  // Step 12 (t = 0.6) unloads on beyond those states: all 8 points answer from their models,
  // where without extrapolation the 6 run DEM.
  EXPECT_EQ(plain_steps[12], (std::pair<int, int>{6, 2}));
  EXPECT_EQ(steps[12], (std::pair<int, int>{0, 8}));
  // The DEM checks of the extrapolated stretch (steps 13, 14, where points pass the reach or
  // run after) find its predictions within the tolerance
  const std::regex check(R"(largest stress error (\S+))");
  std::vector<double> checked;
  for (std::sregex_iterator m(r.log.begin(), r.log.end(), check), end; m != end; ++m)
    checked.push_back(std::stod((*m)[1]));
  ASSERT_GE(checked.size(), 2u);
  EXPECT_LE(checked[0], 0.01);
  EXPECT_LE(checked[1], 0.01);
  // fewer DEM point-steps in all, and the force within the tolerance of the full run (measured:
  // 0.19 % of the peak)
  int dem = 0, plain_dem = 0;
  for (std::size_t k = 0; k < steps.size(); ++k)
  {
    dem += steps[k].first;
    plain_dem += plain_steps[k].first;
  }
  EXPECT_LT(dem, plain_dem);
  for (std::size_t k = 0; k < errors.size(); ++k)
    EXPECT_LE(errors[k], 0.01) << "step " << k;
}

TEST(Adaptivity, ARestartInAFrozenStretchContinuesBitForBit)
{
  const std::string bar = cycled_bar(into_plasticity);
  const fem::Parameters whole_job = job(bar, rve_material(adaptivity("0.01")), ".whole");
  fem::Solid<2> whole(whole_job, MPI_COMM_SELF, quiet());
  ASSERT_TRUE(whole.run().completed);
  fem::Parameters first = job(bar, rve_material(adaptivity("0.01")), ".first");
  // the first frozen step (its strain pending), at the time the whole run sums to
  first.stepping.end_time = 0;
  for (int step = 0; step < 15; ++step)
    first.stepping.end_time += 0.05;
  {
    fem::Solid<2> solid(first, MPI_COMM_SELF, quiet());
    ASSERT_TRUE(solid.run().completed);
    for (const auto &v : solid.point_internal_variables()) // ..., mode, frozen_steps
    {
      EXPECT_EQ(v[v.size() - 2], 0); // frozen
      EXPECT_EQ(v.back(), 1);
    }
  }
  expect_restart_ends_as(bar, rve_material(adaptivity("0.01")), first, whole, whole_job);
}

TEST(Ranks, AdaptiveRunOnTwoRanksEqualsOneRankBitForBit)
{
  const int rank = int(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
  if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) < 2)
    GTEST_SKIP() << "run with mpirun -np 2 (ctest coupling.Ranks)";
  const std::string bar = cycled_bar("0 0, 0.4 -6e-2, 0.7 -4e-2, 1 -9e-2", "4"); // 4 cells
  const fem::Parameters world = job(bar, rve_material(adaptivity("0.01")), ".world");
  std::ostringstream log;
  fem::Solid<2> distributed(world, MPI_COMM_WORLD, log);
  ASSERT_TRUE(distributed.run().completed);
  const fem::Parameters alone =
      job(bar, rve_material(adaptivity("0.01")), ".rank" + std::to_string(rank));
  fem::Solid<2> serial(alone, MPI_COMM_SELF, quiet());
  ASSERT_TRUE(serial.run().completed);
  if (rank == 0)
  {
    int frozen = 0;
    for (const auto &step : modes(log.str()))
      frozen += step.second;
    EXPECT_GT(frozen, 0); // the comparison covers frozen points
  }
  EXPECT_EQ(distributed.boundary_results()[1].force, serial.boundary_results()[1].force);
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_EQ(read_file(world.output.directory + "/curve.csv"),
            read_file(alone.output.directory + "/curve.csv"));
}

TEST(Adaptivity, AStepThatRanDEMRunsItInItsLaterIteratesToo)
{
  const fem::Parameters p = job(pulled_bar(), rve_material(adaptivity("0.01")));
  const auto material = p.material.factory->create_2d({MPI_COMM_SELF, p.output.directory});
  const auto &rve = dynamic_cast<const coupling::RveMaterial<2> &>(*material);
  const auto point = material->create_point({dealii::Point<2>(0.3, 0.3), 1.0});
  double committed = 0;
  auto axial = [&](const double e)
  {
    dealii::SymmetricTensor<2, 2> de;
    de[0][0] = e - committed;
    return de;
  };
  fem::MaterialResponse<2> response;
  std::string reason;
  auto dem_runs = [&](const double e)
  {
    const auto before = rve.statistics().updates;
    EXPECT_TRUE(point->evaluate({}, axial(e), response, reason)) << reason;
    return rve.statistics().updates - before;
  };
  auto step = [&](const double e)
  {
    const auto runs = dem_runs(e);
    point->commit({});
    committed = e;
    return runs;
  };
  // loaded in uniaxial strain: every step outside any range runs DEM
  for (const double e : {0.0, -3e-3, -6e-3, -9e-3, -1.2e-2, -1.5e-2})
    EXPECT_EQ(step(e), 1u) << e;
  // unloaded: a trusted range opens (predicted or not, the reversal makes it trusted)
  for (const double e : {-1.3e-2, -1.1e-2, -0.9e-2})
    step(e);
  // a reloading step inside it freezes ...
  EXPECT_EQ(dem_runs(-1.1e-2), 0u);
  point->rollback();
  // ... but not once an iterate of the step ran DEM (outside it, past -1.5e-2). The unloading
  // froze too (its reversal was predicted): the RVE first catches up with those steps' strain,
  // at their loading rate (200 DEM steps each), and commits it.
  const auto frozen = std::size_t(point->internal_variables().back()); // frozen_steps
  ASSERT_GT(frozen, 0u);
  const auto steps_before = rve.statistics().dem_steps;
  EXPECT_EQ(dem_runs(-1.6e-2), 2u);
  EXPECT_EQ(rve.statistics().dem_steps - steps_before, (frozen + 1) * 200);
  EXPECT_EQ(dem_runs(-1.1e-2), 1u);
  point->rollback();
  EXPECT_EQ(dem_runs(-1.1e-2), 0u); // a new try of the step starts afresh
}
