// The pair loop four pairs at a time (dem/pair_lanes.h) performs the one-pair loop's operations
// lane by lane and adds the forces in the list's order: every scene it covers runs the same
// trajectory bit for bit with either loop, and in both instruction encodings. The scenes go
// through every branch the lanes select: plastic loading (also beyond delta_max*), unloading,
// the adhesive re-set, breaking, sticking and slipping springs, fresh contacts, image shifts;
// and the measured kernels' stress and energy ledger are the same too.
#include "scenes.h"

#include "dem/kernel_isa.h"

#include <algorithm>

#include <gtest/gtest.h>

using namespace fe2dem::dem;
using namespace fe2dem::dem::test;

namespace
{
  /// The systems make() builds with the one-pair loop, with the lanes, and with the lanes in
  /// the baseline encoding.
  template <class Make>
  std::vector<System> built_three_ways(Make make)
  {
    std::vector<System> systems;
    use_one_pair_loop(true);
    systems.push_back(make());
    use_one_pair_loop(false);
    systems.push_back(make());
    use_baseline_kernels(true);
    systems.push_back(make());
    use_baseline_kernels(false);
    return systems;
  }

  std::size_t touching_pairs(const System &s)
  {
    const std::vector<std::uint8_t> &touching = s.neighbours().pairs.history.touching;
    return std::count(touching.begin(), touching.end(), 1);
  }

  /// Every third step measured (stress, energy ledger): both kernels of each law.
  void step_all(std::vector<System> &systems, int steps)
  {
    for (int n = 0; n < steps; ++n)
      for (System &s : systems)
        s.step(n % 3 == 0);
  }

  void expect_same_runs(const std::vector<System> &systems)
  {
    for (std::size_t k = 1; k < systems.size(); ++k)
    {
      SCOPED_TRACE(k == 1 ? "lanes" : "lanes, baseline encoding");
      expect_same_trajectory(systems[0], systems[k]);
      const EnergyLedger &a = systems[0].ledger(), &b = systems[k].ledger();
      EXPECT_EQ(a.viscous, b.viscous);
      EXPECT_EQ(a.normal_work, b.normal_work);
      EXPECT_EQ(a.sliding_work, b.sliding_work);
      EXPECT_EQ(systems[0].last_tally().stored_normal, systems[k].last_tally().stored_normal);
      EXPECT_EQ(systems[0].last_tally().stored_sliding, systems[k].last_tally().stored_sliding);
    }
  }

  /// Adhesive, plastic, viscous, frictional; phi_f small enough that deep contacts load past
  /// delta_max* (elastic there).
  ContactParameters shallow_plastic_law()
  {
    ContactParameters law = frictional_luding_law();
    law.gamma = 1e-3;
    law.phi_f = 0.004;
    return law;
  }

  /// 512 overlapping, stirred spheres in a cell sheared in x-y and stretched along z.
  System sheared_stretched_lattice(const ContactParameters &law, bool local_adhesion,
                                   int threads = 1, bool track_energy = false)
  {
    const int n = 8;
    const double s0 = 1.96 * kRadius;
    Particles P = cubic_lattice(n, s0, kRadius, 0.2, 3);
    Random random(11);
    for (std::size_t i = 0; i < P.size(); ++i)
      P.velocity[i] = Vec3(random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5);
    PeriodicCell cell = PeriodicCell::box(Vec3::Constant(n * s0));
    cell.control.velocity_gradient(0, 1) = 300;
    cell.control.velocity_gradient(2, 2) = 100;
    SimulationSettings s = settings(2e-6, track_energy);
    s.local_adhesion = local_adhesion;
    s.threads = threads;
    return System(std::move(P), cell, ContactTable(1, law), s);
  }
} // namespace

TEST(PairLanes, EqualTheOnePairLoopBitForBitBetweenWallsInCompressionAndTension)
{
  const ContactParameters law = shallow_plastic_law();
  const PackingScene scene = loose_packing(300, law);
  std::vector<System> systems = built_three_ways(
      [&]
      {
        SimulationSettings s = settings(2e-6, true); // the ledger: every step measured
        s.background_damping = 1e-3;
        return System(scene.particles, scene.box, scene.walls, law, s);
      });
  for (System &s : systems)
    for (Wall &w : s.walls())
    {
      w.programme.control = WallControl::stress;
      w.programme.target_stress = 5e4;
    }
  step_all(systems, 3000);
  ASSERT_GT(touching_pairs(systems[0]), 450u);
  for (System &s : systems) // pulled apart: contacts unload, go adhesive and break
    for (Wall &w : s.walls())
      w.programme.target_stress = -2e4;
  step_all(systems, 3000);
  ASSERT_GT(systems[0].broken_contacts(), 100u);
  expect_same_runs(systems);
}

TEST(PairLanes, EqualTheOnePairLoopBitForBitInAShearedStretchedPeriodicCellForEachLaw)
{
  ContactParameters frictionless = shallow_plastic_law();
  frictionless.sliding = {};
  ContactParameters linear = linear_law(1e4, 1e-3);
  linear.sliding = {3e3, 1e-3, 0.5};
  const std::vector<std::pair<const char *, ContactParameters>> laws = {
      {"adhesive, plastic, viscous, sliding", shallow_plastic_law()},
      {"frictionless", frictionless},
      {"linear with sliding", linear}};
  for (const auto &[name, law] : laws)
    for (bool local : {false, true})
    {
      if (local && !law.plastic())
        continue; // local adhesion is a plastic law's
      SCOPED_TRACE(std::string(name) + (local ? ", local adhesion" : ""));
      std::vector<System> systems =
          built_three_ways([&] { return sheared_stretched_lattice(law, local); });
      step_all(systems, 200);
      if (local) // heal half the pairs: their own kc from now on
      {
        std::vector<std::uint8_t> selected(systems[0].neighbours().pairs.size());
        for (std::size_t c = 0; c < selected.size(); c += 2)
          selected[c] = 1;
        for (System &s : systems)
          s.heal_pairs(3 * law.kc, selected);
      }
      step_all(systems, 200);
      ASSERT_GT(touching_pairs(systems[0]), 200u);
      ASSERT_GT(systems[0].neighbours().builds, 3u);
      ASSERT_GT(systems[0].broken_contacts(), 50u);
      expect_same_runs(systems);
    }
}

TEST(PairLanes, EqualTheOnePairLoopBitForBitOnTwoThreads)
{
  // the threads' loop puts each contact into its slot instead of adding it (pair_threads.h)
  std::vector<System> systems = built_three_ways(
      [] { return sheared_stretched_lattice(shallow_plastic_law(), false, 2, true); });
  step_all(systems, 400);
  ASSERT_GT(touching_pairs(systems[0]), 200u);
  ASSERT_GT(systems[0].broken_contacts(), 50u);
  expect_same_runs(systems);
}
