// Local healing: a kc per contact (compiled in only when asked for), the pairs a local event
// selects, and what healing only the damaged contacts buys.
#include "dem/protocols/healing.h"
#include "dem/protocols/uniaxial.h"
#include "scenes.h"
#include "study_scene.h"

#include <gtest/gtest.h>

using namespace fe2dem::dem;
using namespace fe2dem::dem::protocols;
using namespace fe2dem::dem::test;

namespace
{
  /// Two adhesive spheres touching on the x axis, approaching at v, with or without local
  /// adhesion.
  System adhesive_pair(double kc, bool local, double v)
  {
    ContactParameters law = luding_law(1e4, 0.5, kc, 0.05);
    law.sliding = {2e3, 0, 0.5};
    SimulationSettings s = settings(1e-6);
    s.local_adhesion = local;
    return head_on_pair(law, v, s);
  }

  /// The prepared study sample with a kc per contact (the saved state is adapted to it).
  System relaxed_local_copy()
  {
    System s = study_system(216, 0.02);
    SimulationSettings st = s.settings();
    st.local_adhesion = true;
    System local(s.particles(), s.box(), s.walls(), s.pair_contact(), st);
    local.restore(prepared_sample().relaxed, true);
    local.set_pair_adhesion(paper::kWeakKc);
    return local;
  }

  double peak_after(const UniaxialOutcome &o)
  {
    return std::abs(o.peak_stress);
  }
} // namespace

TEST(LocalAdhesion, AContactWithItsOwnKcMovesExactlyAsTheLawWithThatKc)
{
  const double kc = 3e3;
  System global = adhesive_pair(kc, false, 0.5);
  System local = adhesive_pair(0.2 * kc, true, 0.5);
  ASSERT_EQ(local.neighbours().pairs.size(), 1u);
  EXPECT_EQ(local.heal_pairs(kc, {1}), 1u);
  EXPECT_EQ(local.contact_time().tc, global.contact_time().tc);
  for (int n = 0; n < 3000; ++n)
  {
    global.step(false);
    local.step(false);
  }
  EXPECT_EQ(global.particles().position[0], local.particles().position[0]);
  EXPECT_EQ(global.particles().velocity[1], local.particles().velocity[1]);
  EXPECT_NE(global.particles().velocity[0][0], 0.25) << "the pair must have interacted";
}

TEST(LocalAdhesion, IsCompiledInOnlyWhenAskedForAndCostsNoMemoryOtherwise)
{
  const ContactParameters law = luding_law(1e4, 0.5, 2e3, 0.05);
  for (bool measure : {false, true})
  {
    EXPECT_EQ(select_pair_kernel(Effects::of(law, false), measure, false, false),
              select_pair_kernel(Effects::of(law), measure, false, false));
    EXPECT_NE(select_pair_kernel(Effects::of(law, true), measure, false, false),
              select_pair_kernel(Effects::of(law), measure, false, false));
  }
  // without the plastic law there is no adhesion to keep per contact
  EXPECT_FALSE(Effects::of(linear_law(1e4), true).local_adhesion);
  const System off = adhesive_pair(2e3, false, 0.1);
  EXPECT_TRUE(off.neighbours().pairs.history.kc.empty());
  EXPECT_TRUE(off.neighbours().pairs.history.broken.empty());
  System again = adhesive_pair(2e3, false, 0.1);
  EXPECT_THROW(again.heal_pairs(5e3, {1}), std::invalid_argument);
}

TEST(LocalAdhesion, ASeparatedPairIsMarkedBrokenUntilItHeals)
{
  // weak adhesion: the pair bounces off and separates
  System s = adhesive_pair(100, true, 0.5);
  for (int n = 0; n < 3000 && s.broken_contacts() == 0; ++n)
    s.step(false);
  ASSERT_EQ(s.broken_contacts(), 1u);
  const ContactHistory &h = s.neighbours().pairs.history;
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h.broken[0], 1);
  EXPECT_EQ(h.kc[0], 100) << "the listed pair keeps its adhesion after separating";
  HealingEvent e;
  e.where = HealingWhere::damaged;
  e.kc = 5e3;
  EXPECT_EQ(pairs_to_heal(s, e), std::vector<std::uint8_t>{1});
  s.heal_pairs(e.kc, pairs_to_heal(s, e));
  EXPECT_EQ(h.broken[0], 0);
  EXPECT_EQ(h.kc[0], 5e3);
}

