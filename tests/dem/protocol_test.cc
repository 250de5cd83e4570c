// The study's protocols (dem/protocols/): the static criterion, sintering, relaxation, uniaxial
// loading, healing and the damage indicators, on a 216-sphere sample of the paper's material.
#include "dem/io/state_file.h"
#include "dem/observables.h"
#include "dem/protocols/stage_order.h"
#include "study_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

using namespace fe2dem::dem;
using namespace fe2dem::dem::protocols;
using namespace fe2dem::dem::test;

namespace
{
  /// Collects (strain, axial Love-Weber stress, axial wall stress) of the rows.
  struct Rows : Recorder
  {
    std::vector<double> strain, stress, wall, kc;
    void row(const System &s, const Observables &o, const StageRow &r) override
    {
      strain.push_back(r.strain);
      stress.push_back(o.stress(2, 2));
      wall.push_back(0.5 * (wall_stress(s, s.walls()[4]) + wall_stress(s, s.walls()[5])));
      kc.push_back(r.pair_kc);
    }
    std::vector<SystemState> saved;
    void save_state(const System &s, const StageRow &) override { saved.push_back(s.state()); }
  };

  /// Linear interpolation of the rows' stress at |strain| e.
  double stress_at(const Rows &r, double e)
  {
    for (std::size_t k = 1; k < r.strain.size(); ++k)
      if (std::abs(r.strain[k]) >= e)
      {
        const double a = std::abs(r.strain[k - 1]), b = std::abs(r.strain[k]);
        const double f = b > a ? (e - a) / (b - a) : 1.0;
        return r.stress[k - 1] + f * (r.stress[k] - r.stress[k - 1]);
      }
    return r.stress.back();
  }
} // namespace

TEST(StaticCriterion, NeedsNegligibleKineticEnergyAndWallsAtTarget)
{
  System s = relaxed_copy();
  s.evaluate_forces(true);
  const StaticCriterion c = study_static();
  std::string why;
  EXPECT_TRUE(is_static(s, observe(s), c, &why)) << why;
  // a velocity that carries 10x the criterion's kinetic energy makes it not static
  const Observables o = observe(s);
  const double e = 10 * c.energy_ratio * (o.stored_normal + o.stored_springs);
  s.particles().velocity[0] = Vec3(std::sqrt(2 * e / s.particles().mass[0]), 0, 0);
  EXPECT_FALSE(is_static(s, observe(s), c, &why));
  EXPECT_NE(why.find("(K+R)/E"), std::string::npos) << why;
  // a wall target the wall does not carry makes it not static
  s.particles().velocity[0].setZero();
  s.walls()[0].programme.control = WallControl::stress;
  s.walls()[0].programme.target_stress = 2 * paper::kRelaxedPressure;
  EXPECT_FALSE(is_static(s, observe(s), c, &why));
  EXPECT_NE(why.find("wall x-"), std::string::npos) << why;
}

TEST(Sintering, ReachesThePressureStaticWithLoveWeberEqualToWallStress)
{
  const PreparedSample &p = prepared_sample(true);
  ASSERT_TRUE(p.sinter.converged);
  System s = study_system(216, 0.02);
  s.restore(p.sintered);
  s.evaluate_forces(true);
  const Observables o = observe(s);
  EXPECT_LT((o.kinetic + o.rotational) / (o.stored_normal + o.stored_springs), 1e-5);
  for (const Wall &w : s.walls())
  {
    EXPECT_NEAR(wall_stress(s, w) / kSinterPressure, 1.0, 0.02) << w.name();
    // static: the volume average equals the tractions on the box. Along z those are the axial
    // walls' normal forces (the lateral walls are nearly frictionless, mu 0.01); across, the
    // adhesive axial walls also grip the end layers (Coulomb limit mu (f_n + kc delta) with
    // kc = 20 k^_2) and carry part of the lateral load, so Love-Weber reads less than the
    // lateral walls (216 spheres: 7-9 %; with wall friction 0 both agree to 1e-4)
    const double ratio = o.stress(w.axis, w.axis) / wall_stress(s, w);
    if (w.axis == 2)
      EXPECT_NEAR(ratio, 1.0, 0.02) << w.name();
    else
    {
      EXPECT_LT(ratio, 1.0) << w.name();
      EXPECT_GT(ratio, 0.85) << w.name();
    }
  }
  // bands for 216 spheres with walls (the paper's 1728: nu 0.676, C 7.17; a small sample has a
  // larger share of loose wall layers): see docs/validation.md for the measured values
  EXPECT_GT(o.solid_fraction, 0.60);
  EXPECT_LT(o.solid_fraction, 0.70);
  EXPECT_GT(o.coordination, 5.5);
  EXPECT_LT(o.coordination, 7.5);
}

