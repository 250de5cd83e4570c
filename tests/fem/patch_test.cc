// Patch tests: a uniform stress state on a distorted mesh must be reproduced exactly (to
// round-off) by Q1 and Q2 elements, in 2D (plane strain) and 3D.
#include "fem/solid.h"
#include "helpers.h"

#include <deal.II/base/function.h>
#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>

using namespace fe2dem::fem;

namespace
{
  const double E = 2e9, nu = 0.3, sigma = 1e6;

  /// The exact field of a bar under uniaxial stress sigma along x with symmetry at x, y, z = 0.
  template <int dim>
  class UniaxialField : public dealii::Function<dim>
  {
  public:
    UniaxialField()
        : dealii::Function<dim>(dim)
    {
    }
    double value(const dealii::Point<dim> &p, const unsigned int c) const override
    {
      // Plane strain (eps_zz = 0) in 2D, free lateral contraction in 3D.
      const double axial = dim == 2 ? (1 - nu * nu) * sigma / E : sigma / E;
      const double lateral = dim == 2 ? -nu * (1 + nu) * sigma / E : -nu * sigma / E;
      return p[c] * (c == 0 ? axial : lateral);
    }
  };

  std::string bar_job(unsigned int dim, unsigned int degree, const std::string &load)
  {
    return "set Dimension = " + std::to_string(dim) +
           "\nset Polynomial degree = " + std::to_string(degree) +
           "\nsubsection Mesh\n set Type = bar\n set Length = 0.4\n set Width = 0.2\n"
           " set Thickness = 0.2\n set Coarse cell size = 0.1\n set Random distortion = 0.3\n"
           "end\nsubsection Boundary conditions\n set Symmetry = 0: x; 2: y" +
           (dim == 3 ? "; 4: z" : "") + "\n" + load +
           "\nend\nsubsection Material\n set Young's modulus = 2e9\n set Poisson's ratio = 0.3\n"
           "end\nsubsection Load stepping\n set Initial step = 1\n set Maximum step = 1\nend\n"
           "subsection Linear solver\n set Relative tolerance = 1e-13\nend\n";
  }

  template <int dim>
  void expect_exact(const Parameters &parameters, const double section = dim == 2 ? 0.2 : 0.04)
  {
    Solid<dim> solid(parameters, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    ASSERT_TRUE(solid.run().completed);

    UniaxialField<dim> exact;
    dealii::Vector<double> cell_errors(
        solid.get_dof_handler().get_triangulation().n_active_cells());
    dealii::VectorTools::integrate_difference(
        solid.get_mapping(), solid.get_dof_handler(), solid.get_solution(), exact, cell_errors,
        dealii::QGauss<dim>(parameters.degree + 2), dealii::VectorTools::L2_norm);
    const double error = dealii::VectorTools::compute_global_error(
        solid.get_dof_handler().get_triangulation(), cell_errors, dealii::VectorTools::L2_norm);
    EXPECT_LT(error, 1e-12 * sigma / E) << "L2 displacement error";

    double worst = 0;
    solid.for_each_quadrature_point(
        [&](const auto &, const auto &, const auto &stress)
        {
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = 0; j < dim; ++j)
              worst = std::max(worst, std::abs(stress[i][j] - (i == 0 && j == 0 ? sigma : 0.0)));
        });
    EXPECT_LT(worst, 1e-9 * sigma) << "stress error at the quadrature points";

    // The reaction on the symmetry plane x = 0 balances the applied force.
    EXPECT_NEAR(solid.boundary_results()[0].force[0], -sigma * section, 1e-9 * sigma * section);
  }

  const std::string traction = " set Traction = 1: 1 0: 0 0, 1 1e6";
  const std::string traction_3d = " set Traction = 1: 1 0 0: 0 0, 1 1e6";
  // Displacement-driven: the end displacement that produces sigma (0.4 * axial strain).
  std::string displacement(unsigned int dim)
  {
    const double axial = dim == 2 ? (1 - nu * nu) * sigma / E : sigma / E;
    return " set Displacement = 1: x: 0 0, 1 " + std::to_string(0.4 * axial);
  }
} // namespace

TEST(PatchTest, TractionQ1In2D)
{
  expect_exact<2>(fe2dem::fem::testing::job(bar_job(2, 1, traction)));
}
TEST(PatchTest, TractionQ2In2D)
{
  expect_exact<2>(fe2dem::fem::testing::job(bar_job(2, 2, traction)));
}
TEST(PatchTest, TractionQ1In3D)
{
  expect_exact<3>(fe2dem::fem::testing::job(bar_job(3, 1, traction_3d)));
}
TEST(PatchTest, TractionQ2In3D)
{
  expect_exact<3>(fe2dem::fem::testing::job(bar_job(3, 2, traction_3d)));
}
TEST(PatchTest, DisplacementQ1In2D)
{
  expect_exact<2>(fe2dem::fem::testing::job(bar_job(2, 1, displacement(2))));
}
TEST(PatchTest, DisplacementQ2In3D)
{
  expect_exact<3>(fe2dem::fem::testing::job(bar_job(3, 2, displacement(3))));
}

TEST(PatchTest, GmshMeshQ1In2D)
{
  // [0,2]x[0,1] in two skewed quads; physical tags: x=0: 10, x=2: 11, y=0: 12.
  auto parameters = fe2dem::fem::testing::job(
      "set Dimension = 2\nsubsection Mesh\n set Type = gmsh\n set File = " FE2DEM_FEM_TEST_DATA
      "/two_quads.msh\n set Global refinements = 2\nend\n"
      "subsection Boundary conditions\n set Symmetry = 10: x; 12: y\n"
      " set Traction = 11: 1 0: 0 0, 1 1e6\nend\n"
      "subsection Material\n set Young's modulus = 2e9\n set Poisson's ratio = 0.3\nend\n"
      "subsection Load stepping\n set Initial step = 1\n set Maximum step = 1\nend\n"
      "subsection Linear solver\n set Relative tolerance = 1e-13\nend\n");
  expect_exact<2>(parameters, 1.0);
}
