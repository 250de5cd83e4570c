// Constitutive updates against closed-form values and finite differences.
#include "fem/materials/damage.h"
#include "fem/materials/elastic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace fe2dem::fem;
using dealii::SymmetricTensor;

namespace
{
  const EvaluationContext at_time_one{1.0, 1.0};

  DamageParameters damage_parameters(TangentKind tangent)
  {
    DamageParameters p;
    p.youngs_modulus = 2e9;
    p.poisson_ratio = 0.2;
    p.virgin.threshold_strain = 1e-4;
    p.virgin.peak_strain = 8e-4;
    p.virgin.softening_strain = 2e-3;
    p.tangent = tangent;
    return p;
  }

  template <int dim>
  MaterialResponse<dim> evaluate(MaterialPoint<dim> &point, const SymmetricTensor<2, dim> &de)
  {
    MaterialResponse<dim> r;
    std::string reason;
    EXPECT_TRUE(point.evaluate(at_time_one, de, r, reason));
    return r;
  }

  /// The tangent @p r of the increment @p increment against central differences of the stress.
  void expect_tangent_matches_central_differences(MaterialPoint<2> &point,
                                                  const SymmetricTensor<2, 2> &increment,
                                                  const MaterialResponse<2> &r)
  {
    const double h = 1e-9;
    for (unsigned int k = 0; k < 3; ++k)
    {
      const auto idx = SymmetricTensor<2, 2>::unrolled_to_component_indices(k);
      SymmetricTensor<2, 2> e = increment;
      e[idx] += h;
      const auto plus = evaluate(point, e);
      e[idx] -= 2 * h;
      const auto minus = evaluate(point, e);
      // d sigma / d eps_kl for a symmetric perturbation of an off-diagonal pair counts twice.
      const double factor = idx[0] == idx[1] ? 1.0 : 2.0;
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = 0; j < 2; ++j)
          EXPECT_NEAR((plus.stress[i][j] - minus.stress[i][j]) / (2 * h),
                      factor * r.tangent[i][j][idx[0]][idx[1]], 1e-5 * 2e9)
              << "component " << i << j << " / " << idx[0] << idx[1];
    }
  }
} // namespace

TEST(ElasticMaterial, UniaxialStressGivesYoungsModulusAndPoisson)
{
  const double E = 3e9, nu = 0.3;
  const auto C = isotropic_stiffness<3>(E, nu);
  SymmetricTensor<2, 3> strain; // uniaxial stress state: eps_yy = eps_zz = -nu eps_xx
  strain[0][0] = 1e-3;
  strain[1][1] = strain[2][2] = -nu * 1e-3;
  const auto stress = C * strain;
  EXPECT_NEAR(stress[0][0], E * 1e-3, 1e-9 * E * 1e-3);
  EXPECT_NEAR(stress[1][1], 0.0, 1e-9 * E * 1e-3);
  EXPECT_NEAR(stress[0][1], 0.0, 1e-9 * E * 1e-3);

  ElasticMaterial<3> material({E, nu});
  auto point = material.create_point({});
  const auto r = evaluate(*point, strain);
  EXPECT_NEAR(r.stress[0][0], E * 1e-3, 1e-9 * E * 1e-3);
}

TEST(DamageMaterial, UniaxialCurveFollowsTheExponentialLawWithItsPeakAtKp)
{
  // Uniaxial stress in 3D: eps_eq = axial strain; sigma = E eps exp(-(eps - k0) / kp) between
  // k0 and kp, sigma_p exp(-(eps - kp) / ks) beyond.
  const auto p = damage_parameters(TangentKind::consistent);
  DamageMaterial<3> material(p);
  auto uniaxial_stress = [&](double eps)
  {
    auto point = material.create_point({});
    SymmetricTensor<2, 3> strain;
    strain[0][0] = eps;
    strain[1][1] = strain[2][2] = -p.poisson_ratio * eps;
    return evaluate(*point, strain).stress[0][0];
  };
  const double k0 = 1e-4, kp = 8e-4, ks = 2e-3, E = p.youngs_modulus;
  const double peak = E * kp * std::exp(-(kp - k0) / kp);
  auto expected = [&](double eps)
  {
    const double law = eps <= k0   ? E * eps
                       : eps <= kp ? E * eps * std::exp(-(eps - k0) / kp)
                                   : peak * std::exp(-(eps - kp) / ks);
    return std::max(law, (1 - p.max_damage) * E * eps);
  };
  for (const double eps : {0.5e-4, 1e-4, 2e-4, 5e-4, 8e-4, 2e-3, 6e-3, 2e-2})
    EXPECT_NEAR(uniaxial_stress(eps), expected(eps), 1e-9 * E * eps) << "eps = " << eps;
  EXPECT_GT(uniaxial_stress(kp), uniaxial_stress(0.99 * kp));
  EXPECT_GT(uniaxial_stress(kp), uniaxial_stress(1.01 * kp));
}