// Each stage labels the state it leaves, and a stage runs only on a state that can feed it:
// a fresh packing is sintered, a sintered one relaxed or loaded, a loading resumed only from a
// state of the same loading (axis and direction); a file from before labels is not checked.
TEST(StageOrder, StagesLabelTheirStatesAndRunOnlyOnStatesThatCanFeedThem)
{
  const PreparedSample &p = prepared_sample(true);
  EXPECT_EQ(p.sintered.protocol_stage, "sinter");
  EXPECT_EQ(p.relaxed.protocol_stage, "relax");

  protocols::UniaxialConfig compression;
  compression.axis = 2;
  protocols::UniaxialConfig resumed = compression;
  resumed.resume = true;
  protocols::UniaxialConfig tension = resumed;
  tension.tension = true;
  EXPECT_EQ(protocols::uniaxial_stage_label(compression), "uniaxial z compression");
  auto accepted = [](const std::vector<std::string> &stages, const std::string &start,
                     const protocols::UniaxialConfig &u)
  {
    try
    {
      protocols::check_stage_order(stages, start, u, "state.h5");
    }
    catch (const std::invalid_argument &)
    {
      return false;
    }
    return true;
  };
  EXPECT_TRUE(accepted({"sinter", "relax", "uniaxial"}, "none", compression));
  EXPECT_TRUE(accepted({"sinter"}, "sinter", compression)); // an unfinished sintering goes on
  EXPECT_TRUE(accepted({"uniaxial"}, "relax", compression));
  EXPECT_TRUE(accepted({"relax", "uniaxial"}, "sinter", compression));
  EXPECT_TRUE(accepted({"uniaxial"}, "uniaxial z compression", resumed));
  EXPECT_TRUE(accepted({"uniaxial"}, "unknown", compression));
  EXPECT_FALSE(accepted({"uniaxial"}, "none", compression));
  EXPECT_FALSE(accepted({"relax"}, "none", compression));
  EXPECT_FALSE(accepted({"sinter", "uniaxial", "sinter"}, "none", compression));
  EXPECT_FALSE(accepted({"uniaxial"}, "uniaxial z compression", compression));
  EXPECT_FALSE(accepted({"uniaxial"}, "relax", resumed));
  EXPECT_FALSE(accepted({"uniaxial"}, "uniaxial z compression", tension));
  EXPECT_FALSE(accepted({"relax", "relax", "sinter"}, "unknown", compression));
}

TEST(Relaxation, AdhesionKeepsTheSampleStandingAtLowPressure)
{
  const PreparedSample &p = prepared_sample(true);
  ASSERT_TRUE(p.relax.converged);
  const double nu_s = p.sinter.last.solid_fraction, nu_r = p.relax.last.solid_fraction;
  // Unloading gives back the elastic part of the overlaps (normal and tangential springs): the
  // sample expands and loses contacts, but stays a solid (the paper's 1728: nu 0.63, C 6.09;
  // measured here 0.594, 5.86; 1728 spheres 0.638, 6.21: docs/validation.md)
  EXPECT_LT(nu_r, nu_s);
  EXPECT_GT(nu_r, 0.55);
  EXPECT_GT(p.relax.last.coordination, 5.0);
  EXPECT_LT(p.relax.last.coordination, p.sinter.last.coordination);
  System s = relaxed_copy();
  s.evaluate_forces(true);
  const Observables o = observe(s);
  for (const Wall &w : s.walls())
  {
    EXPECT_NEAR(wall_stress(s, w) / paper::kRelaxedPressure, 1.0, 0.02) << w.name();
    std::printf("relaxed: wall %s %g Pa, Love-Weber %g Pa\n", w.name().c_str(), wall_stress(s, w),
                o.stress(w.axis, w.axis));
  }
  EXPECT_EQ(s.pair_contact().kc, paper::kWeakKc);
}

