// The force kernels' and half kicks' two encodings (kernel_isa.h): the AVX2 loops perform the
// baseline loops' operations in the same order, so every scene runs the same trajectory, stress
// and energies bit for bit in both (pairs and walls, one law and species, one thread and the
// threaded loop).
#include "scenes.h"

#include "dem/kernel_isa.h"

#include <gtest/gtest.h>

using namespace fe2dem::dem;
using namespace fe2dem::dem::test;

namespace
{
  /// Luding's law with every effect: adhesion, plasticity, viscosity, sliding, rolling, torsion.
  ContactParameters every_effect_law()
  {
    ContactParameters law = frictional_luding_law();
    law.gamma = 1e-3;
    law.rolling = {1e3, 1e-4, 0.1};
    law.torsion = {1e3, 1e-4, 0.1};
    return law;
  }

  /// The system make() builds, once with each encoding (the baseline one first).
  template <class Make>
  std::pair<System, System> built_both_ways(Make make)
  {
    use_baseline_kernels(true);
    System baseline = make();
    use_baseline_kernels(false);
    return {std::move(baseline), make()};
  }

  void expect_same_run(const System &a, const System &b)
  {
    expect_same_trajectory(a, b);
    const EnergyLedger &la = a.ledger(), &lb = b.ledger();
    EXPECT_EQ(la.viscous, lb.viscous);
    EXPECT_EQ(la.normal_work, lb.normal_work);
    EXPECT_EQ(la.sliding_work, lb.sliding_work);
    EXPECT_EQ(la.rolling_work, lb.rolling_work);
    EXPECT_EQ(la.torsion_work, lb.torsion_work);
  }

  /// 512 overlapping, stirred spheres of two materials (alternating; their pairs differ in kc,
  /// so the species kernels run) sheared under a z servo, the energy ledger on.
  System sheared_two_material_lattice(int threads)
  {
    const int n = 8;
    const double s0 = 1.98 * kRadius;
    const ContactParameters law = every_effect_law();
    ContactParameters stickier = law;
    stickier.kc *= 2;
    ContactTable table(2, law);
    table.set(0, 1, stickier);
    Particles P = cubic_lattice(n, s0, kRadius, 0.2, 2);
    Random random(5);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
      P.material[i] = i % 2;
      P.velocity[i] = Vec3(random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5);
    }
    SimulationSettings s = settings(2e-6, true);
    s.threads = threads;
    return System(std::move(P), sheared_servo_cell(n * s0), table, s);
  }
} // namespace

TEST(KernelIsa, Avx2KernelsEqualTheBaselineBitForBitBetweenWalls)
{
  use_baseline_kernels(false);
  if (!avx2_kernels())
    GTEST_SKIP() << "this CPU has no AVX2: the kernels run the baseline encoding only";
  const ContactParameters law = every_effect_law();
  const PackingScene scene = loose_packing(150, law);
  auto [baseline, avx2] = built_both_ways(
      [&]
      {
        SimulationSettings s = settings(2e-6, true);
        s.background_damping = 1e-3;
        System system(scene.particles, scene.box, scene.walls, law, s);
        for (Wall &w : system.walls())
        {
          w.programme.control = WallControl::stress;
          w.programme.target_stress = 2e4;
        }
        return system;
      });
  for (int n = 1; n <= 4000; ++n)
  {
    baseline.step(n % 8 == 0); // measured and plain steps: both kernel kinds
    avx2.step(n % 8 == 0);
  }
  ASSERT_GT(baseline.last_tally().touching, 50u);
  ASSERT_GT(baseline.last_tally().wall_touching, 10u);
  ASSERT_GT(std::abs(baseline.ledger().rolling_work), 0.0);
  expect_same_run(baseline, avx2);
}

TEST(KernelIsa, Avx2KernelsEqualTheBaselineBitForBitInAPeriodicCellOfTwoMaterials)
{
  use_baseline_kernels(false);
  if (!avx2_kernels())
    GTEST_SKIP() << "this CPU has no AVX2: the kernels run the baseline encoding only";
  for (int threads : {1, 2})
  {
    auto [baseline, avx2] = built_both_ways([&] { return sheared_two_material_lattice(threads); });
    for (int step = 0; step < 150; ++step)
    {
      baseline.step(false);
      avx2.step(false);
    }
    ASSERT_GT(baseline.neighbours().builds, 5u);
    ASSERT_GT(baseline.broken_contacts(), 0u);
    SCOPED_TRACE(threads);
    expect_same_run(baseline, avx2);
  }
}
