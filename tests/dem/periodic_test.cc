// The deformable periodic cell: neighbour search across any cell shape, affine motion, the
// relative velocity of the affine field, contacts across the boundary, the stress servo, and an
// exact restart.
#include "dem/generate.h"
#include "dem/io/state_file.h"
#include "dem/observables.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <set>
#include <tuple>

using namespace fe2dem::dem;
using namespace fe2dem::dem::test;

namespace
{
  using Listed = std::set<std::tuple<std::uint32_t, std::uint32_t, int, int, int>>;

  Listed listed_pairs(const PairList &pairs)
  {
    Listed l;
    for (std::size_t c = 0; c < pairs.size(); ++c)
      l.insert({pairs.i[c], pairs.j[c], pairs.image[c][0], pairs.image[c][1], pairs.image[c][2]});
    return l;
  }

  /// Every (i < j, image) closer than a_i + a_j + extra, by trying all images within +-range.
  Listed brute_force(const Particles &P, const Mat3 &H, double extra, int range = 3)
  {
    Listed l;
    for (std::uint32_t i = 0; i < P.size(); ++i)
      for (std::uint32_t j = i + 1; j < P.size(); ++j)
        for (int sx = -range; sx <= range; ++sx)
          for (int sy = -range; sy <= range; ++sy)
            for (int sz = -range; sz <= range; ++sz)
            {
              const Vec3 d = P.position[i] - P.position[j] + H * Vec3(sx, sy, sz);
              const double cut = P.radius[i] + P.radius[j] + extra;
              if (d.squaredNorm() < cut * cut)
                l.insert({i, j, sx, sy, sz});
            }
    return l;
  }

  /// n spheres (radii 1 mm +- 20 %) at random scaled coordinates in [-0.3, 1.3)^3 of H: the
  /// positions are unwrapped, as a run leaves them. Overlaps do not matter to the search.
  Particles scattered(std::size_t n, const Mat3 &H, std::uint64_t seed)
  {
    Random rng(seed);
    Particles P;
    for (std::size_t p = 0; p < n; ++p)
    {
      const Vec3 s(rng.uniform(), rng.uniform(), rng.uniform());
      const double a = kRadius * (0.8 + 0.4 * rng.uniform());
      P.add(H * (1.6 * s - Vec3::Constant(0.3)), a, kDensity);
    }
    return P;
  }

  /// Simple shear gamma in the x-y plane, a stretch along y and a tilt of the z edge.
  Mat3 sheared_cell(const Vec3 &edges, double gamma)
  {
    Mat3 H = edges.asDiagonal();
    H(0, 1) = gamma * edges[1];
    H(0, 2) = 0.2 * edges[2];
    H(1, 2) = -0.1 * edges[2];
    return H;
  }

} // namespace

TEST(PeriodicNeighbours, EqualBruteForceInAShearedCell)
{
  const double skin = 0.2 * kRadius;
  for (double gamma : {0.0, 0.35, -0.6})
  {
    const Mat3 H = sheared_cell(Vec3(14, 12, 13) * kRadius, gamma);
    const Particles P = scattered(250, H, 11);
    PeriodicCell cell;
    cell.H = H;
    NeighbourList nl;
    nl.init(skin, Effects{}, {});
    nl.build(P, cell);
    EXPECT_EQ(listed_pairs(nl.pairs), brute_force(P, H, skin)) << "shear " << gamma;
  }
}

TEST(PeriodicNeighbours, EqualBruteForceInACellOnlyOneOrTwoCutoffsWide)
{
  // 1 and 2 bins across x and y: wrapped neighbour bins repeat with other images.
  const double skin = 0.2 * kRadius;
  const double cutoff = 2 * 1.2 * kRadius + skin;
  const Mat3 H = sheared_cell(Vec3(1.3 * cutoff, 2.4 * cutoff, 12 * kRadius), 0.2);
  const Particles P = scattered(40, H, 5);
  PeriodicCell cell;
  cell.H = H;
  ASSERT_GT(cell.widths().minCoeff(), cutoff);
  NeighbourList nl;
  nl.init(skin, Effects{}, {});
  nl.build(P, cell);
  EXPECT_EQ(listed_pairs(nl.pairs), brute_force(P, H, skin));
}