TEST(Relaxation, AdhesiveAxialWallsKeepTheEndLayers)
{
  // kc = 20 k^_2 on the two axial walls from the sintering on: their particles stay on them while
  // the sample unloads, where the non-adhesive lateral walls lose most of theirs (1728 spheres:
  // 116-119 -> 126-128 on the axial walls, 119-124 -> 20-27 on the lateral ones)
  const PreparedSample &p = prepared_sample();
  System s = study_system(216, 0.02);
  auto touching = [&s](const SystemState &state, std::size_t w)
  {
    s.restore(state);
    const auto &t = s.neighbours().walls[w].history.touching;
    return double(std::count(t.begin(), t.end(), true));
  };
  for (std::size_t w = 0; w < 6; ++w)
  {
    const double sintered = touching(p.sintered, w), relaxed = touching(p.relaxed, w);
    std::printf("wall %s: %g particles after sintering, %g after relaxation\n",
                s.walls()[w].name().c_str(), sintered, relaxed);
    ASSERT_GT(sintered, 0);
    if (s.walls()[w].axis == 2)
      EXPECT_GT(relaxed / sintered, 0.8) << s.walls()[w].name();
    else
      EXPECT_LT(relaxed / sintered, 0.5) << s.walls()[w].name();
  }
}

TEST(Relaxation, FrictionlessUnloadingKeepsTheContactsAndRestoresTheScenesFriction)
{
  // The study relaxes with the particles' sliding friction off (restored afterwards); the same
  // sintered sample relaxed with its friction (mu = 1) loses far more contacts (216 spheres:
  // C 5.9 against 4.3; docs/validation.md)
  const PreparedSample &p = prepared_sample();
  EXPECT_EQ(p.system->pair_contact().sliding.mu, paper::pair_law().sliding.mu);
  System s = study_system(216, 0.02);
  s.restore(p.sintered);
  RelaxationConfig rc = study_relaxation();
  rc.sliding_friction = std::numeric_limits<double>::quiet_NaN();
  const StageOutcome o = relax(s, rc);
  ASSERT_TRUE(o.converged);
  std::printf("relaxed frictionless: nu %.4f C %.3f; with mu %g: nu %.4f C %.3f\n",
              p.relax.last.solid_fraction, p.relax.last.coordination, paper::pair_law().sliding.mu,
              o.last.solid_fraction, o.last.coordination);
  EXPECT_GT(p.relax.last.coordination, o.last.coordination + 1.0);
  EXPECT_GT(p.relax.last.solid_fraction, o.last.solid_fraction + 0.03);
}

TEST(Uniaxial, WallFollowsTheCosineProgrammeAndStrainIsMeasuredBetweenTheWalls)
{
  System s = relaxed_copy();
  UniaxialConfig u = study_loading(false, 0.01);
  u.max_steps = 3000;
  const double dt = s.settings().time_step, t0 = s.time();
  double L0 = 0;
  for (const Wall &w : s.walls())
    if (w.axis == 2)
      L0 += w.side > 0 ? -w.position : w.position;
  load_uniaxially(s, u, nullptr);
  const double t = s.time() - t0;
  EXPECT_NEAR(t, 3000 * dt, 1e-9 * t);
  // eps(t) = eps_end (1 - cos(2 pi t / T)) / 2 exactly (the lower wall does not move)
  const double expected = 0.5 * u.end_strain * (1 - std::cos(2 * M_PI * t / u.period));
  EXPECT_NEAR(axial_strain(s, 2), expected, 1e-9 * expected);
  EXPECT_EQ(s.walls()[4].position, s.walls()[4].start_position);
  EXPECT_EQ(s.walls()[0].programme.control, WallControl::stress);
  EXPECT_EQ(s.walls()[0].programme.target_stress, paper::kRelaxedPressure);
  EXPECT_EQ(s.walls()[4].contact.kc, paper::kAxialWallKc);
  EXPECT_GT(L0, 0);
}

