// The periodic RVE material point: sample preparation in a periodic cell, increments under strain
// and mixed control, tangents, commit/rollback and save/load.
#include "dem/generate.h"
#include "dem/io/state_file.h"
#include "dem/observables.h"
#include "dem/rve/contact_stiffness.h"
#include "dem/rve/material_point.h"
#include "dem/rve/preparation.h"
#include "study_scene.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace fe2dem::dem;
using namespace fe2dem::dem::rve;
namespace paper = fe2dem::dem::protocols::paper;

namespace
{
  constexpr std::size_t kCount = 216;
  constexpr double kPeriodicSinterPressure = 1e-2 * paper::kSigma0; // p_s of the paper

  SimulationSettings study_settings(const Particles &P, const ContactParameters &law,
                                    bool track_energy = false)
  {
    SimulationSettings s = paper::settings(P, law, 0.02);
    s.track_energy = track_energy;
    return s;
  }

  /// kCount loose spheres (solid fraction 0.3) of the study in a periodic cube.
  System periodic_gas(double solid_fraction = 0.3)
  {
    PackingSpec spec = paper::loose_packing(kCount, 1);
    spec.solid_fraction = solid_fraction;
    PeriodicCell cell;
    Particles P = generate_periodic_packing(spec, cell);
    const SimulationSettings s = study_settings(P, paper::pair_law());
    return System(std::move(P), cell, paper::pair_law(), s);
  }

  PreparationSettings study_preparation()
  {
    PreparationSettings p;
    p.sintering_pressure = kPeriodicSinterPressure;
    p.relaxed_pressure = paper::kRelaxedPressure;
    p.relaxed_kc = paper::kWeakKc;
    p.ramp_time = 2e-7;
    p.until = fe2dem::dem::test::study_static();
    return p;
  }

  struct PreparedRve
  {
    RveScene scene; ///< relaxed, adhesion k^_2/5
    SystemState sintered, relaxed;
    Observables after_sintering, after_relaxation;
    bool converged = false;
  };

  /// The periodic sample, prepared once per test program and cached in the test temporary folder
  /// (under this build's stamp, like study_scene.h) for the other test processes.
  const PreparedRve &prepared_rve()
  {
    static const PreparedRve p = []
    {
      PreparedRve r;
      System system = periodic_gas();
      const std::string dir = test::sample_cache_dir("fe2dem_rve_sample");
      const auto measured = [&system](const SystemState &s)
      {
        system.restore(s);
        system.evaluate_forces(true);
        return observe(system);
      };
      if (std::filesystem::exists(dir + "relaxed.h5"))
      {
        r.sintered = io::load_state(dir + "sintered.h5");
        r.relaxed = io::load_state(dir + "relaxed.h5");
        r.converged = true; // saved only when converged
      }
      else
      {
        const PreparationOutcome o = prepare_periodic_sample(system, study_preparation());
        r.sintered = o.sintered;
        r.relaxed = o.relaxed;
        r.converged = o.sinter.converged && o.relax.converged;
        std::printf("preparation: sintering %llu steps, relaxation %llu steps\n",
                    (unsigned long long)o.sinter.steps, (unsigned long long)o.relax.steps);
        if (r.converged)
          test::cache_sample(dir, r.sintered, r.relaxed);
      }
      r.after_sintering = measured(r.sintered);
      system.set_pair_adhesion(paper::kWeakKc);
      r.after_relaxation = measured(r.relaxed);
      r.scene = RveScene::of(system);
      return r;
    }();
    return p;
  }

  MaterialPoint prepared_point()
  {
    return MaterialPoint(prepared_rve().scene, prepared_rve().relaxed);
  }