TEST(PeriodicNeighbours, ACellNarrowerThanTheCutoffIsRefusedWithTheFix)
{
  PeriodicCell cell = PeriodicCell::box(Vec3(2 * kRadius, 20 * kRadius, 20 * kRadius));
  Particles P;
  P.add(Vec3::Constant(kRadius), kRadius, kDensity);
  NeighbourList nl;
  nl.init(0.1 * kRadius, Effects{}, {});
  try
  {
    nl.build(P, cell);
    FAIL() << "expected a refusal";
  }
  catch (const std::invalid_argument &e)
  {
    EXPECT_NE(std::string(e.what()).find("own image"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("larger cell"), std::string::npos) << e.what();
  }
}

TEST(PeriodicNeighbours, NoContactIsMissedWhileAGasIsSheared)
{
  // A dense gas of soft spheres under fast simple shear and extension (the affine motion, not the
  // slow fluctuation, makes the lists stale): every touching pair (brute force over images) is
  // listed at every step, through many rebuilds.
  const Mat3 H0 = Vec3(14, 14, 14).asDiagonal() * kRadius;
  Particles P = scattered(150, H0, 3);
  Random rng(9);
  for (Vec3 &v : P.velocity)
    v = 0.01 * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
  PeriodicCell cell;
  cell.H = H0;
  Mat3 L = Mat3::Zero();
  L(0, 1) = 1000;
  L(2, 2) = 100;
  cell.control = CellControl::strain_rate(L);
  const double k = 1; // soft: the random start overlaps
  System sys(std::move(P), cell, linear_law(k), settings(2e-6));
  for (int n = 0; n < 800; ++n)
  {
    sys.step(false);
    if (n % 20 != 0)
      continue;
    const Listed listed = listed_pairs(sys.neighbours().pairs);
    for (const auto &touching : brute_force(sys.particles(), sys.cell().H, 0.0))
      ASSERT_TRUE(listed.count(touching)) << "step " << n;
  }
  EXPECT_GT(sys.neighbours().builds, 3u);
}

TEST(PeriodicCell, AContactFreeGasMovesAffinelyWithItsFluctuationAndCarriesOnlyKineticStress)
{
  const Mat3 H0 = Vec3(40, 30, 35).asDiagonal() * kRadius;
  Particles P;
  Random rng(4);
  for (int p = 0; p < 30; ++p)
  {
    // tiny spheres far apart: they never touch
    const Vec3 s(rng.uniform(), rng.uniform(), rng.uniform());
    const Vec3 v(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
    P.add(H0 * s, 0.01 * kRadius, kDensity, 1e-3 * v);
  }
  const Particles start = P;
  PeriodicCell cell;
  cell.H = H0;
  Mat3 L;
  L << 20, 50, 0, -10, -30, 5, 0, 15, 10;
  cell.control = CellControl::strain_rate(L);
  const double dt = 1e-5;
  System sys(std::move(P), cell, linear_law(1e-6), settings(dt));
  const int steps = 500;
  Mat3 F = Mat3::Identity();
  for (int n = 0; n < steps; ++n)
  {
    sys.step(n == steps - 1);
    F = (Mat3::Identity() + dt * L) * F;
  }
  EXPECT_LT((sys.cell().H - F * H0).norm(), 1e-12 * H0.norm());
  const Particles &Q = sys.particles();
  Mat3 kinetic = Mat3::Zero();
  for (std::size_t p = 0; p < Q.size(); ++p)
  {
    // x_{n+1} = F_step x_n + dt v: the fluctuation is carried by the later steps' deformation
    Vec3 x = start.position[p];
    for (int n = 0; n < steps; ++n)
      x = (Mat3::Identity() + dt * L) * x + dt * start.velocity[p];
    EXPECT_LT((Q.position[p] - x).norm(), 1e-12 * H0.norm());
    EXPECT_EQ(Q.velocity[p], start.velocity[p]) << "no force acts on a free particle";
    kinetic += Q.mass[p] * Q.velocity[p] * Q.velocity[p].transpose();
  }
  const Observables o = observe(sys);
  EXPECT_EQ(o.contacts, 0u);
  EXPECT_NEAR(o.volume, F.determinant() * H0.determinant(), 1e-12 * o.volume);
  EXPECT_LT((o.stress - kinetic / (F.determinant() * H0.determinant())).norm(),
            1e-12 * o.stress.norm());
  EXPECT_GT(o.stress.norm(), 0);
}

TEST(PeriodicCell, APairAcrossTheBoundaryActsAsTheSamePairInside)
{
  // Same overlap, relative position and velocities: once in the middle of a sheared cell, once
  // split across its y faces (the image shift carries the shear).
  const Mat3 H = sheared_cell(Vec3(20, 20, 20) * kRadius, 0.3);
  const Vec3 d = Vec3(0.3, 1.9, 0.2).normalized() * 1.95 * kRadius; // x_i - x_j
  ContactParameters law = luding_law(1e3, 0.5, 200, 0.05);
  law.gamma = 1e-3;
  law.sliding = {300, 1e-4, 0.5};
  law.rolling = {100, 1e-4, 0.3};
  Mat3 L = Mat3::Zero();
  L(0, 1) = 40;
  auto run = [&](const Vec3 &x_j, const Vec3 &wrap)
  {
    Particles P;
    P.add(x_j + d - wrap, kRadius, kDensity, Vec3(0.01, -0.02, 0.0), Vec3(1, 2, 3));
    P.add(x_j, kRadius, kDensity, Vec3(-0.01, 0.01, 0.005), Vec3(-2, 0, 1));
    PeriodicCell cell;
    cell.H = H;
    cell.control = CellControl::strain_rate(L);
    System sys(std::move(P), cell, law, settings(1e-6));
    for (int n = 0; n < 50; ++n)
      sys.step(true);
    return sys;
  };
  const System inside = run(H * Vec3(0.5, 0.5, 0.5), Vec3::Zero());
  // j just below the y+ face, i wrapped to the bottom of the cell
  const System across = run(H * Vec3(0.5, 0.99, 0.5), H.col(1));
  ASSERT_EQ(across.neighbours().pairs.size(), 1u);
  EXPECT_EQ(across.neighbours().pairs.image[0], (Image{0, 1, 0}));
  const double f = inside.particles().force[0].norm();
  ASSERT_GT(f, 0);
  EXPECT_LT((inside.particles().force[0] - across.particles().force[0]).norm(), 1e-9 * f);
  EXPECT_LT((inside.particles().torque[1] - across.particles().torque[1]).norm(),
            1e-9 * inside.particles().torque[1].norm());
  EXPECT_LT((inside.stress() - across.stress()).norm(), 1e-9 * inside.stress().norm());
}

TEST(PeriodicCell, TheAffineFieldEntersTheContactsRelativeVelocity)
{
  // Two spheres at rest (no fluctuation) along x in a cell stretched along x at rate e: they
  // separate at e r, and the normal dashpot pulls with gamma e r.
  const double k = 1e3, gamma = 2e-3, e = 50, r = 1.9 * kRadius;
  Particles P;
  P.add(Vec3(10 * kRadius + r, 10 * kRadius, 10 * kRadius), kRadius, kDensity);
  P.add(Vec3(10 * kRadius, 10 * kRadius, 10 * kRadius), kRadius, kDensity);
  PeriodicCell cell = PeriodicCell::box(Vec3::Constant(20 * kRadius));
  System sys(std::move(P), cell, linear_law(k, gamma), settings(1e-6));
  sys.cell().L = Vec3(e, 0, 0).asDiagonal();
  sys.evaluate_forces(true);
  const double expected = k * (2 * kRadius - r) - gamma * e * r;
  EXPECT_NEAR(sys.particles().force[0][0], expected, 1e-12 * std::abs(expected));
  EXPECT_NEAR(sys.particles().force[0].tail<2>().norm(), 0, 1e-15);
}

TEST(PeriodicCell, TheStressServoPressesALatticeToItsAnalyticSpacing)
{
  // Simple cubic lattice on linear springs: sigma_xx = k delta s / s^2 per particle (3 contacts
  // per particle in the half list, volume s^3), so at pressure p the spacing s solves
  // k (2a - s) = p s^2.
  const int n = 4;
  const double a = kRadius, k = 1e4, s0 = 2.02 * a, p = 2e5;
  Particles P = cubic_lattice(n, s0, a, 0.0, 1);
  PeriodicCell cell = PeriodicCell::box(Vec3::Constant(n * s0));
  for (int d = 0; d < 3; ++d)
    cell.control.stress_controlled(d, d) = true;
  cell.control.target_stress = p * Mat3::Identity();
  SimulationSettings st = settings(2e-6);
  st.background_damping = 2e-3;
  System sys(std::move(P), cell, linear_law(k), st);
  for (int step = 0; step < 60000; ++step)
    sys.step(false);
  const double s = sys.cell().H(0, 0) / n;
  const double s_exact = (-k + std::sqrt(k * k + 8 * a * k * p)) / (2 * p);
  const Mat3 sigma = sys.stress();
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(sigma(d, d), p, 1e-3 * p) << "direction " << d;
  EXPECT_NEAR(s, s_exact, 1e-4 * (2 * a - s_exact));
  EXPECT_LT(std::abs(sys.cell().H(0, 1)) + std::abs(sys.cell().H(1, 2)), 1e-15);
}

TEST(PeriodicCell, ARestoredStateContinuesBitIdentically)
{
  // Jittered, overlapping lattice with friction under shear and a stress-controlled z axis.
  const int n = 4;
  const double a = kRadius, s0 = 1.98 * a;
  Particles P = cubic_lattice(n, s0, a, 0.05, 2);
  const PeriodicCell cell = sheared_servo_cell(n * s0);
  const ContactParameters law = frictional_luding_law();
  System sys(std::move(P), cell, law, settings(2e-6));
  for (int step = 0; step < 300; ++step)
    sys.step(false);
  const auto path =
      std::filesystem::temp_directory_path() / ("periodic_" + std::to_string(getpid()) + ".h5");
  io::save_state(path.string(), sys.state());
  System copy(sys.particles(), cell, law, settings(2e-6));
  copy.restore(io::load_state(path.string()));
  std::filesystem::remove(path);
  for (int step = 0; step < 300; ++step)
  {
    sys.step(false);
    copy.step(false);
  }
  EXPECT_EQ(sys.cell().H, copy.cell().H);
  for (std::size_t p = 0; p < sys.particles().size(); ++p)
  {
    ASSERT_EQ(sys.particles().position[p], copy.particles().position[p]) << p;
    ASSERT_EQ(sys.particles().velocity[p], copy.particles().velocity[p]) << p;
  }
  EXPECT_GT(sys.neighbours().pairs.size(), 0u);
}
