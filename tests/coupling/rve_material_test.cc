// The RVE material against the standalone material point it wraps: the same increments give the
// same stresses bit for bit; refusal, healing per point and the elastic range.
#include "coupling/rve_material.h"
#include "helpers.h"

#include "fem/materials/elastic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace fe2dem;
using namespace fe2dem::coupling::testing;

namespace
{
  /// Records, per point, the increment and the stress of the evaluation each commit accepted.
  template <int dim>
  class RecordingPoint : public fem::MaterialPoint<dim>
  {
  public:
    struct Step
    {
      dealii::SymmetricTensor<2, dim> increment, stress;
    };
    explicit RecordingPoint(std::unique_ptr<fem::MaterialPoint<dim>> inner)
        : inner(std::move(inner))
    {
    }
    bool evaluate(const fem::EvaluationContext &c, const dealii::SymmetricTensor<2, dim> &de,
                  fem::MaterialResponse<dim> &r, std::string &reason) override
    {
      last = {de, {}};
      const bool ok = inner->evaluate(c, de, r, reason);
      last.stress = r.stress;
      return ok;
    }
    bool commit(const fem::EvaluationContext &c) override
    {
      steps.push_back(last);
      return inner->commit(c);
    }
    void rollback() override { inner->rollback(); }
    std::vector<double> internal_variables() const override { return inner->internal_variables(); }
    void save(std::ostream &out) const override { inner->save(out); }
    void load(std::istream &in) override { inner->load(in); }

    std::vector<Step> steps;

  private:
    std::unique_ptr<fem::MaterialPoint<dim>> inner;
    Step last;
  };

  template <int dim>
  class RecordingMaterial : public fem::Material<dim>
  {
  public:
    explicit RecordingMaterial(const coupling::RveMaterial<dim> &inner)
        : inner(inner)
    {
    }
    std::string name() const override { return "recording"; }
    std::unique_ptr<fem::MaterialPoint<dim>>
    create_point(const fem::PointSite<dim> &site) const override
    {
      auto point = std::make_unique<RecordingPoint<dim>>(inner.create_point(site));
      points.push_back(point.get());
      samples.push_back(inner.sample_of(site.location));
      return point;
    }
    fem::TangentKind tangent_kind() const override { return inner.tangent_kind(); }
    std::vector<std::string> internal_variable_names() const override
    {
      return inner.internal_variable_names();
    }

    mutable std::vector<RecordingPoint<dim> *> points;
    mutable std::vector<std::size_t> samples;

  private:
    const coupling::RveMaterial<dim> &inner;
  };

  template <int dim>
  void expect_points_equal_material_point()
  {
    const fem::Parameters p = job(one_element(dim), rve_material());
    const auto rve = rve_material_of<dim>(p);
    auto recording = std::make_unique<RecordingMaterial<dim>>(*rve);
    const RecordingMaterial<dim> &record = *recording;
    fem::Solid<dim> solid(p, std::move(recording), MPI_COMM_SELF, quiet());
    ASSERT_TRUE(solid.run().completed);
    ASSERT_EQ(record.points.size(), std::size_t(1) << dim);
    for (std::size_t q = 0; q < record.points.size(); ++q)
    {
      const auto &steps = record.points[q]->steps;
      ASSERT_EQ(steps.size(), 5u) << "the initial state and four steps";
      dem::rve::MaterialPoint standalone = rve->samples()[record.samples[q]];
      for (std::size_t k = 0; k < steps.size(); ++k)
      {
        // the strain the solver computed is the prescribed one (to round-off)
        EXPECT_NEAR(steps[k].increment[0][0], k == 0 ? 0.0 : 1e-4, 1e-17);
        dem::Mat3 dG = dem::Mat3::Zero();
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
          {
            dG(i, j) = steps[k].increment[i][j];
            if (i != 0 || j != 0)
            {
              EXPECT_LT(std::abs(dG(i, j)), 1e-18);
            }
          }
        const dem::Mat3 sigma = standalone.apply(dG, rve->get_parameters().load);
        standalone.commit();
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            EXPECT_EQ(steps[k].stress[i][j], sigma(i, j)) << "point " << q << " step " << k;
        if (k + 1 == steps.size() && dim == 2)
        {
          EXPECT_EQ(record.points[q]->internal_variables()[8], sigma(2, 2)) << "stress_zz";
        }
      }
      EXPECT_GT(steps.back().stress[0][0], 0) << "pulled: tension positive";
    }
  }
} // namespace