  /// Bitwise equality of everything that evolves (positions, velocities, spins, forces, cell,
  /// contact list and history).
  void expect_same_state(const SystemState &a, const SystemState &b)
  {
    ASSERT_EQ(a.particles.size(), b.particles.size());
    EXPECT_EQ(a.particles.position, b.particles.position);
    EXPECT_EQ(a.particles.velocity, b.particles.velocity);
    EXPECT_EQ(a.particles.spin, b.particles.spin);
    EXPECT_EQ(a.particles.force, b.particles.force);
    EXPECT_EQ(a.particles.torque, b.particles.torque);
    EXPECT_EQ(a.cell, b.cell);
    EXPECT_EQ(a.contact_moment, b.contact_moment);
    EXPECT_EQ(a.neighbours.pairs.i, b.neighbours.pairs.i);
    EXPECT_EQ(a.neighbours.pairs.j, b.neighbours.pairs.j);
    EXPECT_EQ(a.neighbours.pairs.image, b.neighbours.pairs.image);
    EXPECT_EQ(a.neighbours.pairs.history.touching, b.neighbours.pairs.history.touching);
    EXPECT_EQ(a.neighbours.pairs.history.delta_max, b.neighbours.pairs.history.delta_max);
    EXPECT_EQ(a.neighbours.pairs.history.xi_t, b.neighbours.pairs.history.xi_t);
    EXPECT_EQ(a.neighbours.pairs.history.xi_r, b.neighbours.pairs.history.xi_r);
    EXPECT_EQ(a.neighbours.pairs.history.xi_o, b.neighbours.pairs.history.xi_o);
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.broken_contacts, b.broken_contacts);
  }

  /// Uniaxial stress along x at the relaxed pressure (compression: a tension-positive -p_r).
  LoadSettings uniaxial_stress(std::uint64_t steps, std::uint64_t relax_steps)
  {
    return LoadSettings::uniaxial_stress(0, -paper::kRelaxedPressure, steps, relax_steps);
  }
} // namespace

TEST(RveGenerate, PeriodicPackingHasNoOverlapAcrossTheBoundary)
{
  PackingSpec spec;
  spec.count = 300;
  spec.radii = {1.0, 0.1, 2};
  spec.density = 1;
  spec.solid_fraction = 0.3;
  PeriodicCell cell;
  const Particles P = generate_periodic_packing(spec, cell);
  ASSERT_EQ(P.size(), 300u);
  EXPECT_NEAR(P.total_volume() / cell.volume(), 0.3, 1e-12);
  std::size_t near_boundary = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
  {
    const Vec3 s = cell.scaled(P.position[i]);
    EXPECT_TRUE((s.array() >= 0).all() && (s.array() < 1).all());
    near_boundary += (s.array() * cell.H(0, 0) < P.radius[i]).any() ? 1 : 0;
    // every image of every other sphere, not only the minimum one
    for (std::size_t j = 0; j < i; ++j)
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
          for (int c = -1; c <= 1; ++c)
            EXPECT_GE((P.position[i] - P.position[j] +
                       cell.shift({std::int8_t(a), std::int8_t(b), std::int8_t(c)}))
                          .norm(),
                      P.radius[i] + P.radius[j]);
  }
  EXPECT_GT(near_boundary, 0u); // spheres do cross the faces: the images were needed
}

TEST(RvePreparation, FrictionlessUnloadingKeepsTheContactsAndRestoresTheLawsFriction)
{
  System system = periodic_gas();
  PreparationSettings p = study_preparation();
  p.relaxed_sliding_friction = 0;
  const PreparationOutcome o = prepare_periodic_sample(system, p);
  ASSERT_TRUE(o.relax.converged);
  EXPECT_EQ(system.pair_contact().sliding.mu, paper::pair_law().sliding.mu);
  const Observables &with_friction = prepared_rve().after_relaxation;
  std::printf("periodic relaxed: mu 1 nu %.4f C %.3f; frictionless unloading nu %.4f C %.3f\n",
              with_friction.solid_fraction, with_friction.coordination, o.relax.last.solid_fraction,
              o.relax.last.coordination);
  EXPECT_GT(o.relax.last.coordination, with_friction.coordination + 1.0);
  EXPECT_GT(o.relax.last.solid_fraction, with_friction.solid_fraction + 0.02);
  // ... and this sample has the paper's initial slope: uniaxial stress, one increment of 2e-4
  // in compression at the study's rate, the servo given time to catch up
  MaterialPoint point(RveScene::of(system), o.relaxed);
  const double start = point.stress()(0, 0), increment = -2e-4;
  Mat3 dG = Mat3::Zero();
  dG(0, 0) = increment;
  const double C1 =
      (point.apply(dG, uniaxial_stress(400, 400))(0, 0) - start) / increment / paper::kSigma0;
  std::printf("frictionless unloading: C1/sigma0 = %.4f (paper 0.26)\n", C1);
  EXPECT_GT(C1, 0.18);
  EXPECT_LT(C1, 0.40);
}