TEST(DamageMaterial, CrackBandScalesOnlyThePostPeakBranch)
{
  // ks becomes ks l / h: a cell twice as large as l softens twice as fast.
  auto p = damage_parameters(TangentKind::consistent);
  p.crack_band_length = 0.02;
  DamageMaterial<3> material(p);
  auto uniaxial_stress = [&](double eps, double cell_size)
  {
    auto point = material.create_point({Point<3>(), cell_size});
    SymmetricTensor<2, 3> strain;
    strain[0][0] = eps;
    strain[1][1] = strain[2][2] = -p.poisson_ratio * eps;
    return evaluate(*point, strain).stress[0][0];
  };
  const double k0 = 1e-4, kp = 8e-4, ks = 2e-3, E = p.youngs_modulus;
  const double peak = E * kp * std::exp(-(kp - k0) / kp);
  EXPECT_NEAR(uniaxial_stress(5e-4, 0.01), uniaxial_stress(5e-4, 0.04), 1e-9 * E * 5e-4);
  for (const double h : {0.01, 0.04})
    EXPECT_NEAR(uniaxial_stress(2e-3, h), peak * std::exp(-(2e-3 - kp) / (ks * 0.02 / h)),
                1e-9 * E * 2e-3)
        << "h = " << h;
}

TEST(DamageMaterial, ConsistentTangentMatchesFiniteDifferences)
{
  DamageMaterial<2> material(damage_parameters(TangentKind::consistent));
  auto point = material.create_point({});
  for (const double scale : {1.0, 4.0}) // hardening and softening branch
  {
    SymmetricTensor<2, 2> strain;
    strain[0][0] = 3e-4 * scale;
    strain[1][1] = -0.5e-4 * scale;
    strain[0][1] = 1e-4 * scale;
    SCOPED_TRACE("scale " + std::to_string(scale));
    expect_tangent_matches_central_differences(*point, strain, evaluate(*point, strain));
  }
}

TEST(DamageMaterial, MazarsDamagesAsTheEnergyNormInTensionAndOnlyPastK0OverSqrt2NuInCompression)
{
  // Uniaxial stress in 3D. Tension: the only positive principal strain is the axial one, so
  // eps_eq = eps as with the energy norm, and both follow the same curve. Compression: the two
  // lateral strains nu |eps| are the positive ones, eps_eq = sqrt(2) nu |eps|.
  auto p = damage_parameters(TangentKind::consistent);
  auto energy_parameters = p;
  p.equivalent_strain = EquivalentStrain::mazars;
  DamageMaterial<3> mazars(p), energy(energy_parameters);
  auto uniaxial_stress = [&](const DamageMaterial<3> &material, double eps)
  {
    auto point = material.create_point({});
    SymmetricTensor<2, 3> strain;
    strain[0][0] = eps;
    strain[1][1] = strain[2][2] = -p.poisson_ratio * eps;
    return evaluate(*point, strain).stress[0][0];
  };
  const double E = p.youngs_modulus, nu = p.poisson_ratio, k0 = p.virgin.threshold_strain;
  for (const double eps : {0.5e-4, 2e-4, 8e-4, 2e-3, 6e-3})
    EXPECT_NEAR(uniaxial_stress(mazars, eps), uniaxial_stress(energy, eps), 1e-9 * E * eps)
        << "eps = " << eps;
  const double onset = k0 / (std::sqrt(2.0) * nu); // 3.5 k0 for nu = 0.2
  EXPECT_NEAR(uniaxial_stress(mazars, -0.99 * onset), -0.99 * E * onset, 1e-9 * E * onset)
      << "no damage below the onset";
  for (const double eps : {1.5 * onset, 4.0 * onset})
  {
    const double w =
        DamageMaterial<3>::softening(p.virgin, p.max_damage, std::sqrt(2.0) * nu * eps).first;
    ASSERT_GT(w, 0.05);
    EXPECT_NEAR(uniaxial_stress(mazars, -eps), -E * eps * (1 - w), 1e-9 * E * eps)
        << "eps = -" << eps;
  }
  // and the energy norm, for contrast, damages in compression as in tension
  EXPECT_NEAR(uniaxial_stress(energy, -2e-3), -uniaxial_stress(energy, 2e-3), 1e-9 * E * 2e-3);
}

