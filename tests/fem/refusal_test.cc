// A material point that refuses an increment makes the solver cut the load step: an elastic
// material that refuses strain increments above a limit must still reach the exact answer.
#include "fem/materials/elastic.h"
#include "fem/solid.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace fe2dem::fem;

namespace
{
  const double strain_limit = 1e-4;

  /// Elastic points behind a guard that refuses |strain increment| > strain_limit, as an RVE
  /// would refuse a step it cannot follow.
  class CautiousPoint : public MaterialPoint<2>
  {
  public:
    explicit CautiousPoint(std::unique_ptr<MaterialPoint<2>> inner)
        : inner(std::move(inner))
    {
    }
    bool evaluate(const EvaluationContext &c, const SymmetricTensor<2, 2> &de,
                  MaterialResponse<2> &r, std::string &reason) override
    {
      if (de.norm() > strain_limit)
      {
        reason = "strain increment too large";
        return false;
      }
      return inner->evaluate(c, de, r, reason);
    }
    bool commit(const EvaluationContext &c) override { return inner->commit(c); }
    void rollback() override { inner->rollback(); }
    std::vector<double> internal_variables() const override { return {}; }
    void save(std::ostream &out) const override { inner->save(out); }
    void load(std::istream &in) override { inner->load(in); }

  private:
    std::unique_ptr<MaterialPoint<2>> inner;
  };

  class CautiousMaterial : public ElasticMaterial<2>
  {
  public:
    using ElasticMaterial<2>::ElasticMaterial;
    std::unique_ptr<MaterialPoint<2>> create_point(const PointSite<2> &site) const override
    {
      return std::make_unique<CautiousPoint>(ElasticMaterial<2>::create_point(site));
    }
  };
} // namespace

TEST(Refusal, RefusedIncrementsAreCutUntilAccepted)
{
  // Uniaxial bar pulled to strain 1e-3 in one requested step.
  const auto parameters = fe2dem::fem::testing::job(
      "set Dimension = 2\nsubsection Mesh\n set Type = bar\n set Length = 1\n set Width = "
      "0.2\nend\n"
      "subsection Boundary conditions\n set Symmetry = 0: x; 2: y\n"
      " set Displacement = 1: x: 0 0, 1 1e-3\nend\n"
      "subsection Load stepping\n set Initial step = 1\n set Maximum step = 1\n"
      " set Minimum step = 1e-3\nend\n");
  const double E = 2e9, nu = 0.25;
  Solid<2> solid(parameters, std::make_unique<CautiousMaterial>(ElasticParameters{E, nu}),
                 MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  const auto summary = solid.run();
  ASSERT_TRUE(summary.completed) << summary.message;

  const auto &reports = solid.step_reports();
  const auto refused =
      std::count_if(reports.begin(), reports.end(),
                    [](const auto &r)
                    { return r.failure.find("strain increment too large") != std::string::npos; });
  EXPECT_GE(refused, 4) << "1 -> 0.5 -> 0.25 -> 0.125 -> 0.0625 needs four cuts at least";
  for (const auto &r : reports)
  {
    if (r.converged)
      EXPECT_LE(r.step_size * 1e-3, strain_limit * 1.0000001);
  }
  // Plane strain, free lateral contraction: sigma_xx = E / (1 - nu^2) eps_xx over width 0.2.
  EXPECT_NEAR(solid.boundary_results()[1].force[0], E / (1 - nu * nu) * 1e-3 * 0.2,
              1e-8 * E * 1e-3 * 0.2);
}
