// The batch contract of Material::evaluate: one call per Newton trial and rank, with every
// quadrature point of the rank exactly once; no evaluation for the predictor after a commit
// that changed nothing.
#include "fem/materials/elastic.h"
#include "fem/solid.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <set>

using namespace fe2dem::fem;

namespace
{
  class CountingMaterial : public ElasticMaterial<2>
  {
  public:
    using ElasticMaterial<2>::ElasticMaterial;
    BatchStatus evaluate(const EvaluationContext &context,
                         const std::vector<EvaluationRequest<2>> &batch) const override
    {
      batch_sizes.push_back(batch.size());
      std::set<const MaterialPoint<2> *> distinct;
      for (const auto &r : batch)
        distinct.insert(r.point);
      distinct_points.push_back(distinct.size());
      times.push_back(context.time);
      return ElasticMaterial<2>::evaluate(context, batch);
    }
    mutable std::vector<std::size_t> batch_sizes, distinct_points;
    mutable std::vector<double> times;
  };
} // namespace

TEST(Batch, EveryPointOnceInOneCallPerNewtonTrial)
{
  const auto parameters = fe2dem::fem::testing::job(
      "set Dimension = 2\nsubsection Mesh\n set Type = bar\n set Global refinements = 1\nend\n"
      "subsection Boundary conditions\n set Symmetry = 0: x; 2: y\n"
      " set Displacement = 1: x: 0 0, 1 1e-3\nend\n"
      "subsection Load stepping\n set Initial step = 0.5\n set Maximum step = 0.5\nend\n");
  auto material = std::make_unique<CountingMaterial>(ElasticParameters{1e9, 0.25});
  const auto *counter = material.get();
  Solid<2> solid(parameters, std::move(material), MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  ASSERT_TRUE(solid.run().completed);

  const std::size_t n_points = solid.get_dof_handler().get_triangulation().n_active_cells() * 4;
  ASSERT_FALSE(counter->batch_sizes.empty());
  for (std::size_t i = 0; i < counter->batch_sizes.size(); ++i)
  {
    EXPECT_EQ(counter->batch_sizes[i], n_points);
    EXPECT_EQ(counter->distinct_points[i], n_points);
  }
  // Calls: at t = 0 the evaluation of the initial state for the predictor and one trial; then
  // one per Newton trial (the predictor reuses the last converged responses).
  std::size_t expected = 1 + 1;
  for (const auto &r : solid.step_reports())
    expected += r.residuals.size(); // no line search cuts in a linear problem
  EXPECT_EQ(counter->batch_sizes.size(), expected);
  EXPECT_EQ(counter->times.back(), 1.0);
}