TEST(DamageMaterial, MazarsConsistentTangentMatchesFiniteDifferences)
{
  // The tangent is not symmetric (the stress times the positive part of the strain); checked
  // component by component, with one and with two positive principal strains, on the
  // hardening and the softening branch, and in a healed phase over a damaging skeleton.
  auto p = damage_parameters(TangentKind::consistent);
  p.equivalent_strain = EquivalentStrain::mazars;
  DamageMaterial<2> material(p);
  auto point = material.create_point({});
  for (const double scale : {1.0, 4.0})
    for (const double lateral : {-0.5e-4, 1e-4})
    {
      SymmetricTensor<2, 2> strain;
      strain[0][0] = 3e-4 * scale;
      strain[1][1] = lateral * scale;
      strain[0][1] = 1e-4 * scale;
      SCOPED_TRACE("scale " + std::to_string(scale) + ", lateral " + std::to_string(lateral));
      const auto r = evaluate(*point, strain);
      ASSERT_GT(r.tangent[0][0][1][1] - r.tangent[1][1][0][0], 1e-3 * p.youngs_modulus)
          << "a test of the non-symmetric tangent";
      expect_tangent_matches_central_differences(*point, strain, r);
    }
  p.healing_trigger = HealingTrigger::time;
  p.healing_time = 2.0;
  p.healing_fraction = 0.7;
  p.healing_model = HealingModel::healed_phase;
  p.healed_skeleton = HealedSkeleton::damaging;
  p.healed = {2e-4, 1e-3, 2e-3};
  DamageMaterial<2> healing(p);
  auto healed = healing.create_point({});
  SymmetricTensor<2, 2> strain, far;
  strain[0][0] = 3e-4;
  far[0][0] = 4e-3;
  far[1][1] = 1e-3;
  far[0][1] = 5e-4;
  evaluate(*healed, strain);
  healed->commit({1.0, 1.0});
  ASSERT_TRUE(healed->commit({2.0, 1.0}));
  expect_tangent_matches_central_differences(*healed, far, evaluate(*healed, far));
}

TEST(DamageMaterial, UnloadsSecantAndKeepsHistoryUntilCommitOrRollback)
{
  const auto p = damage_parameters(TangentKind::consistent);
  DamageMaterial<2> material(p);
  auto point = material.create_point({});
  SymmetricTensor<2, 2> strain;
  strain[0][0] = 4e-4;
  evaluate(*point, strain);
  point->rollback();
  EXPECT_DOUBLE_EQ(point->internal_variables()[0], 0.0); // nothing committed yet
  evaluate(*point, strain);
  point->commit(at_time_one);
  const double d = point->internal_variables()[0];
  EXPECT_GT(d, 0.1);
  // Unloading to half the strain: same damage, secant stress; committed strain is the origin.
  const auto r = evaluate(*point, SymmetricTensor<2, 2>(-0.5 * strain));
  const auto C = isotropic_stiffness<2>(p.youngs_modulus, p.poisson_ratio);
  EXPECT_NEAR(r.stress[0][0], (1 - d) * (C * (0.5 * strain))[0][0], 1e-6);
}

