// The consistent tangent (Material/RVE/Tangent = consistent): the derivative of an iterate's
// stress with respect to its strain increment, against the stress of a nearby increment in a
// direction none of its forward differences took; the increment's own stress and committed state
// as without it; and what it does for Newton.
#include "helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fe2dem;
using namespace fe2dem::coupling::testing;

namespace
{
  const fem::EvaluationContext context{1.0, 1.0};

  /// A strain with every in-plane (2D) or every (3D) component set from @p values.
  template <int dim>
  dealii::SymmetricTensor<2, dim> strain(const double (&values)[6])
  {
    dealii::SymmetricTensor<2, dim> e;
    unsigned int c = 0;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        e[i][j] = values[c++];
    return e;
  }

  /// A point compressed along x in four committed increments of 2.5e-3, into the packing's
  /// nonlinear range, where a tangent of the committed state no longer predicts the step.
  template <int dim>
  void compress(fem::MaterialPoint<dim> &point)
  {
    dealii::SymmetricTensor<2, dim> de;
    de[0][0] = -2.5e-3;
    fem::MaterialResponse<dim> r;
    std::string reason;
    for (int k = 0; k < 4; ++k)
    {
      ASSERT_TRUE(point.evaluate(context, de, r, reason)) << reason;
      point.commit(context);
    }
  }

  /// The 2 x 1 bar compressed to 1 % in four steps, converged to 1e-9 of the force (round-off).
  std::string compressed_bar()
  {
    std::string bar = pulled_bar();
    bar.replace(bar.find("1 4e-4"), 6, "1 -2e-2");
    bar.replace(bar.find("Residual tolerance = 1e-3"), 25, "Residual tolerance = 1e-9");
    bar.replace(bar.find("Increment tolerance = 1e-3"), 26, "Increment tolerance = 1e-9");
    return bar;
  }

  template <int dim>
  void expect_tangent_predicts_nearby_increment()
  {
    const fem::Parameters p = job(pulled_bar(dim), rve_material("  set Tangent = consistent\n"));
    const auto material = rve_material_of<dim>(p);
    auto point = material->create_point({dealii::Point<dim>(), 1.0});
    compress(*point);
    const auto increment = strain<dim>({-1e-3, 2e-4, 4e-4, 3e-4, -1e-4, 1e-4});
    // a direction with every component, the shears included (they take C_ijkl = dsigma / 2h)
    const auto direction = 1e-7 * strain<dim>({0.6, 0.5, -0.8, 0.3, 0.7, -0.4});
    fem::MaterialResponse<dim> base, nearby;
    std::string reason;
    ASSERT_TRUE(point->evaluate(context, increment, base, reason)) << reason;
    ASSERT_TRUE(point->evaluate(context, increment + direction, nearby, reason)) << reason;
    const dealii::SymmetricTensor<2, dim> change = nearby.stress - base.stress;
    const dealii::SymmetricTensor<2, dim> predicted = base.tangent * direction;
    ASSERT_GT(change.norm(), 0);
    // measured 4e-7 (2D) and 3e-7 (3D); the committed state's perturbation tangent misses the
    // same change by 0.8-1 %, the contact network's by 38-39 %
    EXPECT_LT((predicted - change).norm(), 1e-5 * change.norm())
        << "predicted " << predicted << ", measured " << change;
  }
} // namespace

TEST(ConsistentTangent, PredictsTheStressOfANearbyIncrementInAnyDirection2D)
{
  expect_tangent_predicts_nearby_increment<2>();
}

TEST(ConsistentTangent, PredictsTheStressOfANearbyIncrementInAnyDirection3D)
{
  expect_tangent_predicts_nearby_increment<3>();
}

TEST(ConsistentTangent, LeavesTheIncrementsStressAndCommittedStateAsWithoutIt)
{
  const auto consistent =
      rve_material_of<2>(job(pulled_bar(), rve_material("  set Tangent = consistent\n")));
  const auto network = rve_material_of<2>(job(pulled_bar(), rve_material(), ".network"));
  auto a = consistent->create_point({dealii::Point<2>(), 1.0});
  auto b = network->create_point({dealii::Point<2>(), 1.0});
  const auto increment = strain<2>({-2e-3, 5e-4, 3e-4});
  fem::MaterialResponse<2> ra, rb;
  std::string reason;
  for (int k = 0; k < 2; ++k)
  {
    ASSERT_TRUE(a->evaluate(context, increment, ra, reason)) << reason;
    ASSERT_TRUE(b->evaluate(context, increment, rb, reason)) << reason;
    EXPECT_EQ(ra.stress, rb.stress) << "increment " << k;
    EXPECT_EQ(bits({a->internal_variables()}), bits({b->internal_variables()}))
        << "increment " << k;
    a->commit(context);
    b->commit(context);
  }
}

TEST(ConsistentTangent, NewtonConvergesInAFewIterationsIntoTheNonlinearRange)
{
  fem::Solid<2> solid(job(compressed_bar(), rve_material("  set Tangent = consistent\n")),
                      MPI_COMM_SELF, quiet());
  const fem::RunSummary summary = solid.run();
  ASSERT_TRUE(summary.completed) << summary.message;
  for (const auto &r : solid.step_reports())
  {
    ASSERT_TRUE(r.converged) << "step " << r.step << ": " << r.failure;
    // measured 4-5 iterations; the perturbation tangent takes 5-12, the contact network's 14-21
    EXPECT_LE(r.residuals.size(), 5u) << "step " << r.step;
    // the first correction: measured 93-600x; 7-14x and 3-4.5x with those
    ASSERT_GE(r.residuals.size(), 2u);
    EXPECT_GT(r.residuals[0] / r.residuals[1], 50) << "step " << r.step;
  }
}

TEST(ConsistentTangent, AfterItsIterationsAStepSwitchesToIt)
{
  const std::string perturbation = "  set Tangent = perturbation\n";
  auto run = [&](const std::string &extra, const std::string &suffix)
  {
    fem::Solid<2> solid(job(compressed_bar(), rve_material(perturbation + extra), suffix),
                        MPI_COMM_SELF, quiet());
    EXPECT_TRUE(solid.run().completed);
    return solid.step_reports();
  };
  const auto plain = run("", ".plain");
  const auto never = run("  set Consistent tangent after = 100\n", ".never");
  const auto switched = run("  set Consistent tangent after = 2\n", ".switched");
  ASSERT_EQ(plain.size(), never.size());
  ASSERT_EQ(plain.size(), switched.size());
  std::size_t plain_total = 0, switched_total = 0;
  for (std::size_t s = 0; s < plain.size(); ++s)
  {
    // until it switches, the step is the perturbation tangent's, bit for bit
    EXPECT_EQ(never[s].residuals, plain[s].residuals) << "step " << plain[s].step;
    // measured 5-6 iterations against the perturbation tangent's 5-12
    EXPECT_LE(switched[s].residuals.size(), 6u) << "step " << plain[s].step;
    plain_total += plain[s].residuals.size();
    switched_total += switched[s].residuals.size();
  }
  EXPECT_LT(switched_total, 0.7 * plain_total) << "measured 21 against 34";
}
