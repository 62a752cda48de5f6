// Coverage-set quality measures against values computed by hand.
#include "rpb/learning/pareto.h"

#include <gtest/gtest.h>

namespace rpb {
namespace {

const std::vector<Vector> kFront{Vector{{1.0, 3.0}}, Vector{{2.0, 2.0}}, Vector{{3.0, 1.0}}};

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
  EXPECT_DOUBLE_EQ(hypervolume({Vector{{2.0, 1.0, 1.0}}, Vector{{1.0, 2.0, 1.0}}}, Vector{{0.0, 0.0, 0.0}}), 3.0);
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