TEST(DamageMaterial, HealingAtATimeRestoresStiffnessAndUsesHealedLaw)
{
  auto p = damage_parameters(TangentKind::secant);
  p.healing_trigger = HealingTrigger::time;
  p.healing_time = 2.0;
  p.healing_fraction = 0.75;
  p.healed.threshold_strain = 2e-4;
  p.healed.peak_strain = 1e-3;
  DamageMaterial<2> material(p);
  auto point = material.create_point({});
  SymmetricTensor<2, 2> strain;
  strain[0][0] = 4e-4;
  evaluate(*point, strain);
  point->commit({1.0, 1.0}); // before the healing time
  const double d = point->internal_variables()[0];
  evaluate(*point, SymmetricTensor<2, 2>(-strain));
  point->commit({2.0, 1.0}); // unloaded, heals now
  const auto v = point->internal_variables();
  EXPECT_NEAR(v[0], 0.25 * d, 1e-14); // damage
  EXPECT_DOUBLE_EQ(v[1], 2e-4);       // history restarts at the healed threshold
  EXPECT_DOUBLE_EQ(v[3], 1.0);        // healed
  // Reloading below the healed threshold does not damage further.
  SymmetricTensor<2, 2> small;
  small[0][0] = 1.5e-4; // eps_eq = 1.5e-4 sqrt((lambda + 2 mu)/E) < 2e-4
  evaluate(*point, small);
  point->commit({3.0, 1.0});
  EXPECT_NEAR(point->internal_variables()[0], 0.25 * d, 1e-14);
}

namespace
{
  /// Healing at t = 2 into a healed phase (eta = 0.7, healed k0, kp, ks = 2e-4, 1e-3, 2e-3).
  DamageParameters healed_phase_parameters()
  {
    auto p = damage_parameters(TangentKind::consistent);
    p.healing_trigger = HealingTrigger::time;
    p.healing_time = 2.0;
    p.healing_fraction = 0.7;
    p.healing_model = HealingModel::healed_phase;
    p.healed = {2e-4, 1e-3, 2e-3};
    return p;
  }
} // namespace

TEST(DamageMaterial, AHealedPhaseFormsStressFreeAtTheStrainOfHealing)
{
  auto p = healed_phase_parameters();
  DamageMaterial<2> material(p);
  auto point = material.create_point({});
  const auto C = isotropic_stiffness<2>(p.youngs_modulus, p.poisson_ratio);
  SymmetricTensor<2, 2> strain;
  strain[0][0] = 6e-4;
  strain[1][1] = -1e-4;
  const auto before = evaluate(*point, strain);
  point->commit({1.0, 1.0});
  const double d = point->internal_variables()[0];
  ASSERT_GT(d, 0.2);
  EXPECT_TRUE(point->commit({2.0, 1.0}));                      // heals, strained
  EXPECT_NEAR(point->internal_variables()[0], 0.3 * d, 1e-14); // the stiffness lost now
  // no stress jump (the residual-damage model would jump to (1 - 0.3 d) C : eps)
  const auto after = evaluate(*point, SymmetricTensor<2, 2>());
  EXPECT_NEAR((after.stress - before.stress).norm(), 0.0, 1e-9 * before.stress.norm());
  // a small step (the phase below its threshold) sees the stiffness 1 - (1 - eta) d
  SymmetricTensor<2, 2> small;
  small[0][0] = 1e-5;
  const auto step = evaluate(*point, small);
  EXPECT_NEAR((step.stress - before.stress - (1 - 0.3 * d) * (C * small)).norm(), 0.0,
              1e-9 * before.stress.norm());
  // unloading: the secant of both, the stiffness 1 - (1 - eta) d (the phase unloads through its
  // own zero at the strain of healing)
  const auto back = evaluate(*point, SymmetricTensor<2, 2>(-small));
  EXPECT_NEAR((back.stress - before.stress + (1 - 0.3 * d) * (C * small)).norm(), 0.0,
              1e-9 * before.stress.norm());
  // far past the phase's threshold: skeleton + softened phase, as the formula says
  SymmetricTensor<2, 2> far;
  far[0][0] = 1.5e-3;
  far[0][1] = 2e-4;
  const auto r = evaluate(*point, far);
  const SymmetricTensor<2, 2> phase_strain = far;
  const double eq = std::sqrt(phase_strain * (C * phase_strain) / p.youngs_modulus);
  const double w = DamageMaterial<2>::softening(p.healed, p.max_damage, eq).first;
  const auto expected = (1 - d) * (C * (strain + far)) + 0.7 * d * (1 - w) * (C * phase_strain);
  EXPECT_NEAR((r.stress - expected).norm(), 0.0, 1e-9 * expected.norm());
  // and its consistent tangent against central differences
  expect_tangent_matches_central_differences(*point, far, r);
}

