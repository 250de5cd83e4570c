// Species: a contact law per pair of particle materials and per material on a wall, against
// the analytic binary collisions of contact-model.md, and the lookup's arithmetic against the
// one-law kernels.
#include "dem/contact_law.h"
#include "dem/contact_table.h"
#include "dem/material_regions.h"
#include "dem/protocols/healing.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

using namespace fe2dem::dem;
using namespace fe2dem::dem::test;

namespace
{
  constexpr double kDenseDensity = 3 * kDensity; // material 1

  double mass_of(std::uint8_t material)
  {
    return (material == 0 ? 1.0 : 3.0) * sphere_mass();
  }

  /// Three head-on pairs far apart: materials 0-0, 0-1 and 1-1, each approaching at speed v,
  /// `gap` apart (0: touching).
  Particles three_pairs(double v, double gap = 0)
  {
    const double x = kRadius + 0.5 * gap;
    Particles P;
    const std::uint8_t left[] = {0, 0, 1}, right[] = {0, 1, 1};
    for (int k = 0; k < 3; ++k)
    {
      const double y = 10 * k * kRadius;
      const double m_l = mass_of(left[k]), m_r = mass_of(right[k]);
      // momentum zero: each moves against the other in proportion to the other's mass
      P.add(Vec3(-x, y, 0), kRadius, left[k] ? kDenseDensity : kDensity,
            Vec3(v * m_r / (m_l + m_r), 0, 0), Vec3::Zero(), left[k]);
      P.add(Vec3(x, y, 0), kRadius, right[k] ? kDenseDensity : kDensity,
            Vec3(-v * m_l / (m_l + m_r), 0, 0), Vec3::Zero(), right[k]);
    }
    return P;
  }

  Box big_box()
  {
    Box box;
    box.lower = Vec3::Constant(-50 * kRadius);
    box.upper = Vec3::Constant(50 * kRadius);
    return box;
  }

  double reduced_mass(int pair)
  {
    const double a = mass_of(pair == 2), b = mass_of(pair >= 1);
    return a * b / (a + b);
  }

  /// Runs until all three pairs touched and separated; returns the relative speeds after.
  std::array<double, 3> rebound_speeds(System &s, std::uint64_t max_steps)
  {
    for (std::uint64_t n = 0; n < max_steps; ++n)
    {
      s.step(false);
      bool apart = true;
      for (int k = 0; k < 3; ++k)
        apart = apart && s.particles().velocity[2 * k + 1][0] > s.particles().velocity[2 * k][0];
      if (apart && s.neighbours().pairs.history.touching ==
                       std::vector<std::uint8_t>(s.neighbours().pairs.size(), 0))
        break;
    }
    std::array<double, 3> out;
    for (int k = 0; k < 3; ++k)
      out[k] = s.particles().velocity[2 * k + 1][0] - s.particles().velocity[2 * k][0];
    return out;
  }
} // namespace

// Three linear spring-dashpots, one per pair of materials: each pair rebounds with its own
// e = exp(-eta tc), eta = gamma/(2 m_ij), with m_ij of its two materials.
TEST(Species, EachPairOfMaterialsCollidesByItsOwnLinearLaw)
{
  const double v = 0.1;
  const ContactParameters laws[3] = {linear_law(1e3, 2e-3), linear_law(4e3, 1e-3),
                                     linear_law(2e3, 6e-3)};
  ContactTable table(2, laws[0]);
  table.set(1, 0, laws[1]);
  table.set(1, 1, laws[2]);
  EXPECT_FALSE(table.uniform());
  System s(three_pairs(v), big_box(), {}, table, settings(5e-8));
  const std::array<double, 3> e = rebound_speeds(s, 400000);
  for (int k = 0; k < 3; ++k)
  {
    const double m = reduced_mass(k), eta = laws[k].gamma / (2 * m);
    const double tc = M_PI / std::sqrt(laws[k].k2_max / m - eta * eta);
    EXPECT_NEAR(e[k] / v, std::exp(-eta * tc), 2e-4) << "pair " << k;
  }
}