// Plane strain across x: the x walls stay where they are and carry the stress that Poisson's
// effect would have turned into lateral strain. For an elastic body with sigma_yy held, eps_xx = 0
// gives d sigma_xx / d sigma_zz = -s_xz / s_xx (compliances), which by their symmetry (s_xz =
// s_zx) is nu_xz = -d eps_zz / d eps_xx of the same sample compressed along x under uniaxial
// stress: an independent run. (The prepared sample is anisotropic: nu_zx is 0.21, nu_xz 0.07.)
TEST(Uniaxial, APlaneStrainAxisHoldsItsWallsAndTakesThePoissonStress)
{
  auto on_axis = [](const System &s, int axis, auto f)
  {
    double lo = 0, hi = 0;
    for (const Wall &w : s.walls())
      if (w.axis == axis)
        (w.side > 0 ? lo : hi) = f(w);
    return std::make_pair(lo, hi);
  };
  auto extent = [&](const System &s, int axis)
  {
    const auto [lo, hi] = on_axis(s, axis, [](const Wall &w) { return w.position; });
    return hi - lo;
  };
  auto stress = [&](const System &s, int axis) // the mean of the axis' two walls
  {
    const auto [lo, hi] = on_axis(s, axis, [&](const Wall &w) { return wall_stress(s, w); });
    return 0.5 * (lo + hi);
  };
  // uniaxial stress along x: nu_xz
  System along_x = relaxed_copy();
  UniaxialConfig u = study_loading(false, 0.003);
  u.axis = 0;
  const double Lz = extent(along_x, 2);
  ASSERT_TRUE(load_uniaxially(along_x, u, nullptr).converged);
  const double nu_xz = (extent(along_x, 2) - Lz) / Lz / u.end_strain; // expansion in compression

  // along z with the x walls held
  System held = relaxed_copy();
  held.evaluate_forces(true);
  const double sx0 = stress(held, 0), sz0 = stress(held, 2);
  const auto x_walls = on_axis(held, 0, [](const Wall &w) { return w.position; });
  u.axis = 2;
  u.plane_strain_axis = 0;
  ASSERT_TRUE(load_uniaxially(held, u, nullptr).converged);
  EXPECT_EQ(on_axis(held, 0, [](const Wall &w) { return w.position; }), x_walls);
  const double ratio = (stress(held, 0) - sx0) / (stress(held, 2) - sz0);
  std::printf("nu_xz = %.3f; plane strain across x: d sigma_xx / d sigma_zz = %.3f (wall "
              "stresses), sigma_yy %.3g Pa\n",
              nu_xz, ratio, stress(held, 1));
  EXPECT_GT(nu_xz, 0.02);
  EXPECT_NEAR(ratio, nu_xz, 0.3 * nu_xz); // measured 0.055 against 0.067
  EXPECT_NEAR(stress(held, 1), paper::kRelaxedPressure, 0.2 * paper::kRelaxedPressure);
  EXPECT_EQ(held.walls()[2].programme.control, WallControl::stress);
  EXPECT_EQ(held.walls()[0].programme.control, WallControl::fixed);
}

