// Frozen points of adaptive FE² (coupling/elastic_range): which states a point's range trusts,
// checked on a strain path through fem's damage law, whose elastic range is known in closed
// form (linear up to k0; below its largest strain kappa it unloads and reloads along the secant
// (1 - d) E): the range must answer exactly the steps that stay inside the unloading branch the
// point traversed, and hand every other one to the law.
#include "coupling/elastic_range.h"

#include "fem/materials/damage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

using namespace fe2dem;

namespace
{
  constexpr double tolerance = 1e-2;

  /// Uniaxial strain e along x.
  dealii::SymmetricTensor<2, 2> axial(const double e)
  {
    dealii::SymmetricTensor<2, 2> t;
    t[0][0] = e;
    return t;
  }

  /// Drives one damage point along @p path and a range beside it, as the RVE point does: a
  /// strain the range covers is answered by the model (and checked against the law), any other
  /// one by the law, whose converged state the range then observes. Returns which steps froze.
  std::vector<bool> frozen_steps(const fem::DamageParameters &law, const std::vector<double> &path,
                                 coupling::ElasticRange<2> &range, double &largest_error,
                                 const bool extrapolate = false)
  {
    const fem::DamageMaterial<2> material(law);
    auto point = material.create_point({});
    std::vector<bool> frozen;
    largest_error = 0;
    double committed = 0;
    for (const double e : path)
    {
      fem::MaterialResponse<2> exact;
      std::string reason;
      EXPECT_TRUE(point->evaluate({}, axial(e - committed), exact, reason));
      point->commit({});
      committed = e;
      if (range.covers(axial(e), extrapolate))
      {
        frozen.push_back(true);
        const double error = (range.predict(axial(e)) - exact.stress).norm() / exact.stress.norm();
        largest_error = std::max(largest_error, error);
      }
      else
      {
        frozen.push_back(false);
        range.observe(axial(e), exact.stress, exact.tangent, tolerance);
      }
    }
    return frozen;
  }

  fem::DamageParameters damage_law()
  {
    fem::DamageParameters law;
    law.youngs_modulus = 1;
    law.virgin = {1e-4, 1e-3, 1e-3};
    return law;
  }
} // namespace

TEST(ElasticRange, OnlyTheTraversedUnloadingBranchOfADamagedPointFreezes)
{
  // 0: start; 1-5: loading (damage from 1e-4 on); 6-8: unloading to 2e-4; 9-12: reloading.
  const std::vector<double> path = {0,    1e-4, 2e-4, 3e-4, 4e-4, 5e-4, 4e-4,
                                    3e-4, 2e-4, 3e-4, 4e-4, 5e-4, 6e-4};
  coupling::ElasticRange<2> range;
  double error = 0;
  const std::vector<bool> frozen = frozen_steps(damage_law(), path, range, error);
  // Step 6 returns into the loading states 2e-4..5e-4, which the model predicted (a smooth
  // curve) but which are not reversible: it runs the law, which unloads at twice the loading
  // tangent (the secant), and opens the unloading branch 4e-4, 3e-4, 2e-4. Steps 9 and 10
  // reload inside it; step 11 leaves it (past 4e-4) and runs the law again.
  std::vector<bool> expected(path.size(), false);
  expected[9] = expected[10] = true;
  EXPECT_EQ(frozen, expected);
  EXPECT_LT(error, 1e-12); // the unloading branch is linear: the secant is exact
}

TEST(ElasticRange, ExtrapolatedADamagedPointsUnloadingBranchAnswersOnWhileItsStressFalls)
{
  // 0-5: loading (damage from 1e-4 on); 6-8: unloading in steps of 1.5e-4 (the reversal at 6
  // missed: the branch starts, trusted; 7 and 8 predicted and unloading); 9, 10: on through
  // zero; 11: reloading.
  const std::vector<double> path = {0,    1e-4,   2e-4, 3e-4,    4e-4,    5e-4,
                                    4e-4, 2.5e-4, 1e-4, -0.5e-4, -1.5e-4, 0.5e-4};
  for (const bool extrapolate : {false, true})
  {
    coupling::ElasticRange<2> range;
    double error = 0;
    const std::vector<bool> frozen = frozen_steps(damage_law(), path, range, error, extrapolate);
    std::vector<bool> expected(path.size(), false);
    // Step 11 reloads inside the traversed branch [-1.5e-4, 4e-4]: frozen either way. With
    // extrapolation, step 9 also freezes: it lies beyond the branch's states [1e-4, 4e-4] in
    // their direction, within as far again (down to -2e-4), and its stress is smaller than at
    // 1e-4. Step 10 is within that reach too, but its stress (1.5e-4 x the secant) is larger
    // than at 1e-4: the law answers.
    expected[11] = true;
    expected[9] = extrapolate;
    EXPECT_EQ(frozen, expected) << "extrapolate " << extrapolate;
    EXPECT_LT(error, 1e-12); // the secant, through zero (the energy norm damages both ways)
  }
}