// Prepared samples are cached under a key of their inputs and kPreparationVersion, so a change of
// the engine that moves a prepared sample by one bit (a law's round-off, the integrator, the
// generator) must bump the version, or caches made by the older engine are reused as if this one
// had made them. This test holds the version to the preparation's result: a 64-bit hash of the
// relaxed sample's positions, velocities and cell, recorded at that version.
TEST(RvePreparation, APreparedSampleChangesOnlyWithThePreparationVersion)
{
  constexpr int kRecordedVersion = 3;
  constexpr std::uint64_t kRecordedHash = 0x53bc66c8cac9a67cull;
  const SystemState &s = prepared_rve().relaxed;
  std::uint64_t hash = 1469598103934665603ull; // FNV-1a
  const auto add = [&hash](const double *values, std::size_t count)
  {
    const auto *bytes = reinterpret_cast<const unsigned char *>(values);
    for (std::size_t k = 0; k < count * sizeof(double); ++k)
      hash = (hash ^ bytes[k]) * 1099511628211ull;
  };
  for (std::size_t i = 0; i < s.particles.size(); ++i)
  {
    add(s.particles.position[i].data(), 3);
    add(s.particles.velocity[i].data(), 3);
  }
  add(s.cell.data(), 9);
  EXPECT_EQ(hash, kRecordedHash)
      << "the prepared sample changed (hash 0x" << std::hex << hash << std::dec
      << "): bump kPreparationVersion in dem/rve/preparation.h, so that caches of samples "
         "prepared by the older engine are not reused, and record the new version and hash here";
  EXPECT_EQ(kPreparationVersion, kRecordedVersion)
      << "kPreparationVersion changed: record it and the hash of its sample here";
}

TEST(RvePreparation, SinteredAndRelaxedSamplesAreStaticAtTheirPressures)
{
  const PreparedRve &p = prepared_rve();
  ASSERT_TRUE(p.converged);
  const Observables &s = p.after_sintering, &r = p.after_relaxation;
  std::printf("periodic %zu spheres: after sintering nu %.4f C %.3f (paper 0.676, 7.17); after "
              "relaxation nu %.4f C %.3f (paper 0.63, 6.09)\n",
              kCount, s.solid_fraction, s.coordination, r.solid_fraction, r.coordination);
  // the static criterion's 2 % on each normal stress; the shears are strain-controlled (L = 0),
  // and a small cell of fixed shape keeps a residual shear stress (reported, not asserted)
  for (auto [o, pressure] : {std::pair{&s, kPeriodicSinterPressure}, {&r, paper::kRelaxedPressure}})
  {
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(o->stress(i, i), pressure, 0.02 * pressure) << i;
    std::printf("  largest shear stress / pressure %.3f\n",
                std::max({std::abs(o->stress(0, 1)), std::abs(o->stress(0, 2)),
                          std::abs(o->stress(1, 2))}) /
                    pressure);
  }
  // a jammed packing: beyond random loose packing, below the densest random one, at least
  // isostatic (C = 4 for frictional spheres) also once relaxed
  EXPECT_GT(s.solid_fraction, 0.55);
  EXPECT_LT(s.solid_fraction, 0.70);
  EXPECT_GE(r.coordination, 4.0);
  // relaxation unloads: the sample expands and loses contacts
  EXPECT_LT(r.solid_fraction, s.solid_fraction);
  EXPECT_LT(r.coordination, s.coordination);
}

TEST(RveVoigt, OrderIsElevenTwentytwoThirtythreeTwentythreeThirteenTwelve)
{
  Mat3 t;
  t << 1, 6, 5, 6, 2, 4, 5, 4, 3;
  const Vector6 v = to_voigt(t, false), e = to_voigt(t, true);
  for (int I = 0; I < 6; ++I)
  {
    EXPECT_EQ(v[I], I + 1);
    EXPECT_EQ(e[I], I < 3 ? I + 1 : 2 * (I + 1)); // engineering shear strains
  }
  EXPECT_EQ(from_voigt(v, false), t);
  EXPECT_EQ(from_voigt(e, true), t);
}

