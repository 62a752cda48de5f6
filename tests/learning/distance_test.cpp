// Preference distances against hand-computed values.
#include "rpb/learning/distance.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rpb {
namespace {

constexpr double kTolerance = 1e-12;
const Vector kP1{{0.66, 0.34}};
const Vector kP2{{0.33, 0.67}};

TEST(Distance, EuclideanManhattanAndCosineOfThePapersFirstTwoPreferences) {
  EXPECT_NEAR(distance(Distance::kEuclidean, kP1, kP2), 0.33 * std::sqrt(2.0), kTolerance);  // 0.46669
  EXPECT_NEAR(distance(Distance::kManhattan, kP1, kP2), 0.66, kTolerance);
  // 1 - (0.66*0.33 + 0.34*0.67) / (|(0.66,0.34)| |(0.33,0.67)|) = 1 - 0.4456 / 0.554490...
  EXPECT_NEAR(distance(Distance::kCosine, kP1, kP2), 0.19637891550304265, kTolerance);
}

TEST(Distance, CosineIsADistanceNotTheSimilarity) {
  EXPECT_NEAR(distance(Distance::kCosine, kP1, kP1), 0.0, kTolerance);
  EXPECT_LT(distance(Distance::kCosine, kP1, Vector{{0.65, 0.35}}), distance(Distance::kCosine, kP1, kP2));
}

TEST(Distance, HammingCountsObjectivesInDifferentBins) {
  EXPECT_EQ(distance(Distance::kHamming, kP1, Vector{{0.65, 0.35}}), 0.0);  // bins (6,3) and (6,3)
  EXPECT_EQ(distance(Distance::kHamming, kP1, Vector{{0.54, 0.46}}), 1.0);  // (6,3) vs (5,4)
  EXPECT_EQ(distance(Distance::kHamming, Vector{{0.5, 0.5}}, Vector{{0.55, 0.45}}), 0.5);  // (5,5) vs (5,4)
  EXPECT_EQ(distance(Distance::kHamming, Vector{{1.0, 0.0}}, Vector{{0.95, 0.05}}),
            0.0);  // 1.0 is in the last bin
}

TEST(Distance, EveryDistanceIsZeroForEqualPreferencesSymmetricAndMaximalAtOppositeCorners) {
  const Vector e1{{1.0, 0.0}}, e2{{0.0, 1.0}};
  for (Distance d : {Distance::kEuclidean, Distance::kHamming, Distance::kCosine, Distance::kManhattan}) {
    EXPECT_EQ(distance(d, kP1, kP1), 0.0) << distance_name(d);
    EXPECT_DOUBLE_EQ(distance(d, kP1, kP2), distance(d, kP2, kP1)) << distance_name(d);
    EXPECT_NEAR(distance(d, e1, e2), max_distance(d, 2), kTolerance) << distance_name(d);
    EXPECT_LE(distance(d, kP1, kP2), max_distance(d, 2)) << distance_name(d);
  }
}

TEST(Distance, NamesRoundTrip) {
  for (Distance d : {Distance::kEuclidean, Distance::kHamming, Distance::kCosine, Distance::kManhattan})
    EXPECT_EQ(parse_distance(distance_name(d)), d);
  EXPECT_EQ(parse_distance("chebyshev"), std::nullopt);
}

}  // namespace
}  // namespace rpb
