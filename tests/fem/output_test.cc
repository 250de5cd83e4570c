// Output of a run: the PVD series lists every written step, the VTU files carry the fields, and
// curve.csv has one row per converged step with the reaction of an analytic uniaxial bar.
#include "fem/solid.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace fe2dem::fem;

namespace
{
  std::string read(const std::string &path)
  {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::size_t count(const std::string &text, const std::string &what)
  {
    std::size_t n = 0;
    for (auto i = text.find(what); i != std::string::npos; i = text.find(what, i + 1))
      ++n;
    return n;
  }
} // namespace

TEST(Output, FieldsSeriesAndCurve)
{
  auto parameters = fe2dem::fem::testing::job(
      "set Dimension = 2\nsubsection Mesh\n set Type = bar\nend\n"
      "subsection Boundary conditions\n set Symmetry = 0: x; 2: y\n"
      " set Displacement = 1: x: 0 0, 1 1e-4\nend\n"
      "subsection Material\n set Model = damage\n set Young's modulus = 1e9\n"
      " set Poisson's ratio = 0\n subsection Damage\n  set Threshold strain = 2e-4\n end\nend\n"
      "subsection Load stepping\n set Initial step = 0.25\n set Maximum step = 0.25\nend\n");
  parameters.output.vtu_interval = 2;
  Solid<2> solid(parameters, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  ASSERT_TRUE(solid.run().completed);
  const std::string dir = parameters.output.directory;

  // Steps 0, 2, 4 of 4.
  const std::string pvd = read(dir + "/solution.pvd");
  EXPECT_EQ(count(pvd, "<DataSet"), 3u) << pvd;
  for (const char *step : {"0000", "0002", "0004"})
  {
    const std::string pvtu = read(dir + "/solution_" + std::string(step) + ".pvtu");
    ASSERT_FALSE(pvtu.empty()) << step;
    for (const char *field : {"displacement", "strain_xx", "stress_xy", "von_mises_stress",
                              "damage", "kappa", "residual_damage", "healed", "mpi_rank"})
      EXPECT_NE(pvtu.find("Name=\"" + std::string(field) + "\""), std::string::npos) << field;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/solution_0001.pvtu"));

  // curve.csv: header, then steps 0..4; the last force is E * strain * width (nu = 0, elastic).
  std::istringstream csv(read(dir + "/curve.csv"));
  std::string header, row, last;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("step,time,iterations,u0_x,u0_y,F0_x,F0_y,u1_x", 0), 0u) << header;
  unsigned int rows = 0;
  while (std::getline(csv, row))
  {
    ++rows;
    last = row;
  }
  EXPECT_EQ(rows, 5u);
  std::vector<double> values;
  std::istringstream fields(last);
  for (std::string v; std::getline(fields, v, ',');)
    values.push_back(std::stod(v));
  ASSERT_GE(values.size(), 11u);
  EXPECT_DOUBLE_EQ(values[1], 1.0);               // time
  EXPECT_NEAR(values[7], 1e-4, 1e-15);            // u1_x
  EXPECT_NEAR(values[9], 1e9 * 1e-4 * 0.2, 1e-6); // F1_x
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint/state.txt"));
}
