// Luding's normal law against the landmarks of contact-model.md (quasi-static cycle).
#include "dem/normal_luding.h"

#include <gtest/gtest.h>

using namespace fe2dem::dem;

namespace
{
  // delta_max* = 1, k1 = 1, k^_2 = 2, kc = 0.4 (contact-model.md); the law takes 1/delta_max*
  constexpr double k1 = 1, k2 = 2, kc = 0.4, inv_d_star = 1;

  /// Loads to delta_max, then unloads until the force reaches the adhesive branch minimum.
  double minimum_force(double delta_max_target, double &delta_at_min)
  {
    double dmax = 0;
    for (double d = 0.001; d <= delta_max_target + 1e-12; d += 0.001)
      luding_force(k1, k2, kc, inv_d_star, d, dmax);
    double f_min = 0;
    for (double d = delta_max_target; d > 0; d -= 1e-5)
    {
      const double f = luding_force(k1, k2, kc, inv_d_star, d, dmax).f;
      if (f < f_min)
      {
        f_min = f;
        delta_at_min = d;
      }
    }
    return f_min;
  }
} // namespace

TEST(LudingNormal, VirginLoadingIsPlasticBranch)
{
  double dmax = 0;
  for (double d : {0.1, 0.3, 0.7})
  {
    const LudingForce f = luding_force(k1, k2, kc, inv_d_star, d, dmax);
    EXPECT_DOUBLE_EQ(f.f, k1 * d);
    EXPECT_FALSE(f.adhesive);
    EXPECT_DOUBLE_EQ(dmax, d);
  }
}

TEST(LudingNormal, QuasiStaticCycleLandmarksHalfDepth)
{
  double dmax = 0;
  luding_force(k1, k2, kc, inv_d_star, 0.5, dmax);
  const LudingLine line = luding_line(k1, k2, dmax, inv_d_star);
  EXPECT_DOUBLE_EQ(line.k2, 1.5);
  EXPECT_DOUBLE_EQ(line.delta0, 1.0 / 6.0);
  double delta_min = 0;
  const double f_min = minimum_force(0.5, delta_min);
  EXPECT_NEAR(delta_min, 0.1316, 1e-4);
  EXPECT_NEAR(f_min, -0.0526, 1e-4);
  // exact: delta_min = (k2 - k1) delta_max / (k2 + kc)
  EXPECT_NEAR(delta_min, 0.5 * 0.5 / 1.9, 1e-5);
}

TEST(LudingNormal, QuasiStaticCycleLandmarksFullDepth)
{
  double dmax = 0;
  luding_force(k1, k2, kc, inv_d_star, 1.0, dmax);
  const LudingLine line = luding_line(k1, k2, dmax, inv_d_star);
  EXPECT_DOUBLE_EQ(line.k2, 2.0);
  EXPECT_DOUBLE_EQ(line.delta0, 0.5);
  double delta_min = 0;
  EXPECT_NEAR(minimum_force(1.0, delta_min), -1.0 / 6.0, 1e-5);
}

TEST(LudingNormal, BeyondDeltaMaxStarLoadingIsElastic)
{
  double dmax = 0;
  luding_force(k1, k2, kc, inv_d_star, 1.0, dmax);
  const LudingForce f = luding_force(k1, k2, kc, inv_d_star, 1.3, dmax);
  EXPECT_DOUBLE_EQ(dmax, 1 / inv_d_star);
  EXPECT_DOUBLE_EQ(f.f, k2 * (1.3 - 0.5));
  EXPECT_FALSE(f.adhesive);
}

TEST(LudingNormal, AdhesiveBranchResetsHistoryIrreversibly)
{
  double dmax = 0;
  luding_force(k1, k2, kc, inv_d_star, 0.5, dmax);
  // below delta_min the force follows -kc delta and delta_max shrinks
  const LudingForce f = luding_force(k1, k2, kc, inv_d_star, 0.05, dmax);
  EXPECT_DOUBLE_EQ(f.f, -kc * 0.05);
  EXPECT_TRUE(f.adhesive);
  EXPECT_LT(dmax, 0.5);
  // the new, softer k2 line passes through (0.05, -kc 0.05): unloading further stays on the
  // branch, reloading leaves it along that line
  const LudingLine line = luding_line(k1, k2, dmax, inv_d_star);
  EXPECT_NEAR(line.k2 * (0.05 - line.delta0), -kc * 0.05, 1e-14);
  EXPECT_DOUBLE_EQ(luding_force(k1, k2, kc, inv_d_star, 0.04, dmax).f, -kc * 0.04);
  const double k2_soft = luding_line(k1, k2, dmax, inv_d_star).k2;
  const LudingForce reload = luding_force(k1, k2, kc, inv_d_star, 0.06, dmax);
  EXPECT_NEAR(reload.f, -kc * 0.04 + k2_soft * 0.02, 1e-12);
  EXPECT_FALSE(reload.adhesive);
}

// The force loop's division-free form, k2 (delta - delta_max) + k1 delta_max with 1/delta_max*
// from the curvature, against the law as GM08 writes it: delta_max* = k^_2/(k^_2 - k1) phi_f 2R,
// k2 = k1 + (k^_2 - k1) delta_max/delta_max*, f = k2 (delta - delta0), delta0 = (1 - k1/k2)
// delta_max, on a pair of unequal spheres (so a wrong curvature or inversion shows).
TEST(LudingNormal, DivisionFreeFormIsGM08sLawForUnequalSpheres)
{
  const double k1_ = 250, k2_ = 500, kc_ = 100, phi_f = 0.05, a_i = 4e-6, a_j = 6.5e-6;
  const double R = a_i * a_j / (a_i + a_j);
  const double d_star = k2_ / (k2_ - k1_) * phi_f * 2 * R;
  const double inv_d_star =
      luding_inverse_delta_max_star_per_curvature(k1_, k2_, phi_f) * (1 / a_i + 1 / a_j);
  EXPECT_NEAR(inv_d_star * d_star, 1.0, 1e-15);
  double dmax = 0;
  // virgin loading to 0.6 delta_max*, unloading to 0.3, beyond delta_max* and back
  for (double s : {0.2, 0.6, 0.45, 0.3, 0.5, 0.7, 1.4, 1.2})
  {
    const double delta = s * d_star;
    const double before = dmax;
    const LudingForce f = luding_force(k1_, k2_, kc_, inv_d_star, delta, dmax);
    const double dmax_gm08 = delta > before ? std::min(delta, d_star) : before;
    EXPECT_NEAR(dmax, dmax_gm08, 1e-15 * d_star) << "delta = " << s << " delta_max*";
    const double k2_line = k1_ + (k2_ - k1_) * dmax_gm08 / d_star;
    const double delta0 = (1 - k1_ / k2_line) * dmax_gm08;
    EXPECT_FALSE(f.adhesive);
    EXPECT_NEAR(f.f, k2_line * (delta - delta0), 1e-13 * k2_ * d_star)
        << "delta = " << s << " delta_max*";
  }
  EXPECT_DOUBLE_EQ(dmax * inv_d_star, 1.0) << "held at delta_max* beyond it";
}