// Three elasto-plastic laws (Luding, no adhesion) with their own k1/k2 and phi_f: each pair's
// e^2 is that of its own chi = v / (omega_1 delta_max*) (contact-model.md).
TEST(Species, EachPairOfMaterialsCollidesByItsOwnPlasticLaw)
{
  const double v = 0.05, k2 = 1e3;
  const ContactParameters laws[3] = {luding_law(k2, 0.2, 0, 0.05), luding_law(k2, 0.5, 0, 0.02),
                                     luding_law(2 * k2, 0.8, 0, 0.1)};
  ContactTable table(2, laws[0]);
  table.set(0, 1, laws[1]);
  table.set(1, 1, laws[2]);
  System s(three_pairs(v), big_box(), {}, table, settings(5e-8));
  const std::array<double, 3> e = rebound_speeds(s, 2000000);
  for (int k = 0; k < 3; ++k)
  {
    const ContactParameters &p = laws[k];
    const double m = reduced_mass(k), r = p.k1 / p.k2_max;
    const double d_star = luding_delta_max_star(p.k1, p.k2_max, p.phi_f, 0.5 * kRadius);
    const double chi = v / (std::sqrt(p.k1 / m) * d_star);
    const double e_sq = chi <= 1 ? r / (r + (1 - r) * chi) : 1 - (1 - r) / (chi * chi);
    EXPECT_NEAR(e[k] / v, std::sqrt(e_sq), 1e-3) << "pair " << k << ", chi " << chi;
  }
}

// A pair without friction in a scene whose other pairs have it (the sliding mode compiled in
// for all, with a spring-less slider for it): its oblique impact is that of the frictionless
// kernel bit for bit, while the frictional pair spins and loses energy to sliding.
TEST(Species, APairWithoutFrictionFeelsNoneAmongFrictionalPairs)
{
  ContactParameters frictional = linear_law(1e3);
  frictional.sliding = {500, 0, 0.5};
  ContactTable table(2, linear_law(1e3)); // no sliding spring at all
  table.set(1, 1, frictional);
  const Vec3 v(0.05, 0.05, 0);
  const auto pair = [&](Particles &P, double y, std::uint8_t m)
  {
    P.add(Vec3(-kRadius, y, 0), kRadius, kDensity, 0.5 * v, Vec3::Zero(), m);
    P.add(Vec3(kRadius, y, 0), kRadius, kDensity, -0.5 * v, Vec3::Zero(), m);
  };
  Particles P, alone;
  pair(P, 0, 0);
  pair(P, 10 * kRadius, 1);
  pair(alone, 0, 0);
  System s(std::move(P), big_box(), {}, table, settings(1e-7));
  System frictionless(std::move(alone), big_box(), {}, linear_law(1e3), settings(1e-7));
  for (int n = 0; n < 40000; ++n)
  {
    s.step(false);
    frictionless.step(false);
  }
  const Particles &Q = s.particles();
  for (int i = 0; i < 2; ++i)
  {
    EXPECT_EQ(Q.position[i], frictionless.particles().position[i]);
    EXPECT_EQ(Q.velocity[i], frictionless.particles().velocity[i]);
    EXPECT_EQ(Q.spin[i].norm(), 0.0);
  }
  const auto kinetic = [&](int i)
  {
    const double m = Q.mass[i], I = 1 / Q.inv_inertia[i];
    return 0.5 * m * Q.velocity[i].squaredNorm() + 0.5 * I * Q.spin[i].squaredNorm();
  };
  const double before = 0.25 * sphere_mass() * v.squaredNorm(); // per pair
  EXPECT_NEAR(kinetic(0) + kinetic(1), before, 1e-6 * before);  // elastic, frictionless
  EXPECT_GT(Q.spin[2].norm(), 1.0);
  EXPECT_LT(kinetic(2) + kinetic(3), 0.99 * before); // friction slipped and dissipated
  for (std::size_t i = 0; i < Q.size(); ++i)
    EXPECT_TRUE(Q.velocity[i].allFinite() && Q.spin[i].allFinite());
}