TEST(RveMaterial, OneElementEqualsTheMaterialPointBitForBit2D)
{
  expect_points_equal_material_point<2>();
}

TEST(RveMaterial, OneElementEqualsTheMaterialPointBitForBit3D)
{
  expect_points_equal_material_point<3>();
}

TEST(RveMaterial, VoigtTangentMapsToTheTensorThatReproducesTheVoigtProduct)
{
  dem::rve::Matrix6 C;
  for (int I = 0; I < 6; ++I)
    for (int J = 0; J < 6; ++J)
      C(I, J) = 1 + I + 10 * J + (I == J ? 100 : 0);
  const auto t = coupling::from_voigt_tangent<3>(C);
  dealii::SymmetricTensor<2, 3> eps;
  eps[0][0] = 1e-3, eps[1][1] = -2e-3, eps[2][2] = 5e-4, eps[1][2] = 3e-4, eps[0][2] = -1e-4,
  eps[0][1] = 7e-4;
  const dem::rve::Vector6 v = C * dem::rve::Vector6(1e-3, -2e-3, 5e-4, 6e-4, -2e-4, 1.4e-3);
  const auto sigma = t * eps;
  const int voigt[3][3] = {{0, 5, 4}, {5, 1, 3}, {4, 3, 2}};
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      EXPECT_NEAR(sigma[i][j], v[voigt[i][j]], 1e-12 * v.norm());
}

TEST(RveMaterial, ARefusedIncrementCutsTheStepAndTheRunRecovers)
{
  // 5e-5 of axial strain per requested step; the RVEs accept at most 3e-5.
  fem::Solid<2> solid(job(pulled_bar(), rve_material("  set Maximum strain increment = 3e-5\n")),
                      MPI_COMM_SELF, quiet());
  const fem::RunSummary summary = solid.run();
  ASSERT_TRUE(summary.completed) << summary.message;
  const auto &reports = solid.step_reports();
  const auto refused =
      std::count_if(reports.begin(), reports.end(),
                    [](const fem::StepReport &r)
                    { return r.failure.find("Maximum strain increment") != std::string::npos; });
  EXPECT_GE(refused, 1);
  EXPECT_NE(reports.front().failure.find("the RVE at ("), std::string::npos)
      << "the refusal names the point: " << reports.front().failure;
  EXPECT_GT(solid.boundary_results()[1].force[0], 0);
}

TEST(RveMaterial, ARefusedIncrementLeavesThePointAtItsCommittedState)
{
  // (A sample at a stable time step does not blow up: 50 % compression in 20 DEM steps still
  // returns a finite stress. A diverging run is refused by the same path as these.)
  const fem::Parameters p =
      job(pulled_bar(), rve_material("  set Maximum strain increment = 1e-3\n"));
  const auto material = rve_material_of<2>(p);
  auto point = material->create_point({dealii::Point<2>(0.5, 0.5), 1.0});
  fem::MaterialResponse<2> before, response, after;
  std::string reason;
  const fem::EvaluationContext context{1.0, 1.0};
  dealii::SymmetricTensor<2, 2> small, large, not_finite;
  small[0][0] = 1e-6;
  large[0][1] = 2e-3;
  not_finite[1][1] = std::nan("");
  ASSERT_TRUE(point->evaluate(context, small, before, reason)) << reason;
  EXPECT_FALSE(point->evaluate(context, large, response, reason));
  EXPECT_NE(reason.find("the RVE at (0.5, 0.5): strain increment 0.002"), std::string::npos)
      << reason;
  EXPECT_FALSE(point->evaluate(context, not_finite, response, reason));
  EXPECT_NE(reason.find("not finite"), std::string::npos) << reason;
  ASSERT_TRUE(point->evaluate(context, small, after, reason)) << reason;
  EXPECT_EQ(after.stress, before.stress) << "the refused runs left the committed state";
}