// A cut made by materials (the component study's notches, docs/component.md): a slab across the
// whole section given a second material whose contacts have no adhesion and no friction carries
// no tension, while the uncut sample is as strong as ever; healing everything (a protocol's
// adhesion) leaves the cut open.
TEST(Uniaxial, ASlabOfANonAdhesiveFrictionlessMaterialAcrossTheSampleCarriesNoTension)
{
  const System plain = study_system(216, 0.02);
  ContactParameters cut = paper::pair_law();
  cut.kc = 0;
  cut.sliding.mu = 0;
  ContactTable laws(2, paper::pair_law());
  laws.set(0, 1, cut);
  laws.set(1, 1, cut);
  System s(plain.particles(), plain.box(), plain.walls(), laws, plain.settings());
  s.restore(prepared_sample().relaxed, true);
  std::size_t in_slab = 0;
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    if (const double z = s.particles().position[i][2]; z > 4.5e-5 && z < 5.5e-5)
      s.particles().material[i] = 1, ++in_slab;
  EXPECT_GT(in_slab, 10u);
  s.set_pair_adhesion(paper::kWeakKc);
  EXPECT_EQ(s.pair_laws().law(0, 1).kc, 0);
  System whole = relaxed_copy();
  const UniaxialConfig u = study_loading(true, 0.01);
  const UniaxialOutcome o_cut = load_uniaxially(s, u, nullptr),
                        o_whole = load_uniaxially(whole, u, nullptr);
  std::printf("tensile peak: cut %g, whole %g Pa\n", o_cut.peak_stress, o_whole.peak_stress);
  EXPECT_LT(o_whole.peak_stress, -20 * paper::kRelaxedPressure);
  EXPECT_GT(o_cut.peak_stress, 0.02 * o_whole.peak_stress);
}

TEST(Uniaxial, CompressionAndTensionShareTheInitialStiffnessAndCompressionIsStronger)
{
  Rows rc, rt;
  System c = relaxed_copy(), t = relaxed_copy();
  const UniaxialOutcome oc = load_uniaxially(c, study_loading(false, 0.03), &rc);
  const UniaxialOutcome ot = load_uniaxially(t, study_loading(true, 0.03), &rt);
  std::printf("C1 compression %g, tension %g sigma0; peaks %g at %g, %g at %g; end of tension "
              "%g\n",
              oc.initial_stiffness / paper::kSigma0, ot.initial_stiffness / paper::kSigma0,
              oc.peak_stress / paper::kSigma0, oc.peak_strain, ot.peak_stress / paper::kSigma0,
              ot.peak_strain, rt.stress.back() / paper::kSigma0);
  ASSERT_TRUE(oc.converged);
  ASSERT_TRUE(ot.converged);
  // the same sample on the same k2 lines: C1 equal in tension and compression (paper: 0.26
  // sigma0 for every kc, within the scatter of the small sample)
  EXPECT_GT(oc.initial_stiffness / paper::kSigma0, 0.18); // measured 0.243 (1728: 0.261)
  EXPECT_LT(oc.initial_stiffness / paper::kSigma0, 0.35);
  EXPECT_NEAR(ot.initial_stiffness / oc.initial_stiffness, 1.0, 0.25);
  // signs: compression positive, tension negative; a peak inside the range, then softening
  EXPECT_GT(oc.peak_stress, 0);
  EXPECT_LT(ot.peak_stress, 0);
  EXPECT_LT(std::abs(ot.peak_strain), 0.03 - 3e-3);
  EXPECT_LT(std::abs(rt.stress.back()), 0.9 * std::abs(ot.peak_stress));
  // compressive peak about 5 times the tensile one (paper; measured 4.6, 1728 spheres: 4.9)
  EXPECT_GT(oc.peak_stress / -ot.peak_stress, 3.0);
  EXPECT_LT(oc.peak_stress / -ot.peak_stress, 8.0);
}

