// Path following (indirect displacement control on an opening): a notched bar of the damage
// material with a crack band, pulled past its snap-back, which displacement control cannot
// follow; the energy it dissipates is the fracture energy the crack band prescribes, on two
// meshes; a restart continues it exactly; bad path-following input is refused.
#include "fem/materials/damage.h"
#include "fem/solid.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fe2dem::fem;
using fe2dem::fem::testing::columns;
using fe2dem::fem::testing::contents;
using fe2dem::fem::testing::notched_bar_past_snap_back;

namespace
{
  // The bar of notched_bar_past_snap_back followed to the opening @p final_opening: the grip
  // displacement is the load factor's share of the programme (1e-3 per unit), the opening grows
  // every step, the grip moves back by more than 10 % after the peak (a snap-back) and the bar
  // is broken at the end.
  void expect_followed_past_snap_back(const std::map<std::string, std::vector<double>> &curve,
                                      const double final_opening)
  {
    const auto &u = curve.at("u1_x"), &f = curve.at("F1_x"), &opening = curve.at("opening");
    for (std::size_t i = 0; i < u.size(); ++i)
      EXPECT_NEAR(u[i], 1e-3 * curve.at("load_factor")[i], 1e-15);
    EXPECT_NEAR(opening.back(), final_opening, 1e-14);
    for (std::size_t i = 1; i < opening.size(); ++i)
      EXPECT_GT(opening[i], opening[i - 1]);
    const std::size_t peak = std::max_element(f.begin(), f.end()) - f.begin();
    EXPECT_LT(*std::min_element(u.begin() + peak, u.end()), 0.9 * u[peak]) << "a snap-back";
    EXPECT_LT(f.back(), 0.05 * f[peak]) << "the bar must be broken at the end";
  }

  // The energy the bar has dissipated at the end of its curve: the work of the grip force less
  // the elastic energy still stored, F u / 2 (the damaged bar unloads linearly, secant).
  double dissipated_energy(const std::map<std::string, std::vector<double>> &curve)
  {
    const auto &u = curve.at("u1_x"), &f = curve.at("F1_x");
    double work = 0;
    for (std::size_t i = 1; i < u.size(); ++i)
      work += 0.5 * (f[i] + f[i - 1]) * (u[i] - u[i - 1]);
    return work - 0.5 * f.back() * u.back();
  }

  // What a crack band of one row of cells of size h across the ligament (height 0.2) dissipates
  // when it breaks: its work to the peak, h * integral of sigma up to kp, and after it
  // sigma_p ks l (the band's softening strain ks l / h times h), per unit area.
  double crack_band_fracture_energy(double h)
  {
    SofteningParameters law;
    law.threshold_strain = 2.5e-4;
    law.peak_strain = 3e-4;
    law.softening_strain = 5e-3;
    const double E = 1e9, kp = law.peak_strain, l = 0.0125, ligament = 0.2;
    auto sigma = [&](double e)
    { return E * e * (1 - DamageMaterial<2>::softening(law, 0.9999, e).first); };
    const unsigned int n = 2000; // Simpson's rule on [0, kp]
    double pre_peak = sigma(0) + sigma(kp);
    for (unsigned int i = 1; i < n; ++i)
      pre_peak += (i % 2 ? 4 : 2) * sigma(kp * i / n);
    pre_peak *= kp / (3 * n);
    return ligament * (h * pre_peak + sigma(kp) * law.softening_strain * l);
  }
} // namespace