TEST(RveMaterial, HealingAtATimeRaisesTheAdhesionOfEveryPoint)
{
  fem::Solid<2> solid(job(pulled_bar(), rve_material("  subsection Healing\n   set Trigger = time\n"
                                                     "   set Time = 0.5\n   set Adhesion = 5e6\n"
                                                     "  end\n")),
                      MPI_COMM_SELF, quiet());
  ASSERT_TRUE(solid.run().completed);
  for (const auto &v : solid.point_internal_variables())
  {
    EXPECT_EQ(v[7], 5e6) << "kc";
    EXPECT_EQ(v[9], 1.0) << "healed";
  }
}

TEST(RveMaterial, HealingByDamageLevelHealsOnlyThePointsThatReachedIt)
{
  // The level: between the smallest and the largest damage of the points without healing.
  const std::string seeds = "  subsection Sample\n   set Seeds = 1, 2, 3\n  end\n";
  fem::Solid<2> plain(job(pulled_bar(), rve_material(seeds), ".plain"), MPI_COMM_SELF, quiet());
  ASSERT_TRUE(plain.run().completed);
  double low = 1e300, high = -1e300;
  for (const auto &v : plain.point_internal_variables())
  {
    low = std::min(low, v[6]);
    high = std::max(high, v[6]);
  }
  ASSERT_LT(low, high) << "the points need different damage";
  const double level = 0.5 * (low + high);
  fem::Solid<2> healed(job(pulled_bar(),
                           rve_material(seeds +
                                        "  subsection Healing\n   set Trigger = damage\n"
                                        "   set Level = " +
                                        std::to_string(level) + "\n   set Adhesion = 5e6\n  end\n"),
                           ".healed"),
                       MPI_COMM_SELF, quiet());
  ASSERT_TRUE(healed.run().completed);
  const double initial_kc = plain.point_internal_variables()[0][7];
  int n_healed = 0, n_unhealed = 0;
  for (const auto &v : healed.point_internal_variables())
    if (v[9] == 1)
    {
      ++n_healed;
      EXPECT_EQ(v[7], 5e6);
    }
    else
    {
      ++n_unhealed;
      EXPECT_EQ(v[7], initial_kc);
      EXPECT_LT(v[6], level) << "a point at the level heals at that commit";
    }
  EXPECT_GT(n_healed, 0);
  EXPECT_GT(n_unhealed, 0);
}

TEST(RveMaterial, AHealingRegionHealsOnlyThePointsInsideIt)
{
  // The bar is [0, 2] x [0, 1] in two cells: the region holds the quadrature points of the
  // first (x < 1).
  fem::Solid<2> solid(job(pulled_bar(), rve_material("  subsection Healing\n   set Trigger = time\n"
                                                     "   set Time = 0.5\n   set Adhesion = 5e6\n"
                                                     "   set Region = -1, -1; 1, 2\n  end\n")),
                      MPI_COMM_SELF, quiet());
  ASSERT_TRUE(solid.run().completed);
  std::vector<bool> inside;
  solid.for_each_quadrature_point([&](const dealii::Point<2> &x, const auto &, const auto &)
                                  { inside.push_back(x[0] < 1); });
  const auto variables = solid.point_internal_variables();
  ASSERT_EQ(variables.size(), inside.size());
  for (std::size_t i = 0; i < inside.size(); ++i)
  {
    EXPECT_EQ(variables[i][9], inside[i] ? 1.0 : 0.0) << "healed, point " << i;
    if (inside[i])
      EXPECT_EQ(variables[i][7], 5e6) << "kc, point " << i;
    else
      EXPECT_LT(variables[i][7], 5e6) << "kc, point " << i << ": the samples' own";
  }
  EXPECT_EQ(std::count(inside.begin(), inside.end(), true), 4);
}

