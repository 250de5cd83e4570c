// Load programmes and the boundary-condition syntax of the .prm file.
#include "fem/loads.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace fe2dem::fem;

TEST(LoadProgramme, PiecewiseLinearAndHeldOutsideTheTable)
{
  const auto p = LoadProgramme::parse("0 0, 1 2e-3, 3 -1e-3", "test");
  EXPECT_DOUBLE_EQ(p.value(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(p.value(0.25), 0.5e-3);
  EXPECT_DOUBLE_EQ(p.value(2.0), 0.5e-3);
  EXPECT_DOUBLE_EQ(p.value(5.0), -1e-3);
  EXPECT_EQ(p.times(), (std::vector<double>{0, 1, 3}));
  EXPECT_DOUBLE_EQ(LoadProgramme::parse("4.5", "test").value(7.0), 4.5);
}

TEST(LoadProgramme, RejectsMalformedTables)
{
  EXPECT_THROW(LoadProgramme::parse("0 0, 1", "X"), std::runtime_error);
  EXPECT_THROW(LoadProgramme::parse("0 0, 0 1", "X"), std::runtime_error);
  EXPECT_THROW(LoadProgramme::parse("zero", "X"), std::runtime_error);
}

TEST(BoundaryConditionSyntax, ParsesEveryKind)
{
  const auto d = parse_displacement_conditions("0: xyz: 0; 1: x: 0 0, 1 1e-3", "D");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].components, (std::vector<bool>{true, true, true}));
  EXPECT_EQ(d[1].boundary_id, 1);
  EXPECT_EQ(d[1].components, (std::vector<bool>{true, false, false}));
  EXPECT_DOUBLE_EQ(d[1].programme.value(0.5), 0.5e-3);

  const auto s = parse_symmetry_conditions("2: y", "S");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].components, (std::vector<bool>{false, true, false}));

  const auto t = parse_traction_conditions("3: 0 -1: 0 0, 2 4", 2, "T");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].direction, (std::vector<double>{0, -1}));
  EXPECT_DOUBLE_EQ(t[0].programme.value(1.0), 2.0);

  const auto p = parse_pressure_conditions("4: 10", "P");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_DOUBLE_EQ(p[0].programme.value(3.0), 10.0);
}

TEST(BoundaryConditionSyntax, ErrorsNameTheParameterAndTheEntry)
{
  try
  {
    parse_displacement_conditions("1: x", "Boundary conditions/Displacement");
    FAIL() << "no exception";
  }
  catch (const std::runtime_error &e)
  {
    EXPECT_NE(std::string(e.what()).find("Boundary conditions/Displacement: entry '1: x'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse_symmetry_conditions("2: xy", "S"), std::runtime_error);
  EXPECT_THROW(parse_displacement_conditions("1: w: 0", "D"), std::runtime_error);
  EXPECT_THROW(parse_traction_conditions("1: 1 0 0: 1", 2, "T"), std::runtime_error);
  EXPECT_THROW(parse_pressure_conditions("-1: 1", "P"), std::runtime_error);
}