TEST(PathFollowing, FollowsTheNotchedBarPastSnapBackDissipatingTheCrackBandsFractureEnergy)
{
  for (const unsigned int refinements : {1u, 2u})
  {
    SCOPED_TRACE("Global refinements = " + std::to_string(refinements));
    const auto parameters = fe2dem::fem::testing::job(notched_bar_past_snap_back(refinements),
                                                      std::to_string(refinements));
    Solid<2> solid(parameters, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    ASSERT_TRUE(solid.run().completed);
    const auto curve = columns(parameters.output.directory + "/curve.csv");
    expect_followed_past_snap_back(curve, 6e-4);

    // The band is one row of cells of size h: the crack band's fracture energy (within 2 %:
    // measured 0.7 % below on both meshes, the cells beside the band softening a little and
    // the band not quite broken).
    const double h = 0.05 / (1 << refinements);
    const double expected = crack_band_fracture_energy(h);
    EXPECT_NEAR(dissipated_energy(curve), expected, 0.02 * expected);
  }
}

TEST(PathFollowing, AThreeDimensionalNotchedBarPassesItsSnapBack)
{
  // One layer of cells (thickness 0.05, z = 0 a symmetry plane); the opening between nodes on
  // the upper notch's lips at z = 0.
  std::string job = notched_bar_past_snap_back(0);
  auto set = [&](const std::string &what, const std::string &by)
  { job.replace(job.find(what), what.size(), by); };
  set("set Dimension = 2", "set Dimension = 3");
  set(" set Coarse cell size", " set Thickness = 0.05\n set Coarse cell size");
  set("0: xy: 0; 1: x: 0 0, 1 1e-3", "0: xyz: 0; 1: x: 0 0, 1 1e-3\n set Symmetry = 4: z");
  set("0.5, 0.4; 0.55, 0.4", "0.5, 0.4, 0; 0.55, 0.4, 0");
  auto parameters = fe2dem::fem::testing::job(job);
  parameters.stepping.end_time = 0.4;
  Solid<3> solid(parameters, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  ASSERT_TRUE(solid.run().completed);
  expect_followed_past_snap_back(columns(parameters.output.directory + "/curve.csv"), 0.4 * 6e-4);
}

TEST(PathFollowing, DisplacementControlStopsAtTheSnapBack)
{
  std::string job = notched_bar_past_snap_back(1);
  job.replace(job.find("set Control = opening"), 21, "set Control = none");
  job.replace(job.find("set Minimum step = 1e-5"), 23, "set Minimum step = 1e-3");
  Solid<2> solid(fe2dem::fem::testing::job(job), MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  const RunSummary summary = solid.run();
  EXPECT_FALSE(summary.completed);
  EXPECT_LT(summary.time, 0.25); // the peak is near u = 1.6e-4
}

TEST(PathFollowing, RestartContinuesExactly)
{
  using fe2dem::fem::testing::quiet;
  auto first = fe2dem::fem::testing::job(notched_bar_past_snap_back(1), ".first");
  first.stepping.end_time = 0.5; // a time of the opening's programme: both runs step onto it
  {
    Solid<2> solid(first, MPI_COMM_WORLD, quiet());
    ASSERT_TRUE(solid.run().completed);
  }
  const auto whole = fe2dem::fem::testing::job(notched_bar_past_snap_back(1), ".whole");
  {
    Solid<2> solid(whole, MPI_COMM_WORLD, quiet());
    ASSERT_TRUE(solid.run().completed);
  }
  auto second = fe2dem::fem::testing::job(notched_bar_past_snap_back(1), ".second");
  second.output.restart_from = first.output.directory + "/checkpoint";
  Solid<2> continued(second, MPI_COMM_WORLD, quiet());
  EXPECT_EQ(continued.time(), 0.5);
  ASSERT_TRUE(continued.run().completed);
  const std::string curve = contents(whole.output.directory + "/curve.csv");
  EXPECT_NE(curve.find("load_factor,opening"), std::string::npos);
  EXPECT_EQ(contents(second.output.directory + "/curve.csv"), curve);
}

namespace
{
  std::string refusal(const std::string &job)
  {
    try
    {
      Solid<2> solid(fe2dem::fem::testing::job(job), MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    }
    catch (const std::exception &e)
    {
      return e.what();
    }
    return "no error";
  }
} // namespace

TEST(PathFollowing, BadInputIsRefusedNamingTheParameter)
{
  auto with = [](const std::string &what, const std::string &by)
  {
    std::string job = notched_bar_past_snap_back(0);
    job.replace(job.find(what), what.size(), by);
    return refusal(job);
  };
  const std::string kinked = with("1: x: 0 0, 1 1e-3", "1: x: 0 0, 1 1e-3, 2 0");
  EXPECT_NE(kinked.find("Boundary conditions/Displacement of boundary 1"), std::string::npos)
      << kinked;
  EXPECT_NE(kinked.find("must be linear"), std::string::npos) << kinked;
  const std::string unscaled = with("1: x: 0 0, 1 1e-3", "1: x: 0");
  EXPECT_NE(unscaled.find("no displacement programme changes with the load factor"),
            std::string::npos)
      << unscaled;
  const std::string one_point = with("0.5, 0.4; 0.55, 0.4", "0.5, 0.4");
  EXPECT_NE(one_point.find("Path following/Opening points"), std::string::npos) << one_point;
  const std::string syntax = with("0.5, 0.4; 0.55, 0.4", "0.5 0.4; 0.55 0.4");
  EXPECT_NE(syntax.find("should read 'x1, y1; x2, y2'"), std::string::npos) << syntax;
  const std::string same_node = with("0.5, 0.4; 0.55, 0.4", "0.5, 0.4; 0.501, 0.4");
  EXPECT_NE(same_node.find("same mesh node"), std::string::npos) << same_node;
  const std::string z = with("set Control = opening", "set Control = opening\n"
                                                      " set Opening component = z");
  EXPECT_NE(z.find("z in a 2D job"), std::string::npos) << z;
}
