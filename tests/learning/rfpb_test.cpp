// RFPB's fuzzy regions and its store-and-blend rule.
#include "rpb/learning/rfpb.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "rpb/learning/protocol.h"

namespace rpb {
namespace {

TEST(FuzzyRegions, FiveTriangularRegionsPartitionTheWeight) {
  const auto centres = fuzzy_centres(2, 5);
  ASSERT_EQ(centres.size(), 5u);
  std::vector<double> first;
  first.reserve(centres.size());
  for (const Vector& c : centres) first.push_back(c[0]);
  EXPECT_EQ(first, (std::vector<double>{1.0, 0.75, 0.5, 0.25, 0.0}));
  // w0 = 0.375: half way between the centres 0.5 and 0.25.
  const auto mu = fuzzy_memberships(Vector{{0.375, 0.625}}, centres, 5);
  EXPECT_EQ(mu, (std::vector<double>{0.0, 0.0, 0.5, 0.5, 0.0}));
  // w0 = 0.3: 0.8 in the region of 0.25, 0.2 in that of 0.5.
  const auto mu2 = fuzzy_memberships(Vector{{0.3, 0.7}}, centres, 5);
  EXPECT_NEAR(mu2[3], 0.8, 1e-12);
  EXPECT_NEAR(mu2[2], 0.2, 1e-12);
  EXPECT_EQ(fuzzy_centres(3, 3).size(), 6u);  // the lattice {0, 1/2, 1} on the 3-simplex
}

TEST(Rfpb, EachSignificantChangeStoresInTheDominantRegion) {
  auto world = make_world({.name = "dst", .backend = Backend::kGrid});
  auto learner = make_learner(Algorithm::kRfpb, world->spec(), LearnerConfig{});
  Rng rng(1);
  int start = world->reset(1);
  std::vector<double> recent;
  for (double w : {0.1, 0.9, 0.52, 0.12}) {  // regions of 0, 1, 0.5, 0 (again)
    learner->begin_preference(Vector{{w, 1 - w}}, recent);
    recent.clear();
    for (int e = 0; e < 20; ++e) {
      recent.push_back(learner->episode(*world, start, rng).scalarized);
      start = world->reset();
    }
  }
  const CoverageSet set = learner->finish(recent);
  std::vector<double> stored;
  for (const auto& p : set.policies) stored.push_back(p.w[0]);
  std::sort(stored.begin(), stored.end());
  ASSERT_EQ(stored.size(), 3u);  // 0.1 and 0.12 share a region: the more robust one stays
  EXPECT_EQ(stored[1], 0.52);
  EXPECT_EQ(stored[2], 0.9);
  EXPECT_TRUE(stored[0] == 0.1 || stored[0] == 0.12);
}

TEST(Rfpb, AChangeWithinARegionIsNotSignificant) {
  const RfpbConfig config;  // five regions, membership threshold 0.5
  // 0.1 and 0.12 both belong to the region centred at 0 (memberships 0.6 and 0.52).
  EXPECT_FALSE(rfpb_significant(config, Vector{{0.1, 0.9}}, Vector{{0.12, 0.88}}));
  EXPECT_TRUE(rfpb_significant(config, Vector{{0.1, 0.9}}, Vector{{0.9, 0.1}}));
  // 0.1 -> 0.14: 0.14 has membership 0.44 at 0 and 0.56 at 0.25, so it leaves the region ...
  EXPECT_TRUE(rfpb_significant(config, Vector{{0.1, 0.9}}, Vector{{0.14, 0.86}}));
  // ... unless regions overlap: with threshold 0.4 both belong to the region of 0.
  EXPECT_FALSE(rfpb_significant({.membership = 0.4}, Vector{{0.1, 0.9}}, Vector{{0.14, 0.86}}));
  // The paper's schedule has 7 significant changes of 8 (only 0.33 -> 0.28 stays near 0.25); at
  // the first, 0.66 -> 0.33, the only stored policy is 0.66's own (region 0.75), in which 0.33 has
  // no membership: nothing is handed over, so 6 can bootstrap.
  const std::vector<Vector> paper = {Vector{{0.66, 0.34}}, Vector{{0.33, 0.67}}, Vector{{0.28, 0.72}},
                                     Vector{{0.54, 0.46}}, Vector{{0.68, 0.32}}, Vector{{0.44, 0.56}},
                                     Vector{{0.88, 0.12}}, Vector{{0.65, 0.35}}, Vector{{0.48, 0.52}}};
  EXPECT_EQ(bootstrapping_changes(Algorithm::kRfpb, LearnerConfig{}, paper), 6);
}

TEST(Rfpb, BlendsStoredValueVectorsAndRescalarisesThemForTheNewPreference) {
  // A one-state world would do; DST's states are enough: only the blend's arithmetic is checked.
  auto world = make_world({.name = "dst", .backend = Backend::kGrid});
  auto learner = make_learner(Algorithm::kRfpb, world->spec(), LearnerConfig{});
  Rng rng(3);
  int start = world->reset(3);
  std::vector<double> recent;
  for (int e = 0; e < 30; ++e) {  // preference 0 (region of 0), then leave for 1 (region of 1)
    if (e == 0) learner->begin_preference(Vector{{0.0, 1.0}}, {});
    recent.push_back(learner->episode(*world, start, rng).scalarized);
    start = world->reset();
  }
  EXPECT_FALSE(
      learner->begin_preference(Vector{{1.0, 0.0}}, recent));  // nothing stored near 1 yet: keep learning
  recent.clear();
  for (int e = 0; e < 30; ++e) {
    recent.push_back(learner->episode(*world, start, rng).scalarized);
    start = world->reset();
  }
  // w = 0.86 has membership 0.44 in the region of 1 and 0.56 in that of 0.75, so it belongs only to
  // the latter: the change is significant. Of the two regions with membership, only the region of
  // 1 holds a policy once this change stores it, so the next policy is that one, re-scalarised:
  // the current policy again, so the change does not count as a bootstrap.
  EXPECT_FALSE(learner->begin_preference(Vector{{0.86, 0.14}}, recent));
  const CoverageSet set = learner->finish({});  // no returns: nothing is replaced
  const SteppingStone* near_one = nullptr;
  for (const auto& p : set.policies)
    if (p.w[0] == 1.0) near_one = &p;
  ASSERT_NE(near_one, nullptr);
  // The learner's greedy action is that of Q = w . Qv of the stored table at every state.
  const QTable& t = near_one->table;
  Rng ties(0);
  for (int s = 0; s < t.states; ++s) {
    int best = 0;
    double best_q = -1e300;
    for (int a = 0; a < t.actions; ++a) {
      const double q = 0.86 * t.vec(s, a)[0] + 0.14 * t.vec(s, a)[1];
      if (q > best_q) best_q = q, best = a;
    }
    double second = -1e300;  // only states with a strict best action are checked (no ties)
    for (int a = 0; a < t.actions; ++a)
      if (a != best) second = std::max(second, 0.86 * t.vec(s, a)[0] + 0.14 * t.vec(s, a)[1]);
    if (best_q > second) {
      EXPECT_EQ(learner->act(s, ties), best) << "state " << s;
    }
  }
}

TEST(Rfpb, RunsThroughTheProtocol) {
  RunConfig config{.world = {.name = "rg", .backend = Backend::kGrid},
                   .algorithm = Algorithm::kRfpb,
                   .preferences = {Vector{{0.66, 0.34}}, Vector{{0.33, 0.67}}, Vector{{0.66, 0.34}}},
                   .episodes_per_preference = 100,
                   .window = 20};
  const RunResult r = run_once(config, 4);
  EXPECT_EQ(r.coverage.algorithm, "rfpb");
  EXPECT_EQ(r.coverage.policies.size(), 2u);
  ASSERT_TRUE(r.quality.has_value());
  EXPECT_EQ(r.quality->true_cardinality, 1);
}

}  // namespace
}  // namespace rpb
