// Robustness metrics against hand-computed values, negative returns included: larger is more
// robust for every metric.
#include "rpb/learning/robustness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rpb {
namespace {

constexpr double kTolerance = 1e-9;
const RobustnessInputs kSar{.return_min = -20.0, .return_max = 0.0};

TEST(Robustness, StabilityIodAndCvOfNegativeReturns) {
  // x = G - (-20) = {10, 8, 6}: mean 8, variance 8/3, sd 1.6329931618554521.
  const std::vector<double> g{-10, -12, -14};
  EXPECT_NEAR(robustness(Robustness::kStability, g, kSar), 8.0 / 1.6329931618554521, 1e-6);
  EXPECT_NEAR(robustness(Robustness::kIod, g, kSar), -(8.0 / 3.0) / 8.0, kTolerance);
  EXPECT_NEAR(robustness(Robustness::kCv, g, kSar), -1.6329931618554521 / 8.0, kTolerance);
}

TEST(Robustness, StableBadPolicyIsNotPreferredWhenReturnsAreNegative) {
  // The paper's mu / sigma would give -21 to the good policy and -3 to the bad one.
  const RobustnessInputs in{.return_min = -100.0, .return_max = 0.0};
  const std::vector<double> good{-10, -11}, bad{-10, -20};
  for (Robustness r : {Robustness::kStability, Robustness::kIod, Robustness::kCv})
    EXPECT_GT(robustness(r, good, in), robustness(r, bad, in)) << robustness_name(r);
}

TEST(Robustness, LowerSpreadIsMoreRobustAtEqualMean) {
  const RobustnessInputs in{.return_min = -100.0, .return_max = 0.0};
  // Entropy bins are 2 wide here: the tight returns share one bin, the loose ones fill two.
  const std::vector<double> tight{-30.2, -30.8, -30.2, -30.8}, loose{-10, -51, -10, -51};
  for (Robustness r : {Robustness::kStability, Robustness::kIod, Robustness::kCv, Robustness::kEntropy})
    EXPECT_GT(robustness(r, tight, in), robustness(r, loose, in)) << robustness_name(r);
}

TEST(Robustness, HigherMeanIsMoreRobustAtEqualSpread) {
  const std::vector<double> high{-2, -4}, low{-12, -14};
  for (Robustness r : {Robustness::kStability, Robustness::kIod, Robustness::kCv})
    EXPECT_GT(robustness(r, high, kSar), robustness(r, low, kSar)) << robustness_name(r);
}

TEST(Robustness, EntropyOfTheReturnHistogram) {
  // 50 bins over [-20, 0]: width 0.4. All equal: H = 0. Two bins, half each: H = ln 2.
  EXPECT_NEAR(robustness(Robustness::kEntropy, std::vector<double>{-5, -5, -5}, kSar), 0.0, kTolerance);
  EXPECT_NEAR(robustness(Robustness::kEntropy, std::vector<double>{-5, -5, -15, -15}, kSar), -std::log(2.0),
              kTolerance);
  EXPECT_NEAR(robustness(Robustness::kEntropy, std::vector<double>{-1, -5, -9, -13}, kSar), -std::log(4.0),
              kTolerance);
}

TEST(Robustness, RegretIsTheNegatedGapToTheOptimum) {
  RobustnessInputs in = kSar;
  EXPECT_THROW(robustness(Robustness::kRegret, std::vector<double>{-3, -4}, in), std::invalid_argument);
  in.optimal_return = -2.0;
  EXPECT_NEAR(robustness(Robustness::kRegret, std::vector<double>{-3, -4}, in), -1.5, kTolerance);
}

TEST(Robustness, NamesRoundTrip) {
  for (Robustness r :
       {Robustness::kStability, Robustness::kIod, Robustness::kCv, Robustness::kEntropy, Robustness::kRegret})
    EXPECT_EQ(parse_robustness(robustness_name(r)), r);
  EXPECT_EQ(parse_robustness("sharpe"), std::nullopt);
}

}  // namespace
}  // namespace rpb
