// Coverage-set quality measures against values computed by hand.
#include "rpb/learning/pareto.h"

#include <gtest/gtest.h>

#include "rpb/worlds/map_file.h"

namespace rpb {
namespace {

const std::vector<Vector> kFront{Vector{{1.0, 3.0}}, Vector{{2.0, 2.0}}, Vector{{3.0, 1.0}}};

TEST(ExactCcs, WeightRangesAreRightWhateverTheTreasureValues) {
  // Treasure 1 one step away, treasure k two steps away: (-1, 1) and (-2, k), optimal on either
  // side of w_time = (k - 1) / k.
  for (double k : {10.0, 1e4, 1e8}) {  // 1e8: the largest value a map may hold
    const Layout l = parse_map(
        "world dst\nmap\nST\n.T\nend\nat 0 1 value=1\nat 1 1 value=" + std::to_string(k) + "\n", "m");
    const auto ccs = exact_ccs(l, 1.0);
    ASSERT_EQ(ccs.size(), 2u) << k;
    const double crossing = (k - 1) / k;
    EXPECT_EQ(ccs[0].value, (Vector{{-2.0, k}}));
    EXPECT_EQ(ccs[0].weight_from[0], 0.0);
    EXPECT_NEAR(ccs[0].weight_to[0], crossing, 1e-12) << k;
    EXPECT_EQ(ccs[1].value, (Vector{{-1.0, 1.0}}));
    EXPECT_NEAR(ccs[1].weight_from[0], crossing, 1e-12) << k;
    EXPECT_EQ(ccs[1].weight_to[0], 1.0);
  }
}

TEST(Hypervolume, StaircaseOfThreePoints) {
  // Union of [0,1]x[0,3], [0,2]x[0,2], [0,3]x[0,1]: 3 + 2 + 1.
  EXPECT_DOUBLE_EQ(hypervolume(kFront, Vector{{0.0, 0.0}}), 6.0);
  // A reference point at (1, 1) leaves only [1,2]x[1,2]: 1.
  EXPECT_DOUBLE_EQ(hypervolume(kFront, Vector{{1.0, 1.0}}), 1.0);
  // A dominated point adds nothing.
  auto with_dominated = kFront;
  with_dominated.push_back(Vector{{1.5, 1.5}});
  EXPECT_DOUBLE_EQ(hypervolume(with_dominated, Vector{{0.0, 0.0}}), 6.0);
}

TEST(Hypervolume, ThreeObjectives) {
  EXPECT_DOUBLE_EQ(hypervolume({Vector{{1.0, 1.0, 1.0}}}, Vector{{0.0, 0.0, 0.0}}), 1.0);
  // Boxes of volume 2 and 2 sharing the unit cube: 3.
  EXPECT_DOUBLE_EQ(hypervolume({Vector{{2.0, 1.0, 1.0}}, Vector{{1.0, 2.0, 1.0}}}, Vector{{0.0, 0.0, 0.0}}),
                   3.0);
}

TEST(Utility, ExpectedUtilityAndMaximumUtilityLoss) {
  const std::vector<Vector> weights{Vector{{0.0, 1.0}}, Vector{{0.5, 0.5}}, Vector{{1.0, 0.0}}};
  EXPECT_DOUBLE_EQ(expected_utility(kFront, weights), (3.0 + 2.0 + 3.0) / 3.0);
  EXPECT_DOUBLE_EQ(max_utility_loss({Vector{{2.0, 2.0}}}, kFront, weights), 1.0);
  EXPECT_DOUBLE_EQ(max_utility_loss(kFront, kFront, weights), 0.0);
  EXPECT_EQ(evaluation_weights(2, 101).size(), 101u);
  EXPECT_EQ(evaluation_weights(2, 101)[50], (Vector{{0.5, 0.5}}));
}

}  // namespace
}  // namespace rpb