// A mode switched off for every pair after construction (frictionless unloading) stays compiled
// in: a pair whose slider has a viscosity but no spring is still given the unit spring, so its
// contact stays finite (slider_force would divide by k = 0).
TEST(Species, ASliderWithoutSpringStaysFiniteOnceFrictionIsOffForAll)
{
  ContactParameters frictional = linear_law(1e3), viscous_only = linear_law(1e3);
  frictional.sliding = {500, 0, 0.5};
  viscous_only.sliding = {0, 1e-3, 0}; // inactive: no spring, no friction
  ContactTable table(2, frictional);
  table.set(1, 1, viscous_only);
  Particles P;
  const Vec3 v(0.05, 0.05, 0);
  for (std::uint8_t m : {0, 1})
  {
    P.add(Vec3(-kRadius, 10 * m * kRadius, 0), kRadius, kDensity, 0.5 * v, Vec3::Zero(), m);
    P.add(Vec3(kRadius, 10 * m * kRadius, 0), kRadius, kDensity, -0.5 * v, Vec3::Zero(), m);
  }
  System s(std::move(P), big_box(), {}, table, settings(1e-7));
  s.set_pair_sliding_friction(0);
  EXPECT_EQ(s.pair_laws().law(1, 1).sliding.k, 0.0);
  for (int n = 0; n < 20000; ++n)
    s.step(false);
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    EXPECT_TRUE(s.particles().velocity[i].allFinite() && s.particles().spin[i].allFinite()) << i;
  EXPECT_GT(std::abs(s.particles().velocity[3][0]), 0.0);
}

// A protocol's adhesion (sintering, relaxation, healing of all) is that of the pairs without a
// law of their own; a pair with its own law keeps its kc, also with local adhesion.
TEST(Species, AProtocolAdhesionChangesOnlyThePairsWithoutALawOfTheirOwn)
{
  ContactTable table(2, luding_law(1e3, 0.5, 10, 0.05));
  table.set(1, 1, luding_law(1e3, 0.5, 300, 0.05));
  for (bool local : {false, true})
  {
    SimulationSettings st = settings(1e-7);
    st.local_adhesion = local;
    System s(three_pairs(0), big_box(), {}, table, st);
    s.set_pair_adhesion(50);
    EXPECT_EQ(s.pair_laws().law(0, 0).kc, 50);
    EXPECT_EQ(s.pair_laws().law(0, 1).kc, 50);
    EXPECT_EQ(s.pair_laws().law(1, 1).kc, 300);
    if (local)
    {
      const PairList &pairs = s.neighbours().pairs;
      ASSERT_EQ(pairs.size(), 3u); // 0-0, 0-1, 1-1 in that order
      EXPECT_EQ(pairs.history.kc[0], 50);
      EXPECT_EQ(pairs.history.kc[1], 50);
      EXPECT_EQ(pairs.history.kc[2], 300);
    }
  }
}

