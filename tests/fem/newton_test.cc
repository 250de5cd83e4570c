// Newton-Raphson: one correction for a linear problem, quadratic convergence with the
// consistent damage tangent, and convergence to the same state with the secant tangent.
#include "fem/solid.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace fe2dem::fem;

namespace
{
  /// A plate with a hole pulled in x: damage localises at the hole (2 steps past the threshold).
  std::string plate_job(const std::string &material)
  {
    return "set Dimension = 2\nsubsection Mesh\n set Type = plate with hole\n set Length = 1\n"
           " set Width = 1\n set Hole radius = 0.2\n set Global refinements = 2\nend\n"
           "subsection Boundary conditions\n set Symmetry = 0: x; 2: y\n"
           " set Displacement = 1: x: 0 0, 1 2e-4\nend\n"
           "subsection Material\n set Model = " +
           material +
           "\n set Young's modulus = 1e9\n"
           " set Poisson's ratio = 0.2\n subsection Damage\n  set Threshold strain = 1e-4\n"
           "  set Peak strain = 2e-3\n end\nend\n"
           "subsection Load stepping\n set Initial step = 0.5\n set Maximum step = 0.5\n"
           " set Minimum step = 0.01\nend\n"
           "subsection Newton\n set Residual tolerance = 1e-10\n set Increment tolerance = 1e-10\n"
           " set Maximum iterations = 60\nend\n"
           "subsection Linear solver\n set Relative tolerance = 1e-12\nend\n";
  }

  std::string with_tangent(const std::string &tangent)
  {
    return plate_job("damage") +
           "subsection Material\n subsection Damage\n  set Tangent = " + tangent + "\n end\nend\n";
  }

  unsigned int total_iterations(const std::vector<StepReport> &reports)
  {
    unsigned int n = 0;
    for (const auto &r : reports)
      n += r.residuals.size();
    return n;
  }
} // namespace

TEST(Newton, LinearElasticConvergesInOneCorrection)
{
  Solid<2> solid(fe2dem::fem::testing::job(plate_job("elastic")), MPI_COMM_WORLD,
                 fe2dem::fem::testing::quiet());
  ASSERT_TRUE(solid.run().completed);
  for (const auto &r : solid.step_reports())
  {
    ASSERT_EQ(r.residuals.size(), 2u); // the correction, then the check that it was exact
    const double force = std::abs(solid.boundary_results()[1].force[0]);
    EXPECT_LT(r.residuals[0], 1e-10 * force);
    EXPECT_LT(r.increments[1], 1e-10 * r.increments[0]);
  }
}

TEST(Newton, ConsistentDamageTangentConvergesQuadratically)
{
  Solid<2> solid(fe2dem::fem::testing::job(with_tangent("consistent")), MPI_COMM_WORLD,
                 fe2dem::fem::testing::quiet());
  ASSERT_TRUE(solid.run().completed);
  EXPECT_GT(solid.mean_internal_variable(0), 1e-3) << "the test needs active damage";
  // Quadratic: in each step, once the residual is small, the next one is about its square
  // (relative to the force scale), until round-off is reached.
  bool seen_quadratic = false;
  for (const auto &r : solid.step_reports())
  {
    ASSERT_TRUE(r.converged);
    const double scale = std::abs(solid.boundary_results()[1].force[0]);
    for (std::size_t k = 1; k + 1 < r.residuals.size(); ++k)
    {
      const double now = r.residuals[k] / scale, next = r.residuals[k + 1] / scale;
      if (now < 1e-2 && now > 1e-7)
      {
        EXPECT_LT(next, 10 * now * now) << "iteration " << k + 1 << ": " << now << " -> " << next;
        seen_quadratic = true;
      }
    }
  }
  EXPECT_TRUE(seen_quadratic) << "no iteration in the asymptotic range";
}

