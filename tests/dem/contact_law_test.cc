// Luding's normal law against the landmarks of contact-model.md (quasi-static cycle).
#include "dem/normal_luding.h"

#include <gtest/gtest.h>

using namespace fe2dem::dem;

namespace
{
  // delta_max* = 1, k1 = 1, k^_2 = 2, kc = 0.4 (contact-model.md)
  constexpr double k1 = 1, k2 = 2, kc = 0.4, d_star = 1;

  /// Loads to delta_max, then unloads until the force reaches the adhesive branch minimum.
  double minimum_force(double delta_max_target, double &delta_at_min)
  {
    double dmax = 0;
    for (double d = 0.001; d <= delta_max_target + 1e-12; d += 0.001)
      luding_force(k1, k2, kc, d_star, d, dmax);
    double f_min = 0;
    for (double d = delta_max_target; d > 0; d -= 1e-5)
    {
      const double f = luding_force(k1, k2, kc, d_star, d, dmax).f;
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
    const LudingForce f = luding_force(k1, k2, kc, d_star, d, dmax);
    EXPECT_DOUBLE_EQ(f.f, k1 * d);
    EXPECT_FALSE(f.adhesive);
    EXPECT_DOUBLE_EQ(dmax, d);
  }
}

TEST(LudingNormal, QuasiStaticCycleLandmarksHalfDepth)
{
  double dmax = 0;
  luding_force(k1, k2, kc, d_star, 0.5, dmax);
  const LudingLine line = luding_line(k1, k2, dmax, d_star);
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
  luding_force(k1, k2, kc, d_star, 1.0, dmax);
  const LudingLine line = luding_line(k1, k2, dmax, d_star);
  EXPECT_DOUBLE_EQ(line.k2, 2.0);
  EXPECT_DOUBLE_EQ(line.delta0, 0.5);
  double delta_min = 0;
  EXPECT_NEAR(minimum_force(1.0, delta_min), -1.0 / 6.0, 1e-5);
}

TEST(LudingNormal, BeyondDeltaMaxStarLoadingIsElastic)
{
  double dmax = 0;
  luding_force(k1, k2, kc, d_star, 1.0, dmax);
  const LudingForce f = luding_force(k1, k2, kc, d_star, 1.3, dmax);
  EXPECT_DOUBLE_EQ(dmax, d_star);
  EXPECT_DOUBLE_EQ(f.f, k2 * (1.3 - 0.5));
  EXPECT_FALSE(f.adhesive);
}

TEST(LudingNormal, AdhesiveBranchResetsHistoryIrreversibly)
{
  double dmax = 0;
  luding_force(k1, k2, kc, d_star, 0.5, dmax);
  // below delta_min the force follows -kc delta and delta_max shrinks
  const LudingForce f = luding_force(k1, k2, kc, d_star, 0.05, dmax);
  EXPECT_DOUBLE_EQ(f.f, -kc * 0.05);
  EXPECT_TRUE(f.adhesive);
  EXPECT_LT(dmax, 0.5);
  // the new, softer k2 line passes through (0.05, -kc 0.05): unloading further stays on the
  // branch, reloading leaves it along that line
  const LudingLine line = luding_line(k1, k2, dmax, d_star);
  EXPECT_NEAR(line.k2 * (0.05 - line.delta0), -kc * 0.05, 1e-14);
  EXPECT_DOUBLE_EQ(luding_force(k1, k2, kc, d_star, 0.04, dmax).f, -kc * 0.04);
  const double k2_soft = luding_line(k1, k2, dmax, d_star).k2;
  const LudingForce reload = luding_force(k1, k2, kc, d_star, 0.06, dmax);
  EXPECT_NEAR(reload.f, -kc * 0.04 + k2_soft * 0.02, 1e-12);
  EXPECT_FALSE(reload.adhesive);
}