// A local healing event selects as a global one changes: the pairs of the scene's law, not a
// pair with a law of its own (a notch cut as a non-adhesive material stays cut), unless the
// event names one of its materials (a healing agent).
TEST(Species, ALocalHealingEventLeavesThePairsWithALawOfTheirOwnUnlessItNamesTheirMaterial)
{
  ContactTable table(2, luding_law(1e3, 0.5, 10, 0.05));
  table.set(1, 1, luding_law(1e3, 0.5, 300, 0.05));
  SimulationSettings st = settings(1e-7);
  st.local_adhesion = true;
  System s(three_pairs(0), big_box(), {}, table, st);
  ASSERT_EQ(s.neighbours().pairs.size(), 3u); // 0-0, 0-1, 1-1 in that order
  protocols::HealingEvent slab;
  slab.where = protocols::HealingWhere::region;
  slab.region_axis = 0;
  EXPECT_EQ(protocols::pairs_to_heal(s, slab), (std::vector<std::uint8_t>{1, 1, 0}));
  protocols::HealingEvent agent;
  agent.material = 1;
  EXPECT_EQ(protocols::pairs_to_heal(s, agent), (std::vector<std::uint8_t>{0, 1, 1}));
  protocols::HealingEvent matrix;
  matrix.material = 0;
  EXPECT_EQ(protocols::pairs_to_heal(s, matrix), (std::vector<std::uint8_t>{1, 1, 0}));
}

// Particles/Material regions: the particles whose centres lie in a box, given as fractions of
// the particles' bounding box (radii included), take its material and density; a later box
// wins where boxes overlap.
TEST(Species, MaterialRegionsGiveTheParticlesInsideTheirMaterialAndDensity)
{
  Particles P;
  for (int k = 0; k <= 10; ++k) // centres x = k on a line, radius 0.5: the extent is [-0.5, 10.5]
    P.add(Vec3(k, 0, 0), 0.5, kDensity);
  const std::vector<double> densities = {kDensity, kDenseDensity, 5 * kDensity};
  std::vector<MaterialRegion> regions = parse_material_regions(
      "1: 0.3, 0, 0, 0.7, 1, 1; 2: 0.6, 0, 0, 1, 1, 1"); // x in [2.8, 7.2] and [6.1, 10.5]
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(assign_material_regions(P, regions, densities), 8u);
  const int expected[] = {0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};
  for (int k = 0; k <= 10; ++k)
  {
    EXPECT_EQ(P.material[k], expected[k]) << "particle at x = " << k;
    EXPECT_DOUBLE_EQ(P.mass[k], densities[expected[k]] * 4.0 / 3.0 * M_PI * 0.125);
  }
  EXPECT_THROW(assign_material_regions(P, parse_material_regions("3: 0, 0, 0, 1, 1, 1"), densities),
               std::invalid_argument);
  for (const char *bad :
       {"1 0, 0, 0, 1, 1, 1", "x: 0, 0, 0, 1, 1, 1", "1: 0, 0, 0, 1, 1", "1: 0, 0, 0, 1, 1, 1, 1",
        "1: 0, 0, 0, 1.5, 1, 1", "1: 0.5, 0, 0, 0.5, 1, 1", "1: 0, 0, a, 1, 1, 1"})
    EXPECT_THROW(parse_material_regions(bad), std::invalid_argument) << bad;
  EXPECT_TRUE(parse_material_regions(" ").empty());
}

// A floor meeting each material by its own law: e = exp(-eta tc) with the particle's own mass.
TEST(Species, AWallMeetsEachMaterialByItsOwnLaw)
{
  const double k = 1e3, v = 0.1;
  const ContactParameters laws[2] = {linear_law(k, 2e-3), linear_law(k, 8e-3)};
  Particles P;
  P.add(Vec3(0, 0, kRadius), kRadius, kDensity, Vec3(0, 0, -v), Vec3::Zero(), 0);
  P.add(Vec3(10 * kRadius, 0, kRadius), kRadius, kDenseDensity, Vec3(0, 0, -v), Vec3::Zero(), 1);
  Wall floor = floor_wall(laws[0]);
  floor.material_contact = {laws[0], laws[1]};
  Box box;
  box.upper = Vec3::Constant(1);
  System s(std::move(P), box, {floor}, ContactTable(2, linear_law(k)), settings(1e-7));
  for (int n = 0; n < 100000; ++n)
    s.step(false);
  for (int m = 0; m < 2; ++m)
  {
    const double mass = mass_of(m), eta = laws[m].gamma / (2 * mass);
    const double tc = M_PI / std::sqrt(k / mass - eta * eta);
    EXPECT_NEAR(s.particles().velocity[m][2] / v, std::exp(-eta * tc), 2e-4) << "material " << m;
  }
}