TEST(Newton, SecantAndElasticTangentsConvergeToTheSameState)
{
  Solid<2> consistent(fe2dem::fem::testing::job(with_tangent("consistent"), ".c"), MPI_COMM_WORLD,
                      fe2dem::fem::testing::quiet());
  Solid<2> secant(fe2dem::fem::testing::job(with_tangent("secant"), ".s"), MPI_COMM_WORLD,
                  fe2dem::fem::testing::quiet());
  Solid<2> elastic(fe2dem::fem::testing::job(with_tangent("elastic"), ".e"), MPI_COMM_WORLD,
                   fe2dem::fem::testing::quiet());
  ASSERT_TRUE(consistent.run().completed);
  ASSERT_TRUE(secant.run().completed);
  ASSERT_TRUE(elastic.run().completed);
  const double f = consistent.boundary_results()[1].force[0];
  EXPECT_NEAR(secant.boundary_results()[1].force[0], f, 1e-7 * std::abs(f));
  EXPECT_NEAR(elastic.boundary_results()[1].force[0], f, 1e-7 * std::abs(f));
  EXPECT_NEAR(secant.mean_internal_variable(0), consistent.mean_internal_variable(0), 1e-7);
  // Approximate tangents cost more iterations (linear convergence).
  EXPECT_GT(total_iterations(secant.step_reports()), total_iterations(consistent.step_reports()));
}

// A residual that no longer falls (here: a tolerance below round-off, which no iterate can meet)
// is given up after Stagnation iterations rather than after Maximum iterations; a step that
// converges never triggers it and is the same bit for bit.
TEST(Newton, AStepWhoseResidualStopsHalvingIsGivenUpEarly)
{
  // the elastic plate with these Newton settings (and a single step: no cut can rescue it)
  const auto plate_run = [](const std::string &newton, const std::string &suffix)
  {
    Solid<2> plate(fe2dem::fem::testing::job(plate_job("elastic") + "subsection Newton\n" + newton +
                                                 "end\nsubsection Load stepping\n"
                                                 " set Minimum step = 0.5\nend\n",
                                             suffix),
                   MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    return plate.run();
  };
  const std::string unreachable =
      " set Residual tolerance = 1e-30\n set Increment tolerance = 1e-30\n";
  const auto without = plate_run(unreachable, ".p");
  ASSERT_FALSE(without.completed);
  EXPECT_NE(without.message.find("did not converge in 60 iterations"), std::string::npos)
      << without.message;

  const auto with = plate_run(unreachable + " set Stagnation iterations = 5\n", ".w");
  ASSERT_FALSE(with.completed);
  const std::string tag = "up to iteration ";
  const std::size_t at = with.message.find(tag);
  ASSERT_NE(at, std::string::npos) << with.message;
  EXPECT_NE(with.message.find("Newton stagnated"), std::string::npos) << with.message;
  const int iteration = std::stoi(with.message.substr(at + tag.size()));
  EXPECT_GE(iteration, 6);
  EXPECT_LT(iteration, 60); // round-off noise does not keep halving over every 5 iterations

  // A residual within its tolerance does not stagnate, whatever it does: only the increment
  // (here unreachable) is still awaited, and the step runs to Maximum iterations
  const auto waited = plate_run(" set Residual tolerance = 1\n set Increment tolerance = 1e-30\n"
                                " set Stagnation iterations = 5\n",
                                ".i");
  ASSERT_FALSE(waited.completed);
  EXPECT_NE(waited.message.find("did not converge in 60 iterations"), std::string::npos)
      << waited.message;

  const std::string damage = with_tangent("consistent");
  Solid<2> a(fe2dem::fem::testing::job(damage, ".a"), MPI_COMM_WORLD,
             fe2dem::fem::testing::quiet());
  Solid<2> b(fe2dem::fem::testing::job(damage + "subsection Newton\n set Stagnation iterations = "
                                                "2\nend\n",
                                       ".b"),
             MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  ASSERT_TRUE(a.run().completed);
  ASSERT_TRUE(b.run().completed);
  ASSERT_EQ(a.step_reports().size(), b.step_reports().size());
  for (std::size_t s = 0; s < a.step_reports().size(); ++s)
    EXPECT_EQ(a.step_reports()[s].residuals, b.step_reports()[s].residuals);
  EXPECT_EQ(a.boundary_results()[1].force[0], b.boundary_results()[1].force[0]);
}