TEST(DamageMaterial, ADamagingSkeletonLetsAHealedPointFailAgain)
{
  auto p = healed_phase_parameters();
  auto held_parameters = p;
  p.healed_skeleton = HealedSkeleton::damaging;
  DamageMaterial<2> material(p), held_material(held_parameters);
  const auto C = isotropic_stiffness<2>(p.youngs_modulus, p.poisson_ratio);
  SymmetricTensor<2, 2> strain, far;
  strain[0][0] = 3e-4;
  far[0][0] = 4e-3;
  far[0][1] = 5e-4;
  auto point = material.create_point({}), held = held_material.create_point({});
  for (auto *q : {point.get(), held.get()})
  {
    evaluate(*q, strain);
    q->commit({1.0, 1.0});
    q->commit({2.0, 1.0}); // heals at a small damage
  }
  const double d_h = held->internal_variables()[2];
  ASSERT_GT(d_h, 0.0);
  // far past healing: the skeleton on the virgin law and its history, the phase on its own
  const auto r = evaluate(*point, far);
  const SymmetricTensor<2, 2> total = strain + far;
  const double E = p.youngs_modulus;
  const double skeleton_eq = std::sqrt(total * (C * total) / E);
  const double phase_eq = std::sqrt(far * (C * far) / E);
  const double w_s = DamageMaterial<2>::softening(p.virgin, p.max_damage, skeleton_eq).first;
  const double w_p = DamageMaterial<2>::softening(p.healed, p.max_damage, phase_eq).first;
  const auto expected = (1 - w_s) * (C * total) + 0.7 * d_h * (1 - w_p) * (C * far);
  EXPECT_NEAR((r.stress - expected).norm(), 0.0, 1e-9 * expected.norm());
  expect_tangent_matches_central_differences(*point, far, r);
  // the held skeleton carries (1 - d_h) C : eps however far: many times the damaging one
  const auto h = evaluate(*held, far);
  EXPECT_GT(h.stress.norm(), 5 * r.stress.norm());
  // right after healing, unloading a little, both answer alike: the skeleton is at d_h
  SymmetricTensor<2, 2> back;
  back[0][0] = -1e-6;
  const auto a = evaluate(*point, back), b = evaluate(*held, back);
  EXPECT_NEAR((a.stress - b.stress).norm(), 0.0, 1e-12 * a.stress.norm());
}