TEST(RvePreparation, PrecompressionStopsAtTheSinteringPressure)
{
  System system = periodic_gas();
  PreparationSettings p = study_preparation();
  p.precompression_rate = 1e6; // [1/s]: 1.5e-5 strain per step, about the servo's cap
  const PreparationOutcome o = prepare_periodic_sample(system, p);
  ASSERT_TRUE(o.precompression.converged);
  // it stops at the first step whose mean stress reaches p_s (one step overshoots by at most
  // the stiffness times the strain of a step)
  EXPECT_GE(o.precompression.last.stress.trace() / 3, kPeriodicSinterPressure);
  EXPECT_LT(o.precompression.last.stress.trace() / 3, 1.5 * kPeriodicSinterPressure);
  EXPECT_TRUE(o.sinter.converged && o.relax.converged);
  std::printf("with precompression: %llu + %llu steps to the sintered state, nu %.4f\n",
              (unsigned long long)o.precompression.steps, (unsigned long long)o.sinter.steps,
              o.sinter.last.solid_fraction);
}

TEST(RveContactStiffness, RectangularLatticeMatchesTheAnalyticAndThePerturbedStiffness)
{
  // 3 x 3 x 3 spheres on a rectangular lattice of spacings s = (s_x, s_y, s_z) (overlaps 1, 2
  // and 3e-4 of the diameter), linear normal springs k_n and sticking sliding springs k_t. Per
  // particle one bond along each axis in V = s_x s_y s_z: C11 = k_n s_x^2 / V; a shear gamma_yz
  // moves a bond along z by gamma s_z / 2 across it (and one along y by gamma s_y / 2):
  // C44 = k_t (s_y^2 + s_z^2) / (4 V), and so on; no normal-normal coupling (C12 = 0). Each
  // sphere is a centre of symmetry, so the lattice deforms affinely: the dynamic runs (b) must
  // agree with (a) up to the geometric terms of the pre-stress: k_n overlap / (k_t s) ~ 1e-3 of
  // the shear entries.
  const double a = 1e-3, k_n = 1e6, k_t = 3e5;
  const Vec3 s = 2 * a * (Vec3::Ones() - Vec3(1e-4, 2e-4, 3e-4));
  Particles P;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      for (int z = 0; z < 3; ++z)
        P.add(s.cwiseProduct(Vec3(x, y, z)), a, 2000);
  ContactParameters law;
  law.k1 = law.k2_max = k_n;
  law.sliding = {k_t, 0, 1.0};
  SimulationSettings set;
  set.time_step = 0.02 * shortest_contact_time(P, law, {}).tc;
  const PeriodicCell cell = PeriodicCell::box(3 * s);
  System system(std::move(P), cell, law, set);
  MaterialPoint point(RveScene::of(system), system.state());

  const double V = s.prod();
  Matrix6 expected = Matrix6::Zero();
  for (int I = 0; I < 3; ++I)
  {
    const int j = (I + 1) % 3, k = (I + 2) % 3;
    expected(I, I) = k_n * s[I] * s[I] / V;
    expected(I + 3, I + 3) = k_t * (s[j] * s[j] + s[k] * s[k]) / (4 * V);
  }
  const Matrix6 affine = point.tangent(TangentMethod::contact_network);
  EXPECT_LT((affine - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.maxCoeff()) << affine;

  TangentSettings t;
  t.strain = 1e-6;
  t.steps = 100;
  t.central = true;
  const Matrix6 perturbed = point.tangent(TangentMethod::perturbation, t);
  EXPECT_LT((perturbed - expected).cwiseAbs().maxCoeff(), 1e-3 * expected.maxCoeff()) << perturbed;
}

TEST(RveMaterialPoint, AffineDeformationOfAGasGivesNoStress)
{
  // spheres at rest on a jittered lattice, three diameters apart: no pair comes near touching
  // under a few per cent of strain, and no kinetic stress; they must move with the cell
  const double a = 1e-3, spacing = 8 * a;
  Random rng(3);
  Particles P;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y)
      for (int z = 0; z < 4; ++z)
        P.add(spacing *
                  Vec3(x + 0.1 * rng.uniform(), y + 0.1 * rng.uniform(), z + 0.1 * rng.uniform()),
              a * (1 + 0.1 * rng.uniform()), 2000);
  const ContactParameters law = paper::pair_law();
  const SimulationSettings set = study_settings(P, law);
  System gas(std::move(P), PeriodicCell::box(Vec3::Constant(4 * spacing)), law, set);
  MaterialPoint point(RveScene::of(gas), gas.state());
  Mat3 dG;
  dG << 0.01, 0.02, 0, -0.01, 0, 0.005, 0.003, 0, -0.02;
  const Mat3 s = point.apply(dG, {});
  EXPECT_EQ(s, Mat3::Zero());
  const Mat3 F = Mat3::Identity() + dG;
  const double scale = gas.cell().H.norm();
  EXPECT_LT((point.system().cell().H - F * gas.cell().H).norm(), 1e-14 * scale);
  for (std::size_t i = 0; i < gas.particles().size(); ++i)
    EXPECT_LT((point.system().particles().position[i] - F * gas.particles().position[i]).norm(),
              1e-14 * scale);
  EXPECT_LT((point.strain_from_start() - dG).norm(), 1e-14);
}