TEST(Healing, ChangesKcOfAllContactsAtTheStrainAndKeepsTheHistory)
{
  System s = relaxed_copy();
  UniaxialConfig u = study_loading(true, 0.004);
  u.healing = {{HealingTrigger::strain, 0.002, 5e6, 0}};
  u.save_strains = {0.002};
  Rows rows;
  const UniaxialOutcome o = load_uniaxially(s, u, &rows);
  ASSERT_EQ(o.healing.size(), 1u);
  EXPECT_GE(std::abs(o.healing[0].strain), 0.002);
  EXPECT_EQ(o.healing[0].kc_from, paper::kWeakKc);
  EXPECT_EQ(s.pair_contact().kc, 5e6);
  // the state saved at the healing strain is the weak one; healing there keeps delta_max
  ASSERT_EQ(rows.saved.size(), 1u);
  System b = relaxed_copy();
  b.restore(rows.saved[0]);
  const std::vector<double> before = b.neighbours().pairs.history.delta_max;
  b.set_pair_adhesion(5e6);
  EXPECT_EQ(b.neighbours().pairs.history.delta_max, before);
  EXPECT_EQ(b.pair_contact().kc, 5e6);
}

TEST(Healing, RampRaisesKcLinearlyInTime)
{
  System s = relaxed_copy();
  HealingSchedule h({{HealingTrigger::time, 0.0, 5e6, 1000 * s.settings().time_step}});
  const DamageMonitor d(1e-3, 1e-3);
  const double t0 = s.time();
  EXPECT_TRUE(h.update(s, {0, 0, &d}));
  EXPECT_EQ(s.pair_contact().kc, paper::kWeakKc);
  for (int n = 0; n < 500; ++n)
  {
    s.step(false);
    h.update(s, {0, s.time() - t0, &d});
  }
  EXPECT_NEAR(s.pair_contact().kc, 0.5 * (paper::kWeakKc + 5e6), 1e-6 * 5e6);
  EXPECT_TRUE(h.ramping());
  for (int n = 0; n < 600; ++n)
  {
    s.step(false);
    h.update(s, {0, s.time() - t0, &d});
  }
  EXPECT_EQ(s.pair_contact().kc, 5e6);
  EXPECT_FALSE(h.ramping());
}

TEST(Healing, BranchFromTheWeakRunsSavedStateEqualsTheUninterruptedHealedRun)
{
  // Uninterrupted: weak loading healed at |eps| = 0.003. Branched: the weak run saves its state
  // at 0.003 and goes on unhealed; a new system restores that state (through an HDF5 file) and
  // resumes the stage with the healing. Both must end bit-identically.
  UniaxialConfig weak = study_loading(true, 0.005);
  weak.save_strains = {0.003};
  UniaxialConfig healed = weak;
  healed.healing = {{HealingTrigger::strain, 0.003, 5e6, 0}};

  System a = relaxed_copy();
  load_uniaxially(a, healed, nullptr);

  System w = relaxed_copy();
  Rows rows;
  load_uniaxially(w, weak, &rows);
  ASSERT_EQ(rows.saved.size(), 1u);
  const std::string file = ::testing::TempDir() + "branch_state.h5";
  io::save_state(file, rows.saved[0]);
  System b = relaxed_copy();
  b.restore(io::load_state(file));
  UniaxialConfig resumed = healed;
  resumed.resume = true;
  load_uniaxially(b, resumed, nullptr);
  std::remove(file.c_str());

  ASSERT_EQ(a.step_count(), b.step_count());
  for (std::size_t i = 0; i < a.particles().size(); ++i)
    ASSERT_EQ(a.particles().position[i], b.particles().position[i]) << "particle " << i;
  EXPECT_EQ(a.broken_contacts(), b.broken_contacts());
}

