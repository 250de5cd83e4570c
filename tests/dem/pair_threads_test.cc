// Threads over the pair loop of one large system (pair_threads.h): any thread count gives the
// one-thread trajectory and stress bit for bit, and the energies to round-off (exactly among
// thread counts above one).
#include "scenes.h"

#include <gtest/gtest.h>

using namespace fe2dem::dem;
using namespace fe2dem::dem::test;

namespace
{
  /// 4096 overlapping spheres (a jittered, stirred lattice, some 10 000 listed pairs: 10
  /// blocks) with adhesion, plasticity and friction, sheared with a stress-controlled z axis (the
  /// servo reads the stress of every step) and the energy ledger on.
  System sheared_lattice(int threads)
  {
    const int n = 16;
    const double a = kRadius, s0 = 1.98 * a;
    ContactParameters law = frictional_luding_law();
    law.gamma = 1e-3;
    SimulationSettings s = settings(2e-6, true);
    s.threads = threads;
    Particles P = cubic_lattice(n, s0, a, 0.2, 2);
    Random random(5); // stirred, so that the lists change at their rebuilds
    for (Vec3 &v : P.velocity)
      v = Vec3(random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5);
    return System(std::move(P), sheared_servo_cell(n * s0), law, s);
  }
} // namespace

TEST(PairThreads, AnyThreadCountGivesTheOneThreadTrajectoryBitForBit)
{
  System one = sheared_lattice(1), two = sheared_lattice(2), three = sheared_lattice(3);
  ASSERT_GT(one.neighbours().pairs.size(), 3 * PairThreads::kBlock);
  for (int step = 0; step < 150; ++step)
  {
    one.step(false);
    two.step(false);
    three.step(false);
  }
  ASSERT_GT(one.neighbours().builds, 10u) << "the lists must have been rebuilt on the way";
  ASSERT_GT(one.broken_contacts(), 0u);
  expect_same_trajectory(one, two);
  expect_same_trajectory(one, three);
  // the energies: summed over blocks of pairs with threads, in the list's order without
  const EnergyLedger &l1 = one.ledger(), &l2 = two.ledger(), &l3 = three.ledger();
  EXPECT_EQ(l2.viscous, l3.viscous);
  EXPECT_EQ(l2.normal_work, l3.normal_work);
  EXPECT_EQ(l2.sliding_work, l3.sliding_work);
  EXPECT_NEAR(l2.viscous, l1.viscous, 1e-12 * std::abs(l1.viscous));
  EXPECT_NEAR(l2.normal_work, l1.normal_work, 1e-12 * std::abs(l1.normal_work));
  EXPECT_NEAR(l2.sliding_work, l1.sliding_work, 1e-12 * std::abs(l1.sliding_work));
  EXPECT_GT(std::abs(l1.sliding_work), 0.0);
}

// A restore puts back other lists than the threads' entries per particle were made for.
TEST(PairThreads, ARestoredStateContinuesBitForBitOnThreads)
{
  System threaded = sheared_lattice(2), reference = sheared_lattice(1);
  for (int step = 0; step < 60; ++step)
  {
    threaded.step(false);
    reference.step(false);
  }
  const SystemState saved = threaded.state();
  const std::uint64_t builds = threaded.neighbours().builds;
  for (int step = 0; step < 90; ++step)
    threaded.step(false);
  ASSERT_GT(threaded.neighbours().builds, builds + 5);
  ASSERT_NE(threaded.neighbours().pairs.size(), saved.neighbours.pairs.size());
  threaded.restore(saved);
  for (int step = 0; step < 90; ++step)
  {
    threaded.step(false);
    reference.step(false);
  }
  expect_same_trajectory(reference, threaded);
}