TEST(RveMaterialPoint, RollbackRestoresTheCommittedStateBitwise)
{
  MaterialPoint point = prepared_point();
  const SystemState start = point.system().state();
  const InternalVariables before = point.internal_variables();
  EXPECT_EQ(before.damage, 0);
  EXPECT_EQ(before.broken_fraction, 0);
  EXPECT_EQ(before.kc, paper::kWeakKc);
  EXPECT_NEAR(before.coordination, 2 * before.contacts / kCount, 1e-12);

  Mat3 dG = Mat3::Zero();
  dG(0, 0) = -2e-3;
  dG(0, 1) = 1e-3;
  LoadSettings load;
  load.steps = 500;
  const Mat3 first = point.apply(dG, load);
  point.set_adhesion(5e6);
  point.rollback();
  expect_same_state(point.system().state(), start);
  EXPECT_EQ(point.system().pair_contact().kc, paper::kWeakKc);
  // the same increment again gives the same result, bit for bit
  EXPECT_EQ(point.apply(dG, load), first);

  point.set_adhesion(5e6);
  point.commit();
  point.apply(dG, load);
  point.rollback();
  EXPECT_EQ(point.system().pair_contact().kc, 5e6); // kept by the commit
  EXPECT_EQ(point.internal_variables().kc, 5e6);
}

TEST(RveMaterialPoint, SavedAndLoadedPointContinuesBitIdentically)
{
  MaterialPoint point = prepared_point();
  Mat3 dG = Mat3::Zero();
  dG(2, 2) = -1e-3;
  dG(1, 2) = dG(2, 1) = 4e-4;
  LoadSettings load;
  load.steps = 400;
  point.apply(dG, load);
  point.set_adhesion(2e6);
  point.commit();
  const std::string path = ::testing::TempDir() + "rve_point_" + std::to_string(::getpid()) + ".h5";
  point.save(path);
  MaterialPoint from_file = MaterialPoint::load(path);
  MaterialPoint from_bytes = MaterialPoint::from_bytes(point.to_bytes());
  std::filesystem::remove(path);

  const Mat3 expected = point.apply(dG, load);
  EXPECT_EQ(from_file.apply(dG, load), expected);
  EXPECT_EQ(from_bytes.apply(dG, load), expected);
  expect_same_state(from_file.system().state(), point.system().state());
  expect_same_state(from_bytes.system().state(), point.system().state());
  const std::vector<double> restored = from_bytes.internal_variables().values(),
                            original = point.internal_variables().values();
  for (std::size_t k = 0; k < original.size(); ++k) // NaN: energy not tracked
    EXPECT_TRUE(restored[k] == original[k] || (std::isnan(restored[k]) && std::isnan(original[k])))
        << InternalVariables::names()[k];
  EXPECT_EQ(from_file.strain_from_start(), point.strain_from_start());
}