TEST(LocalHealing, ARegionEventHealsExactlyThePairsWhoseMidpointLiesInTheSlab)
{
  System s = relaxed_local_copy();
  HealingEvent e;
  e.where = HealingWhere::region;
  e.region_axis = 2;
  e.region_from = 0.4;
  e.region_to = 0.6;
  e.kc = 5e6;
  HealingSchedule schedule({e});
  const DamageMonitor d(1e-3, 1e-3);
  EXPECT_TRUE(schedule.update(s, {0, 0, &d}));
  // independently: the walls bound the sample along z
  double lo = 0, hi = 0;
  for (const Wall &w : s.walls())
    if (w.axis == 2)
      (w.side > 0 ? lo : hi) = w.position;
  const PairList &pairs = s.neighbours().pairs;
  std::size_t healed = 0;
  for (std::size_t c = 0; c < pairs.size(); ++c)
  {
    const double z =
        0.5 * (s.particles().position[pairs.i[c]][2] + s.particles().position[pairs.j[c]][2]);
    const double f = (z - lo) / (hi - lo);
    const bool inside = f >= 0.4 && f <= 0.6;
    EXPECT_EQ(pairs.history.kc[c], inside ? 5e6 : paper::kWeakKc) << "pair " << c << " at " << f;
    healed += inside;
  }
  EXPECT_GT(healed, pairs.size() / 10);
  EXPECT_LT(healed, pairs.size() / 3);
  EXPECT_EQ(s.pair_contact().kc, paper::kWeakKc) << "pairs entering the lists later are not healed";
}

// A healing agent (species): an event restricted to a material heals exactly the listed pairs
// with a particle of that material, and combined with a region, those inside it too.
TEST(LocalHealing, AHealingAgentMaterialHealsOnlyThePairsItTakesPartIn)
{
  System s = relaxed_local_copy();
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    s.particles().material[i] = std::uint8_t(i % 5 == 0); // every fifth particle is the agent
  HealingEvent agent;
  agent.material = 1;
  agent.kc = 5e6;
  HealingEvent agent_in_slab = agent;
  agent_in_slab.where = HealingWhere::region;
  agent_in_slab.region_from = 0.5;
  const std::vector<std::uint8_t> in_slab = pairs_to_heal(s, agent_in_slab),
                                  everywhere = pairs_to_heal(s, agent);
  HealingSchedule schedule({agent});
  const DamageMonitor d(1e-3, 1e-3);
  EXPECT_TRUE(schedule.update(s, {0, 0, &d}));
  const PairList &pairs = s.neighbours().pairs;
  std::size_t healed = 0, slab = 0;
  for (std::size_t c = 0; c < pairs.size(); ++c)
  {
    const bool with_agent = pairs.i[c] % 5 == 0 || pairs.j[c] % 5 == 0;
    EXPECT_EQ(pairs.history.kc[c], with_agent ? 5e6 : paper::kWeakKc) << "pair " << c;
    EXPECT_EQ(everywhere[c], with_agent);
    EXPECT_LE(in_slab[c], everywhere[c]);
    healed += with_agent;
    slab += in_slab[c];
  }
  EXPECT_EQ(schedule.records().at(0).healed_pairs, healed);
  EXPECT_GT(healed, pairs.size() / 5); // some 36 % of the pairs have an agent particle
  EXPECT_LT(healed, pairs.size() / 2);
  EXPECT_GT(slab, healed / 4);
  EXPECT_LT(slab, 3 * healed / 4);
}

TEST(LocalHealing, HealingTheDamagedContactsInTensionLiesBetweenNoAndFullHealing)
{
  // Healed at |eps| = 0.004 (softening under way): to k^_2 everywhere, or only where contacts
  // broke or pull on the tensile branch.
  UniaxialConfig weak = study_loading(true, 0.008);
  UniaxialConfig full = weak, local = weak;
  full.healing = {{HealingTrigger::strain, 0.004, 5e6, 0}};
  local.healing = full.healing;
  local.healing[0].where = HealingWhere::damaged;
  System w = relaxed_local_copy(), f = relaxed_local_copy(), l = relaxed_local_copy();
  const UniaxialOutcome ow = load_uniaxially(w, weak, nullptr);
  const UniaxialOutcome of = load_uniaxially(f, full, nullptr);
  const UniaxialOutcome ol = load_uniaxially(l, local, nullptr);
  RecordProperty("peak_weak", std::to_string(peak_after(ow)));
  RecordProperty("peak_damaged", std::to_string(peak_after(ol)));
  RecordProperty("peak_all", std::to_string(peak_after(of)));
  EXPECT_GT(peak_after(ol), peak_after(ow));
  EXPECT_LE(peak_after(ol), peak_after(of));
  std::size_t healed = 0;
  for (double kc : l.neighbours().pairs.history.kc)
    healed += kc == 5e6;
  EXPECT_GT(healed, 0u);
  EXPECT_LT(healed, l.neighbours().pairs.size());
}