TEST(DamageMaterial, AStrengthenedSkeletonLosesStiffnessAsTheHealedLawSinceHealingAndFailsAgain)
{
  auto p = healed_phase_parameters(); // healed (k0, kp, ks) = (2e-4, 1e-3, 2e-3)
  p.healed_skeleton = HealedSkeleton::strengthened;
  auto held_parameters = healed_phase_parameters();
  DamageMaterial<2> material(p), held_material(held_parameters);
  const auto C = isotropic_stiffness<2>(p.youngs_modulus, p.poisson_ratio);
  const double E = p.youngs_modulus;
  SymmetricTensor<2, 2> strain;
  strain[0][0] = 3e-4;
  auto point = material.create_point({}), held = held_material.create_point({});
  const auto before = evaluate(*point, strain);
  for (auto *q : {point.get(), held.get()})
  {
    evaluate(*q, strain);
    q->commit({1.0, 1.0});
    ASSERT_TRUE(q->commit({2.0, 1.0}));
  }
  const double d_h = point->internal_variables()[2];
  ASSERT_GT(d_h, 0.1);
  // the healed law's damage on the history at healing: the skeleton starts from d_h there
  const double kappa_then = std::sqrt(strain * (C * strain) / E);
  const double w_then = DamageMaterial<2>::softening(p.healed, p.max_damage, kappa_then).first;
  // no stress jump at healing
  const auto after = evaluate(*point, SymmetricTensor<2, 2>());
  EXPECT_NEAR((after.stress - before.stress).norm(), 0.0, 1e-9 * before.stress.norm());
  auto expected = [&](const SymmetricTensor<2, 2> &far)
  {
    const SymmetricTensor<2, 2> total = strain + far;
    const double skeleton_eq = std::sqrt(total * (C * total) / E);
    const double phase_eq = std::sqrt(far * (C * far) / E);
    const double w_s =
        DamageMaterial<2>::softening(p.healed, p.max_damage, std::max(kappa_then, skeleton_eq))
            .first;
    const double w_p = DamageMaterial<2>::softening(p.healed, p.max_damage, phase_eq).first;
    const double d_s = 1 - (1 - d_h) * (1 - w_s) / (1 - w_then);
    return std::make_pair(
        SymmetricTensor<2, 2>((1 - d_s) * (C * total) + 0.7 * d_h * (1 - w_p) * (C * far)),
        d_s > d_h);
  };
  SymmetricTensor<2, 2> near, far;
  near[0][0] = -1e-4; // unloading a little: the skeleton's history does not grow, d_s = d_h
  near[0][1] = 2e-5;
  far[0][0] = 4e-3; // far past the healed peak: the skeleton fails again
  far[0][1] = 5e-4;
  for (const bool past : {false, true})
  {
    const SymmetricTensor<2, 2> &increment = past ? far : near;
    const auto [stress, failing] = expected(increment);
    EXPECT_EQ(failing, past);
    const auto r = evaluate(*point, increment);
    EXPECT_NEAR((r.stress - stress).norm(), 0.0, 1e-9 * stress.norm());
    expect_tangent_matches_central_differences(*point, increment, r);
  }
  // held, the near step answers alike; far past, the held skeleton carries many times more
  const auto n = evaluate(*held, near);
  EXPECT_NEAR((n.stress - evaluate(*point, near).stress).norm(), 0.0, 1e-9 * n.stress.norm());
  EXPECT_GT(evaluate(*held, far).stress.norm(), 5 * evaluate(*point, far).stress.norm());
}

TEST(DamageMaterial, AHealingDecayStrainHealsPointsStrainedFartherLess)
{
  // Healed phase, eta = 0.7, k_eta = 1e-3: a point healed at the history kappa_0 keeps the
  // damage d (1 - 0.7 exp(-kappa_0 / 1e-3)) (k_eta = 0: d (1 - 0.7)), and a small step right
  // after healing sees the stiffness 1 - that damage; the residual-damage model likewise.
  for (const auto model : {HealingModel::healed_phase, HealingModel::residual_damage})
    for (const double decay : {0.0, 1e-3})
      for (const double eps : {3e-4, 2e-3})
      {
        auto p = healed_phase_parameters();
        p.healing_model = model;
        p.healing_decay_strain = decay;
        DamageMaterial<2> material(p);
        const auto C = isotropic_stiffness<2>(p.youngs_modulus, p.poisson_ratio);
        auto point = material.create_point({});
        SymmetricTensor<2, 2> strain;
        strain[0][0] = eps;
        evaluate(*point, strain);
        point->commit({1.0, 1.0});
        const double d = point->internal_variables()[0], kappa_0 = point->internal_variables()[1];
        ASSERT_TRUE(point->commit({2.0, 1.0}));
        const double healed = 0.7 * (decay > 0 ? std::exp(-kappa_0 / decay) : 1.0);
        SCOPED_TRACE("decay " + std::to_string(decay) + ", eps " + std::to_string(eps));
        EXPECT_NEAR(point->internal_variables()[0], d * (1 - healed), 1e-14);
        if (model == HealingModel::healed_phase)
        {
          SymmetricTensor<2, 2> small;
          small[0][0] = 1e-6;
          const auto step = evaluate(*point, small), at = evaluate(*point, {});
          EXPECT_NEAR((step.stress - at.stress - (1 - d * (1 - healed)) * (C * small)).norm(), 0.0,
                      1e-9 * at.stress.norm());
        }
      }
}