TEST(ElasticRange, ExtrapolationNeedsTwoPredictedUnloadingIncrementsAndStopsAtTheReach)
{
  dealii::SymmetricTensor<4, 2> C;
  C[0][0][0][0] = 1;
  coupling::ElasticRange<2> range;
  // a loading range, predicted: never trusted, and not unloading
  for (const double e : {0.0, 1.0, 2.0})
    range.observe(axial(e), axial(e), C, tolerance);
  EXPECT_FALSE(range.covers(axial(2.5), true));
  // its reversal predicted (elastic both ways): trusted in its box; one unloading increment
  range.observe(axial(1.5), axial(1.5), C, tolerance);
  EXPECT_TRUE(range.covers(axial(0.5), true));
  EXPECT_FALSE(range.covers(axial(-0.5), true));
  // the second: unloading branch, reaching 2 (its box [0, 2]): on down to -2 while |stress|
  // falls below 1, i.e. to -1 (no widening: the range began at zero stress)
  range.observe(axial(1), axial(1), C, tolerance);
  EXPECT_TRUE(range.covers(axial(-0.5), true));
  EXPECT_FALSE(range.covers(axial(-0.5), false));
  EXPECT_TRUE(range.covers(axial(-0.99), true));
  EXPECT_FALSE(range.covers(axial(-1.01), true)); // its stress would be larger than at 1
  EXPECT_FALSE(range.covers(axial(2.5), true));   // beyond the box the other way: not onward
  // a shear component the branch did not move along gets no reach
  dealii::SymmetricTensor<2, 2> sheared = axial(0.5);
  sheared[0][1] = 0.02;
  EXPECT_FALSE(range.covers(sheared, true));
  // an untrusted range whose increments unload: trusted only with extrapolation, after two
  coupling::ElasticRange<2> released;
  released.observe(axial(3), axial(3), C, tolerance);
  released.observe(axial(2.9), axial(2.9), C, tolerance);
  EXPECT_FALSE(released.covers(axial(2.95), true));
  released.observe(axial(2.8), axial(2.8), C, tolerance);
  EXPECT_FALSE(released.trusted());
  EXPECT_FALSE(released.covers(axial(2.85), false));
  EXPECT_TRUE(released.covers(axial(2.85), true));
  EXPECT_TRUE(released.covers(axial(2.65), true)); // within the reach 0.2 (+ widening 0.03)
  EXPECT_FALSE(released.covers(axial(2.55), true));
  // a loading increment (too small to count as a reversal) ends the count: untrusted again
  released.observe(axial(2.9), axial(2.9), C, tolerance);
  EXPECT_FALSE(released.covers(axial(2.85), true));
}

TEST(ElasticRange, AnElasticPointFreezesOnceItAnsweredAReversalAsPredicted)
{
  fem::DamageParameters law = damage_law();
  law.virgin = {1, 2, 1}; // never damages on this path
  const std::vector<double> path = {0, 1e-5, 2e-5, 3e-5, 2e-5, 1e-5, 3e-5, 4e-5, 2e-5};
  coupling::ElasticRange<2> range;
  double error = 0;
  const std::vector<bool> frozen = frozen_steps(law, path, range, error);
  // steps 1-3: monotonic, untrusted; 4: the reversal, predicted; 5-6 inside; 7 beyond 3e-5; 8
  // inside the range extended by step 7
  EXPECT_EQ(frozen,
            std::vector<bool>({false, false, false, false, false, true, true, false, true}));
  EXPECT_LT(error, 1e-12);
}

TEST(ElasticRange, AMissedStateStartsANewRangeWidenedByTheTolerance)
{
  coupling::ElasticRange<2> range;
  dealii::SymmetricTensor<4, 2> C;
  C[0][0][0][0] = 1;
  range.observe(axial(0), axial(0), C, tolerance);
  range.observe(axial(1), axial(1), C, tolerance);
  range.observe(axial(0.5), axial(0.5), C, tolerance); // a predicted reversal: trusted
  EXPECT_TRUE(range.covers(axial(0.7)));
  const double error = range.observe(axial(0.6), axial(0.58), C, tolerance); // 0.02 / 0.58 off
  EXPECT_NEAR(error, 0.02 / 0.58, 1e-12);
  EXPECT_TRUE(range.trusted()); // it missed a reversal: an unloading branch starts
  EXPECT_FALSE(range.covers(axial(0.7)));
  // the model learned the missed increment's secant, 0.8
  EXPECT_NEAR(range.predict(axial(0.65))[0][0], 0.58 + 0.8 * 0.05, 1e-12);
  // the widening: tolerance x |stress| / |C| = 1e-2 x 0.58 / 0.8
  EXPECT_TRUE(range.covers(axial(0.6 + 0.0072)));
  EXPECT_FALSE(range.covers(axial(0.6 + 0.0073)));
  range.close();
  EXPECT_FALSE(range.covers(axial(0.6)));
}

TEST(ElasticRange, SaveAndLoadRestoreTheRangeAndADamagedRecordIsRefused)
{
  coupling::ElasticRange<2> range, copy;
  double error = 0;
  const std::vector<double> path = {0, 1e-4, 2e-4, 3e-4, 4e-4, 5e-4, 4e-4, 3e-4, 2e-4};
  frozen_steps(damage_law(), path, range, error);
  std::stringstream bytes;
  range.save(bytes);
  copy.load(bytes);
  for (const double e : {1e-4, 2.5e-4, 3.5e-4, 4.5e-4})
    for (const bool extrapolate : {false, true})
    {
      EXPECT_EQ(copy.covers(axial(e), extrapolate), range.covers(axial(e), extrapolate));
      EXPECT_EQ(copy.predict(axial(e)), range.predict(axial(e)));
    }
  EXPECT_TRUE(copy.covers(axial(1e-4), true)); // the unloading count came back too
  std::string text = bytes.str();
  text[0] = 7; // not a flag
  std::istringstream damaged(text);
  EXPECT_THROW(copy.load(damaged), std::runtime_error);
  std::istringstream short_record(text.substr(0, 20));
  EXPECT_THROW(copy.load(short_record), std::runtime_error);
}