TEST(Healing, HealedCurveConvergesOntoTheStrongSamplesEnvelope)
{
  // Compression: the strong sample (kc = k^_2 from the start of loading) is the envelope; the
  // weak sample healed to k^_2 early (|eps| = 0.004) lies below it and approaches it.
  Rows strong_rows, healed_rows, weak_rows;
  UniaxialConfig strong = study_loading(false, 0.03);
  strong.pair_kc = 5e6;
  UniaxialConfig healed = study_loading(false, 0.03);
  healed.healing = {{HealingTrigger::strain, 0.004, 5e6, 0}};
  System s = relaxed_copy(), h = relaxed_copy(), w = relaxed_copy();
  const UniaxialOutcome os = load_uniaxially(s, strong, &strong_rows);
  const UniaxialOutcome oh = load_uniaxially(h, healed, &healed_rows);
  const UniaxialOutcome ow = load_uniaxially(w, study_loading(false, 0.03), &weak_rows);
  // stronger adhesion, stronger sample; the healed one in between
  EXPECT_GT(os.peak_stress, 1.1 * ow.peak_stress);
  EXPECT_GT(oh.peak_stress, ow.peak_stress);
  EXPECT_LT(oh.peak_stress, 1.02 * os.peak_stress);
  // at the end the healed curve is much closer to the envelope than the weak one
  const double gap_weak = stress_at(strong_rows, 0.028) - stress_at(weak_rows, 0.028);
  const double gap_healed = stress_at(strong_rows, 0.028) - stress_at(healed_rows, 0.028);
  EXPECT_GT(gap_weak, 0);
  EXPECT_LT(std::abs(gap_healed), 0.5 * gap_weak);
}

TEST(DamageMonitor, StiffnessLossAndBrokenRateOnAPrescribedCurve)
{
  // sigma = 2 eps up to 0.01, then slope 0.5: after the knee the stiffness loss is 1 - 0.5/2
  DamageMonitor d(1e-3, 2e-3);
  std::uint64_t broken = 0;
  for (int k = 0; k <= 200; ++k)
  {
    const double e = 1e-4 * k;
    const double s = e <= 0.01 ? 2 * e : 0.02 + 0.5 * (e - 0.01);
    broken += e > 0.01 ? 3 : 0;
    d.update(e, s, broken, 1000);
    if (k == 90)
    {
      EXPECT_NEAR(d.initial_stiffness(), 2.0, 1e-9);
      EXPECT_NEAR(d.stiffness_loss(), 0.0, 1e-9);
      EXPECT_NEAR(d.broken_rate(), 0.0, 1e-12);
    }
  }
  EXPECT_NEAR(d.stiffness_loss(), 0.75, 1e-9);
  // 3 per 1e-4 strain per 1000 contacts = 30 per contact per unit strain
  EXPECT_NEAR(d.broken_rate(), 30.0, 1e-6);
}

TEST(DamageMonitor, StiffnessLossTriggersHealingBeforeThePeak)
{
  System s = relaxed_copy();
  UniaxialConfig u = study_loading(true, 0.01);
  u.healing = {{HealingTrigger::stiffness_loss, 0.5, 5e6, 0}};
  Rows rows;
  System ref = relaxed_copy();
  const UniaxialOutcome weak = load_uniaxially(ref, study_loading(true, 0.01), nullptr);
  const UniaxialOutcome o = load_uniaxially(s, u, &rows);
  ASSERT_EQ(o.healing.size(), 1u);
  // tangent at half of C1 comes before the weak sample's peak (tangent 0)
  EXPECT_LT(std::abs(o.healing[0].strain), std::abs(weak.peak_strain));
  EXPECT_GT(-o.peak_stress, -weak.peak_stress);
}

TEST(LostContacts, ProfileCountsTheContactsThatOpenedByPosition)
{
  System s = relaxed_copy();
  const std::vector<std::uint64_t> before = touching_pairs(s);
  ASSERT_FALSE(before.empty());
  EXPECT_EQ(lost_contact_profile(s, before, 2, 10), std::vector<std::size_t>(10, 0));
  // pull every particle of the upper half up by a radius: the contacts across the middle open
  double lo = s.walls()[4].position, hi = s.walls()[5].position, mid = 0.5 * (lo + hi);
  s.walls()[5].position += paper::kRadius;
  for (Vec3 &x : s.particles().position)
    if (x[2] > mid)
      x[2] += paper::kRadius;
  s.evaluate_forces(true);
  const std::vector<std::size_t> profile = lost_contact_profile(s, before, 2, 10);
  std::size_t total = 0;
  for (std::size_t b = 0; b < 10; ++b)
  {
    total += profile[b];
    if (b < 3 || b > 6)
    {
      EXPECT_EQ(profile[b], 0u) << "bin " << b;
    }
  }
  EXPECT_GT(total, 0u);
}