namespace
{
  /// Anisotropic linear elasticity with a given stiffness (the RVE's measured tangent).
  class GivenStiffness : public fem::Material<2>
  {
  public:
    explicit GivenStiffness(const dealii::SymmetricTensor<4, 2> &C)
        : C(C)
    {
    }
    std::string name() const override { return "given stiffness"; }
    std::unique_ptr<fem::MaterialPoint<2>> create_point(const fem::PointSite<2> &) const override
    {
      struct Point : fem::MaterialPoint<2>
      {
        const dealii::SymmetricTensor<4, 2> &C;
        dealii::SymmetricTensor<2, 2> committed, trial;
        explicit Point(const dealii::SymmetricTensor<4, 2> &C)
            : C(C)
        {
        }
        bool evaluate(const fem::EvaluationContext &, const dealii::SymmetricTensor<2, 2> &de,
                      fem::MaterialResponse<2> &r, std::string &) override
        {
          trial = committed + de;
          r.stress = C * trial;
          r.tangent = C;
          return true;
        }
        bool commit(const fem::EvaluationContext &) override
        {
          committed = trial;
          return false;
        }
        void rollback() override { trial = committed; }
        std::vector<double> internal_variables() const override { return {}; }
        void save(std::ostream &) const override {}
        void load(std::istream &) override {}
      };
      return std::make_unique<Point>(C);
    }
    fem::TangentKind tangent_kind() const override { return fem::TangentKind::consistent; }
    std::vector<std::string> internal_variable_names() const override { return {}; }

  private:
    dealii::SymmetricTensor<4, 2> C;
  };
} // namespace

TEST(RveMaterial, InTheElasticRangeAPlateWithAHoleMatchesFEWithTheMeasuredRveStiffness)
{
  // One sample everywhere; a pull of 1e-5 mean strain in one step of 200 DEM steps, the free
  // faces and the hole held at the samples' relaxed pressure (so that the initial state is in
  // equilibrium, unstrained). The FE reference (no initial stress) uses the sample's
  // perturbation tangent at the same size and steps; the FE^2 force is taken from its t = 0 row.
  const std::string pressure = " set Pressure = 3: 1e7; 4: 1e7\n";
  std::string plate =
      "set Dimension = 2\nsubsection Mesh\n set Type = plate with hole\n set Length = 1\n"
      " set Width = 1\n set Hole radius = 0.2\nend\n"
      "subsection Boundary conditions\n set Symmetry = 0: x; 2: y\n"
      " set Displacement = 1: x: 0 0, 1 1e-5\nPRESSUREend\n"
      "subsection Load stepping\n set Initial step = 1\n set Maximum step = 1\nend\n"
      "subsection Newton\n set Residual tolerance = 1e-4\n set Increment tolerance = 1e-4\n"
      " set Maximum iterations = 40\nend\n"
      "subsection Linear solver\n set Type = direct\nend\n";
  const std::size_t at = plate.find("PRESSURE");
  const std::string unloaded = std::string(plate).replace(at, 8, "");
  plate.replace(at, 8, pressure);
  const fem::Parameters p = job(plate, rve_material());
  fem::Solid<2> fe2(p, MPI_COMM_SELF, quiet());
  ASSERT_TRUE(fe2.run().completed);
  dem::rve::MaterialPoint sample = rve_material_of<2>(p)->samples()[0];
  dem::rve::TangentSettings small;
  small.strain = 1e-5;
  small.steps = 200;
  const auto C =
      coupling::from_voigt_tangent<2>(sample.tangent(dem::rve::TangentMethod::perturbation, small));
  fem::Solid<2> fe(job(unloaded, "", ".fe"), std::make_unique<GivenStiffness>(C), MPI_COMM_SELF,
                   quiet());
  ASSERT_TRUE(fe.run().completed);
  const double f_fe = fe.boundary_results()[1].force[0];
  std::istringstream curve(read_file(p.output.directory + "/curve.csv"));
  std::string line;
  std::getline(curve, line); // header: step,time,iterations,u0_x,u0_y,F0_x,F0_y,u1_x,u1_y,F1_x
  std::vector<double> f1;
  while (std::getline(curve, line))
  {
    std::istringstream row(line);
    std::string v;
    for (int c = 0; c < 10; ++c)
      std::getline(row, v, ',');
    f1.push_back(std::stod(v));
  }
  ASSERT_EQ(f1.size(), 2u);
  const double f_fe2 = f1[1] - f1[0];
  std::printf(
      "plate with hole at 1e-5: FE2 force %.6e, FE with the RVE's tangent %.6e (%+.2f %%)\n", f_fe2,
      f_fe, 100 * (f_fe2 / f_fe - 1));
  EXPECT_GT(f_fe, 0);
  EXPECT_NEAR(f_fe2 / f_fe, 1.0, 0.05) << "measured: -2.1 % (64 spheres, one sample)";
}