TEST(RveMaterialPoint, CorruptOrForeignDataIsRefusedWithAClearError)
{
  const MaterialPoint point = prepared_point();
  const auto message = [](auto &&load)
  {
    try
    {
      load();
    }
    catch (const std::exception &e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::vector<char> bytes = point.to_bytes();
  bytes.resize(bytes.size() / 2);
  EXPECT_NE(message([&] { MaterialPoint::from_bytes(bytes); }).find("not an HDF5 file image"),
            std::string::npos);
  EXPECT_NE(message([] { MaterialPoint::from_bytes(std::vector<char>(4096, 'x')); })
                .find("not an HDF5 file image"),
            std::string::npos);
  // a plain state file is an HDF5 file, but not a material point
  const std::string path = ::testing::TempDir() + "rve_state_" + std::to_string(::getpid()) + ".h5";
  io::save_state(path, prepared_rve().relaxed);
  EXPECT_NE(message([&] { MaterialPoint::load(path); }).find("not a fe2dem RVE material point"),
            std::string::npos);
  std::filesystem::remove(path);
  EXPECT_NE(message([&] { MaterialPoint::load(path); }).find("cannot be opened"),
            std::string::npos);
}

// A plane-strain point measures the 11, 22 and 12 columns only (4 runs instead of 7): each
// column's run starts from the committed state, so they equal the full tangent's bit for bit.
TEST(RveTangent, ChosenColumnsEqualTheFullTangentsAndTheOthersAreZero)
{
  MaterialPoint point = prepared_point();
  TangentSettings t;
  t.steps = 100;
  const std::uint64_t start = point.system().step_count();
  const Matrix6 full = point.tangent(TangentMethod::perturbation, t);
  t.columns = {{true, true, false, false, false, true}};
  const Matrix6 plane = point.tangent(TangentMethod::perturbation, t);
  EXPECT_EQ(point.system().step_count(), start) << "the tangent leaves the point's state";
  for (int J = 0; J < 6; ++J)
    for (int I = 0; I < 6; ++I)
      if (t.columns[J])
        EXPECT_EQ(plane(I, J), full(I, J)) << I << J;
      else
        EXPECT_EQ(plane(I, J), 0.0) << I << J;
}

TEST(RveTangent, ContactNetworkBoundsThePerturbedStiffnessOfTheRelaxedSample)
{
  MaterialPoint point = prepared_point();
  const Matrix6 affine = point.tangent(TangentMethod::contact_network);
  TangentSettings t;
  t.strain = 1e-5;
  t.steps = 1000;
  const Matrix6 perturbed = point.tangent(TangentMethod::perturbation, t);
  const auto print = [](const char *name, const Matrix6 &C)
  {
    std::printf("%s tangent / sigma0:\n", name);
    for (int I = 0; I < 6; ++I)
    {
      for (int J = 0; J < 6; ++J)
        std::printf(" %9.5f", C(I, J) / paper::kSigma0);
      std::printf("\n");
    }
  };
  print("affine", affine);
  print("perturbed", perturbed);
  // Measured (216 spheres): (a)/(b) 2.7-3.0 on the normal diagonal, 3.7-4.4 on the shear one,
  // 1.3 off the diagonal: the affine network is stiffer, most of all in shear, where the
  // particles of a near-isostatic packing relax most. A factor 2 in either (tensor against
  // engineering shear, a lost symmetrisation) or a Voigt mix-up leaves these bands.
  for (int I = 0; I < 6; ++I)
  {
    const double ratio = affine(I, I) / perturbed(I, I);
    std::printf("  ratio (a)/(b) of C%d%d: %.3f\n", I + 1, I + 1, ratio);
    EXPECT_GT(ratio, I < 3 ? 2.0 : 2.5) << I;
    EXPECT_LT(ratio, I < 3 ? 4.5 : 6.0) << I;
  }
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < 3; ++J)
      if (I != J)
      {
        EXPECT_GT(affine(I, J) / perturbed(I, J), 1.0) << I << J;
        EXPECT_LT(affine(I, J) / perturbed(I, J), 2.0) << I << J;
      }
  // both symmetric to the noise of the dynamic runs
  EXPECT_LT((affine - affine.transpose()).norm(), 1e-12 * affine.norm());
  EXPECT_LT((perturbed - perturbed.transpose()).norm(), 0.05 * perturbed.norm());
}

TEST(RveMaterialPoint, ServoHoldsTheLateralStressAndTheInitialSlopeIsThePapersOrder)
{
  MaterialPoint point = prepared_point();
  TangentSettings t;
  t.strain = 1e-5;
  t.steps = 1000;
  // Young's modulus of the perturbed tangent: the same sample, computed independently
  const double E =
      1 / point.tangent(TangentMethod::perturbation, t).inverse()(0, 0) / paper::kSigma0;
  const double start = point.stress()(0, 0);
  const double increment = -2e-4;
  std::vector<double> axial;
  for (int n = 1; n <= 5; ++n)
  {
    Mat3 dG = Mat3::Zero();
    dG(0, 0) = increment;
    // 400 steps of straining (the study's strain rate), 400 with the cell held: the servo's
    // automatic gain lags by some 200 steps (at the end of the straining the lateral error is
    // 14 % of the axial stress change), the held steps let it catch up
    const Mat3 s = point.apply(dG, uniaxial_stress(400, 400));
    point.commit();
    axial.push_back(s(0, 0));
    double lateral_error = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i + j > 0)
          lateral_error =
              std::max(lateral_error, std::abs(s(i, j) - (i == j ? -paper::kRelaxedPressure : 0)));
    std::printf("strain %.1e: axial %.4e Pa, largest lateral error %.3e Pa = %.4f of |axial - "
                "start|\n",
                n * increment, s(0, 0), lateral_error, lateral_error / std::abs(s(0, 0) - start));
    // measured: at most 0.028 of the axial stress change (and 0.035 p_r)
    EXPECT_LT(lateral_error, 0.05 * std::abs(s(0, 0) - start)) << n;
  }
  const double C1 = (axial[0] - start) / increment / paper::kSigma0;
  std::printf("C1/sigma0 = %.4f (paper 0.26); secant over 1e-3: %.4f; E of the perturbed "
              "tangent %.4f\n",
              C1, (axial[4] - start) / (5 * increment) / paper::kSigma0, E);
  // The paper's 0.26 is not reached with friction during the unloading: like the walled study
  // sample (0.048, docs/validation.md) this relaxed packing is loose and near-isostatic (nu 0.56,
  // C 4.3); frictionless unloading reaches it (RvePreparation.FrictionlessUnloading...).
  // Asserted here: the order, and agreement with the tangent's modulus.
  EXPECT_GT(C1, 0.02);
  EXPECT_LT(C1, 0.6);
  EXPECT_NEAR(C1 / E, 1, 0.25);
}