namespace
{
  /// Reference curves: tests/data/study216_<name>.csv (strain, axial stress / sigma0), made by
  /// this test with FE2DEM_WRITE_REFERENCE=<folder> (see tests/data/README.md).
  void compare_with_reference(const Rows &r, const std::string &name)
  {
    const std::string file = std::string(FE2DEM_TEST_DATA) + "/study216_" + name + ".csv";
    if (const char *dir = std::getenv("FE2DEM_WRITE_REFERENCE"))
    {
      FILE *f = std::fopen((std::string(dir) + "/study216_" + name + ".csv").c_str(), "w");
      ASSERT_TRUE(f);
      std::fprintf(f, "strain,axial_stress_over_sigma0\n");
      for (std::size_t k = 0; k < r.strain.size(); ++k)
        std::fprintf(f, "%.8g,%.8g\n", r.strain[k], r.stress[k] / paper::kSigma0);
      std::fclose(f);
      return;
    }
    Rows ref;
    FILE *f = std::fopen(file.c_str(), "r");
    ASSERT_TRUE(f) << "missing reference " << file;
    char header[128];
    ASSERT_TRUE(std::fgets(header, sizeof header, f));
    double e, s;
    while (std::fscanf(f, "%lf,%lf", &e, &s) == 2)
    {
      ref.strain.push_back(e);
      ref.stress.push_back(s * paper::kSigma0);
    }
    std::fclose(f);
    ASSERT_GT(ref.strain.size(), 10u);
    double peak_ref = 0, peak = 0, sq = 0;
    for (double v : ref.stress)
      peak_ref = std::max(peak_ref, std::abs(v));
    for (double v : r.stress)
      peak = std::max(peak, std::abs(v));
    const int n = 100;
    const double end = std::abs(ref.strain.back());
    for (int k = 0; k <= n; ++k)
    {
      const double d = stress_at(r, end * k / n) - stress_at(ref, end * k / n);
      sq += d * d;
    }
    const double rms = std::sqrt(sq / (n + 1)) / peak_ref;
    std::printf("%s: peak %g (reference %g), RMS deviation %g of the reference peak\n",
                name.c_str(), peak / paper::kSigma0, peak_ref / paper::kSigma0, rms);
    // Tolerances, measured with FE2DEM_PERTURB_DT (dt changed by 1e-9, 1e-6, 1e-3 relative:
    // RMS deviations 3e-7, 1e-5, 8e-5 of the peak, peaks within 2e-5): round-off (other
    // compilers, -march=native) stays far below 2e-3; a real change does not (a time step 2x to
    // 8x smaller moves the compression curve to 5 % by 3-8 % RMS, docs/accuracy-cost.md).
    EXPECT_NEAR(peak / peak_ref, 1.0, 2e-3) << name;
    EXPECT_LT(rms, 2e-3) << name;
  }
} // namespace

TEST(Regression, Weak216SampleMatchesTheStoredCompressionAndTensionCurves)
{
  // FE2DEM_PERTURB_DT=x runs with dt (1 + x): how far a tiny change carries (the tolerances)
  const char *perturbation = std::getenv("FE2DEM_PERTURB_DT");
  const double perturb = 1.0 + (perturbation ? std::atof(perturbation) : 0.0);
  for (bool tension : {false, true})
  {
    System s = relaxed_copy();
    s.restore(prepared_sample().relaxed); // (same state; the time step below may be perturbed)
    SimulationSettings st = s.settings();
    st.time_step *= perturb;
    System p(s.particles(), s.box(), s.walls(), s.pair_contact(), st);
    p.restore(prepared_sample().relaxed);
    Rows rows;
    load_uniaxially(p, study_loading(tension, 0.03), &rows);
    compare_with_reference(rows, tension ? "tension" : "compression");
  }
}