TEST(DamageMaterial, HealingByDamageLevelOnlyWherePassed)
{
  auto p = damage_parameters(TangentKind::secant);
  p.healing_trigger = HealingTrigger::damage_level;
  p.healing_level = 0.3;
  DamageMaterial<2> material(p);
  auto weak = material.create_point({}), strong = material.create_point({});
  SymmetricTensor<2, 2> large, moderate;
  large[0][0] = 8e-4;
  moderate[0][0] = 1.2e-4;
  evaluate(*weak, large);
  evaluate(*strong, moderate);
  weak->commit(at_time_one);
  strong->commit(at_time_one);
  EXPECT_DOUBLE_EQ(weak->internal_variables()[3], 1.0);
  EXPECT_DOUBLE_EQ(weak->internal_variables()[0], 0.0); // healing fraction 1
  EXPECT_DOUBLE_EQ(strong->internal_variables()[3], 0.0);
  EXPECT_GT(strong->internal_variables()[0], 0.0);
}

TEST(DamageMaterial, AHealingRegionHealsOnlyThePointsInsideIt)
{
  auto p = damage_parameters(TangentKind::secant);
  p.healing_trigger = HealingTrigger::time;
  p.healing_time = 1.0;
  p.healing_region = "0.4, 0; 0.6, 0.4"; // corners in any order
  DamageMaterial<2> material(p);
  auto inside = material.create_point({dealii::Point<2>(0.5, 0.2), 0.1});
  auto edge = material.create_point({dealii::Point<2>(0.6, 0.4), 0.1});
  auto outside = material.create_point({dealii::Point<2>(0.7, 0.2), 0.1});
  SymmetricTensor<2, 2> strain;
  strain[0][0] = 4e-4;
  for (auto *point : {inside.get(), edge.get(), outside.get()})
  {
    evaluate(*point, strain);
    point->commit(at_time_one);
  }
  EXPECT_DOUBLE_EQ(inside->internal_variables()[3], 1.0);
  EXPECT_DOUBLE_EQ(edge->internal_variables()[3], 1.0) << "the box includes its faces";
  EXPECT_DOUBLE_EQ(outside->internal_variables()[3], 0.0);
  EXPECT_GT(outside->internal_variables()[0], 0.0) << "still damaged";

  p.healing_region = "0.4, 0";
  try
  {
    DamageMaterial<2> one_corner(p);
    ADD_FAILURE() << "one corner was accepted";
  }
  catch (const std::runtime_error &e)
  {
    EXPECT_NE(std::string(e.what()).find("Material/Damage/Healing region: '0.4, 0' should read "
                                         "'x1, y1; x2, y2'"),
              std::string::npos)
        << e.what();
  }
}

TEST(DamageMaterial, SaveAndLoadRestoreTheCommittedState)
{
  DamageMaterial<3> material(damage_parameters(TangentKind::consistent));
  auto a = material.create_point({}), b = material.create_point({});
  SymmetricTensor<2, 3> strain;
  strain[0][0] = 5e-4;
  strain[1][2] = 1e-4;
  evaluate(*a, strain);
  a->commit(at_time_one);
  std::stringstream buffer;
  a->save(buffer);
  b->load(buffer);
  EXPECT_EQ(a->internal_variables(), b->internal_variables());
  const auto ra = evaluate(*a, strain), rb = evaluate(*b, strain);
  EXPECT_EQ(ra.stress, rb.stress);
}

TEST(DamageMaterial, RejectsInconsistentSofteningLaw)
{
  auto p = damage_parameters(TangentKind::consistent);
  p.virgin.peak_strain = 0.5e-4;
  EXPECT_THROW(DamageMaterial<2>{p}, std::runtime_error);
}