namespace
{
  /// A loose packing of two materials compressed by six servo walls, stepped with the energy
  /// ledger (every step measured).
  System two_material_packing(const ContactTable &pairs, const std::vector<Wall> &walls,
                              const PackingScene &scene)
  {
    Particles P = scene.particles;
    assign_materials(P, {kDensity, kDenseDensity}, {0.7, 0.3}, 3);
    SimulationSettings s = settings(2e-6, true);
    s.background_damping = 1e-3;
    System system(std::move(P), scene.box, walls, pairs, s);
    for (Wall &w : system.walls())
    {
      w.programme.control = WallControl::stress;
      w.programme.target_stress = 2e3;
    }
    return system;
  }
} // namespace

// The lookup changes no arithmetic: a table whose pairs differ only in a mode none of them has
// (a rolling spring without friction) runs the species kernels (pairs and walls) and gives the
// one-law scene's trajectory, stress and energies bit for bit.
TEST(Species, TheLookupKernelsEqualTheOneLawKernelsBitForBit)
{
  ContactParameters law = luding_law(2e3, 0.5, 200, 0.05);
  law.gamma = 2e-3;
  law.sliding = {1e3, 1e-3, 0.4};
  ContactParameters same = law;
  same.rolling.k = 5; // inactive (mu = 0): the same force, another table entry
  const PackingScene scene = loose_packing(120, law);
  ContactTable table(2, law);
  table.set(0, 1, same);
  ASSERT_FALSE(table.uniform());
  std::vector<Wall> walls = scene.walls;
  for (Wall &w : walls)
    w.material_contact = {law, same};

  System one = two_material_packing(ContactTable(law), scene.walls, scene);
  System species = two_material_packing(table, walls, scene);
  for (int n = 0; n < 3000; ++n)
  {
    one.step(false);
    species.step(false);
  }
  ASSERT_GT(one.last_tally().touching, 50u);
  for (std::size_t i = 0; i < one.particles().size(); ++i)
  {
    ASSERT_EQ(one.particles().position[i], species.particles().position[i]) << i;
    ASSERT_EQ(one.particles().spin[i], species.particles().spin[i]) << i;
  }
  EXPECT_EQ(one.stress(), species.stress());
  EXPECT_EQ(one.ledger().viscous, species.ledger().viscous);
  EXPECT_EQ(one.ledger().normal_work, species.ledger().normal_work);
  EXPECT_EQ(one.ledger().sliding_work, species.ledger().sliding_work);
}