TEST(RveEnergy, LedgerBalancesInAPeriodicShearRun)
{
  RveScene scene = prepared_rve().scene;
  scene.settings.track_energy = true;
  MaterialPoint point(scene, prepared_rve().relaxed);
  Mat3 dG = Mat3::Zero();
  dG(0, 1) = dG(1, 0) = 1e-3;
  LoadSettings load;
  load.steps = 2000;
  point.apply(dG, load);
  const Observables o = observe(point.system());
  std::printf("shear: work in %.4e J, stored %.4e, plastic %.4e, friction %.4e, viscous %.4e, "
              "background %.4e, residual %.4e J\n",
              o.work_in, o.stored_normal + o.stored_springs, o.plastic, o.friction, o.viscous,
              o.background, o.energy_residual);
  const InternalVariables v = point.internal_variables();
  std::printf("stored %.4e J/m3, dissipated %.4e J/m3\n", v.stored_energy, v.dissipated_energy);
  // the boundary work V sigma : L dt balances what the particles store and dissipate (measured:
  // residual 2e-6 of the work in)
  EXPECT_GT(o.work_in, 0);
  EXPECT_LT(std::abs(o.energy_residual), 1e-3 * o.work_in);
  // the densities are this ledger per volume; they come from a force evaluation of the state at
  // the step's end, whose velocities move the springs of sliding contacts (the step's own forces
  // saw the mid-step ones): measured 2e-8 of the stored energy
  const double V = point.system().volume(), stored = o.stored_normal + o.stored_springs;
  EXPECT_NEAR(v.stored_energy * V, stored, 1e-6 * stored);
  EXPECT_NEAR(v.dissipated_energy * V, o.plastic + o.friction + o.viscous + o.background,
              1e-6 * stored);
}
