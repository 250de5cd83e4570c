// Convergence order against Lame's thick-walled cylinder (plane strain, inner pressure p):
//   u_r = (1 + nu) / E [(1 - 2 nu) A r + B / r],  A = p a^2 / (b^2 - a^2),  B = A b^2,
// on a quarter annulus with symmetry edges. The L2 displacement error must fall as h^(k+1).
#include "fem/solid.h"
#include "helpers.h"

#include <deal.II/base/function.h>
#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace fe2dem::fem;

namespace
{
  const double E = 1e9, nu = 0.3, p = 1e6, a = 0.5, b = 1.0;

  class LameCylinder : public dealii::Function<2>
  {
  public:
    LameCylinder()
        : dealii::Function<2>(2)
    {
    }
    double value(const dealii::Point<2> &x, const unsigned int c) const override
    {
      const double r = x.norm(), A = p * a * a / (b * b - a * a), B = A * b * b;
      const double u_r = (1 + nu) / E * ((1 - 2 * nu) * A * r + B / r);
      return u_r * x[c] / r;
    }
  };

  /// Relative L2 error of the displacement for degree k and @p refinements.
  double relative_error(unsigned int degree, unsigned int refinements)
  {
    const auto parameters = fe2dem::fem::testing::job(
        "set Dimension = 2\nset Polynomial degree = " + std::to_string(degree) +
            "\nsubsection Mesh\n set Type = quarter annulus\n set Inner radius = 0.5\n"
            " set Outer radius = 1\n set Global refinements = " +
            std::to_string(refinements) +
            "\nend\nsubsection Boundary conditions\n set Symmetry = 2: x; 3: y\n"
            " set Pressure = 0: 0 0, 1 1e6\nend\n"
            "subsection Material\n set Young's modulus = 1e9\n set Poisson's ratio = 0.3\nend\n"
            "subsection Load stepping\n set Initial step = 1\n set Maximum step = 1\nend\n"
            "subsection Linear solver\n set Relative tolerance = 1e-13\nend\n",
        "." + std::to_string(degree) + "." + std::to_string(refinements));
    Solid<2> solid(parameters, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    EXPECT_TRUE(solid.run().completed);
    const auto &tria = solid.get_dof_handler().get_triangulation();
    dealii::Vector<double> cells(tria.n_active_cells());
    LameCylinder exact;
    dealii::VectorTools::integrate_difference(
        solid.get_mapping(), solid.get_dof_handler(), solid.get_solution(), exact, cells,
        dealii::QGauss<2>(degree + 3), dealii::VectorTools::L2_norm);
    const double error =
        dealii::VectorTools::compute_global_error(tria, cells, dealii::VectorTools::L2_norm);
    dealii::VectorTools::integrate_difference(
        solid.get_mapping(), solid.get_dof_handler(), solid.get_solution(),
        dealii::Functions::ZeroFunction<2>(2), cells, dealii::QGauss<2>(degree + 3),
        dealii::VectorTools::L2_norm);
    const double norm =
        dealii::VectorTools::compute_global_error(tria, cells, dealii::VectorTools::L2_norm);
    return error / norm;
  }

  void expect_order(unsigned int degree, double first_error_bound)
  {
    std::vector<double> errors;
    for (unsigned int r = 1; r <= 4; ++r)
    {
      errors.push_back(relative_error(degree, r));
      std::cout << "Q" << degree << ", " << r << " refinements: relative L2 error " << errors.back()
                << std::endl;
    }
    EXPECT_LT(errors[0], first_error_bound);
    for (unsigned int i = 1; i < errors.size(); ++i)
    {
      const double order = std::log2(errors[i - 1] / errors[i]);
      EXPECT_NEAR(order, degree + 1.0, 0.15)
          << "refinement " << i + 1 << ", errors " << errors[i - 1] << " -> " << errors[i];
    }
  }
} // namespace

TEST(Convergence, LameCylinderQ1IsSecondOrder)
{
  expect_order(1, 4e-2);
}
TEST(Convergence, LameCylinderQ2IsThirdOrder)
{
  expect_order(2, 2e-3);
}