// Local adhesion (a kc per contact, for local healing) with species: a pair entering the
// neighbour list during the run takes its own materials' kc, so each pair rebounds with the
// adhesive e(chi) of its own law (contact-model.md), exactly as without local adhesion.
TEST(Species, WithLocalAdhesionAPairEntersTheListWithItsMaterialsAdhesion)
{
  const double v = 0.2, gap = 0.5 * kRadius; // beyond the skin: listed only on the way
  const ContactParameters laws[3] = {luding_law(1e3, 0.2, 50, 0.02),
                                     luding_law(1e3, 0.5, 300, 0.02),
                                     luding_law(2e3, 0.5, 400, 0.02)};
  ContactTable table(2, laws[0]);
  table.set(0, 1, laws[1]);
  table.set(1, 1, laws[2]);
  SimulationSettings local = settings(2e-8);
  local.local_adhesion = true;
  System s(three_pairs(v, gap), big_box(), {}, table, local);
  System law_kc(three_pairs(v, gap), big_box(), {}, table, settings(2e-8));
  ASSERT_EQ(s.neighbours().pairs.size(), 0u);
  const std::array<double, 3> e = rebound_speeds(s, 2000000);
  rebound_speeds(law_kc, 2000000);
  const PairList &listed = s.neighbours().pairs;
  ASSERT_EQ(listed.size(), 3u);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(listed.history.kc[k], laws[k].kc) << "pair " << k;
    const ContactParameters &p = laws[k];
    const double m = reduced_mass(k), k1 = p.k1, k2 = p.k2_max, kc = p.kc;
    const double d_star = luding_delta_max_star(k1, k2, p.phi_f, 0.5 * kRadius);
    const double chi = v / (std::sqrt(k1 / m) * d_star);
    const double k2c = chi <= 1 ? k1 + (k2 - k1) * chi : k2;
    const double e_sq = chi <= 1
                            ? k1 / k2c - kc * (k2c - k1) * (k2c - k1) / (k1 * k2c * (k2c + kc))
                            : 1 - (1 - k1 / k2) / (chi * chi) -
                                  kc * (k2 - k1) * (k2 - k1) / (k1 * k2 * (k2 + kc)) / (chi * chi);
    EXPECT_NEAR(e[k] / v, std::sqrt(e_sq), 1e-3) << "pair " << k << ", chi " << chi;
  }
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    EXPECT_EQ(s.particles().velocity[i], law_kc.particles().velocity[i]) << i;
}

// The time step is checked on the stiffest pair of materials, with its own masses.
TEST(Species, TheShortestContactTimeIsThatOfTheStiffestPairOfMaterials)
{
  ContactTable table(2, linear_law(1e3));
  table.set(0, 1, linear_law(1e5));
  System s(three_pairs(0), big_box(), {}, table, settings(1e-7));
  EXPECT_NE(s.contact_time().limited.find("materials 0 and 1"), std::string::npos)
      << s.contact_time().limited;
  EXPECT_NEAR(s.contact_time().tc, M_PI / std::sqrt(1e5 / reduced_mass(1)), 1e-15);
}

TEST(Species, TablesTheKernelsCannotRunAreRefusedNamingTheCause)
{
  const auto refused = [](auto make, const std::string &cause)
  {
    try
    {
      make();
      ADD_FAILURE() << "accepted; expected: " << cause;
    }
    catch (const std::invalid_argument &e)
    {
      EXPECT_NE(std::string(e.what()).find(cause), std::string::npos) << e.what();
    }
  };
  ContactTable mixed(2, luding_law(1e3, 0.5, 0, 0.05));
  mixed.set(1, 1, linear_law(1e3));
  refused([&] { System(three_pairs(0.1), big_box(), {}, mixed, settings(1e-7)); },
          "normal law's kind");
  ContactTable two(2, linear_law(1e3));
  two.set(0, 1, linear_law(2e3));
  refused(
      [&]
      {
        Particles P = three_pairs(0.1);
        P.material[5] = 2;
        System(std::move(P), big_box(), {}, two, settings(1e-7));
      },
      "particle 5 is of material 2");
  refused([&] { two.set(0, 2, linear_law(1e3)); }, "materials 0-2");
  refused(
      [&]
      {
        Wall floor = floor_wall(linear_law(1e3));
        floor.material_contact = {linear_law(1e3), linear_law(2e3)};
        Box box;
        box.upper = Vec3::Constant(1);
        Particles P;
        P.add(Vec3(0, 0, 2 * kRadius), kRadius, kDensity);
        System(std::move(P), box, {floor}, linear_law(1e3), settings(1e-7));
      },
      "has laws for 2 materials, the particle pairs for 1");
  refused(
      [&]
      {
        System s(three_pairs(0.1), big_box(), {}, two, settings(1e-7));
        ContactTable with_friction = two;
        with_friction.modify_all([](ContactParameters &p) { p.sliding = {1e3, 0, 0.5}; });
        s.set_pair_laws(with_friction);
      },
      "switch on an effect");
}
