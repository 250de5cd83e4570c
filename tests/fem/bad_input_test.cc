// Bad input gives an error that names the cause (and the parameter to fix).
#include "fem/solid.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace fe2dem::fem;

namespace
{
  const std::string bar = "set Dimension = 2\nsubsection Mesh\n set Type = bar\nend\n"
                          "subsection Boundary conditions\n set Symmetry = 0: x; 2: y\n"
                          " set Traction = 1: 1 0: 0 0, 1 1e6\nend\n";

  /// The message of the exception @p f throws (fails the test when it throws none).
  template <typename F>
  std::string error_of(F &&f)
  {
    try
    {
      f();
    }
    catch (const std::exception &e)
    {
      return e.what();
    }
    ADD_FAILURE() << "no exception";
    return "";
  }

  void build(const std::string &text)
  {
    Solid<2> solid(fe2dem::fem::testing::job(text), MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  }
} // namespace

TEST(BadInput, MissingMeshFile)
{
  const auto message = error_of(
      []
      { build(bar + "subsection Mesh\n set Type = gmsh\n set File = no/such/mesh.msh\nend\n"); });
  EXPECT_NE(message.find("Mesh/File: cannot open mesh file 'no/such/mesh.msh'"), std::string::npos)
      << message;
}

TEST(BadInput, BoundaryIdNotOnTheMesh)
{
  const auto message = error_of(
      [] { build(bar + "subsection Boundary conditions\n set Pressure = 7: 1e6\nend\n"); });
  EXPECT_NE(message.find("boundary id 7 does not exist on this mesh"), std::string::npos)
      << message;
  EXPECT_NE(message.find("has boundary ids 0, 1, 2, 3"), std::string::npos) << message;
}

TEST(BadInput, UnknownMaterial)
{
  const auto message =
      error_of([] { build(bar + "subsection Material\n set Model = plasticity\nend\n"); });
  EXPECT_NE(message.find("unknown material 'plasticity'; known models are: damage, elastic"),
            std::string::npos)
      << message;
}

TEST(BadInput, UnknownParameterAndValueOutOfRange)
{
  EXPECT_NE(
      error_of([]
               { parameters_from_string("subsection Material\n set Youngs modulus = 1\nend\n"); })
          .find("Youngs modulus"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          [] { parameters_from_string("subsection Material\n set Poisson's ratio = 0.7\nend\n"); })
          .find("Poisson's ratio"),
      std::string::npos);
}

TEST(BadInput, MalformedBoundaryCondition)
{
  const auto message = error_of(
      [] {
        parameters_from_string("subsection Boundary conditions\n set Displacement = 1: x\nend\n");
      });
  EXPECT_NE(message.find("Boundary conditions/Displacement: entry '1: x'"), std::string::npos)
      << message;
}

TEST(BadInput, NotchThatDoesNotFitTheCells)
{
  const auto message = error_of(
      []
      { build(bar + "subsection Mesh\n set Type = notched bar\n set Notch depth = 0.03\nend\n"); });
  EXPECT_NE(message.find("Mesh/Notch depth"), std::string::npos) << message;
}
