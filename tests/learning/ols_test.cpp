// OLS's geometry on hand-made value vectors, and OLS over SQ-L on Deep Sea Treasure.
#include "rpb/learning/ols.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "rpb/learning/offline.h"
#include "rpb/learning/pareto.h"
#include "rpb/learning/protocol.h"
#include "rpb/worlds/map_file.h"

namespace rpb {
namespace {

constexpr double kTolerance = 1e-9;

std::vector<double> first_weights(const std::vector<Vector>& corners) {
  std::vector<double> w;
  w.reserve(corners.size());
  for (const Vector& c : corners) w.push_back(c[0]);
  std::sort(w.begin(), w.end());
  return w;
}

TEST(CornerWeights, TwoCrossingLinesMeetAtTheMiddle) {
  const auto corners = corner_weights({Vector{{1.0, 0.0}}, Vector{{0.0, 1.0}}}, 2);
  const auto w = first_weights(corners);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NEAR(w[0], 0.0, kTolerance);
  EXPECT_NEAR(w[1], 0.5, kTolerance);
  EXPECT_NEAR(w[2], 1.0, kTolerance);
}

TEST(CornerWeights, ThreeVectorsGiveTheirTwoIntersections) {
  // (2,0), (0,1) and (1.5,0.5): u = w0*2 vs 1.5 w0 + 0.5 (1-w0) = w0 + 0.5 -> w0 = 0.5;
  // (1.5,0.5) vs (0,1): w0 + 0.5 = 1 - w0 -> w0 = 0.25.
  const auto w =
      first_weights(corner_weights({Vector{{2.0, 0.0}}, Vector{{0.0, 1.0}}, Vector{{1.5, 0.5}}}, 2));
  ASSERT_EQ(w.size(), 4u);
  EXPECT_NEAR(w[1], 0.25, kTolerance);
  EXPECT_NEAR(w[2], 0.5, kTolerance);
}

TEST(CornerWeights, CrossingsAreFoundWhateverTheMagnitudeOfTheValues) {
  // (-1, 1) and (-19, k) cross where -w + (1 - w) = -19 w + k (1 - w): w = (k - 1) / (k + 17).
  for (double k : {10.0, 1e4, 1e8, 1e9}) {
    const auto corners = corner_weights({Vector{{-1.0, 1.0}}, Vector{{-19.0, k}}}, 2);
    ASSERT_EQ(corners.size(), 3u) << k;
    const double crossing = (k - 1) / (k + 17);
    int found = 0;
    for (const Vector& c : corners) found += std::abs(c[0] - crossing) < 1e-12;
    EXPECT_EQ(found, 1) << k;
  }
}

TEST(CornerWeights, ThreeObjectivesUnitVectors) {
  // max(w1, w2, w3) over the simplex: vertices, edge midpoints and the centre.
  const auto corners = corner_weights({Vector{{1.0, 0, 0}}, Vector{{0, 1.0, 0}}, Vector{{0, 0, 1.0}}}, 3);
  EXPECT_EQ(corners.size(), 7u);
  bool centre = false;
  for (const Vector& c : corners)
    centre = centre || (c - Vector::Constant(3, 1.0 / 3)).cwiseAbs().maxCoeff() < 1e-9;
  EXPECT_TRUE(centre);
}

TEST(OptimisticValue, BoundsTheImprovementAtACornerWeight) {
  // Visited e1 (best 2) and e2 (best 1): at (0.5, 0.5) no vector can beat 0.5*2 + 0.5*1.
  const std::vector<Vector> visited{Vector{{1.0, 0.0}}, Vector{{0.0, 1.0}}};
  EXPECT_NEAR(optimistic_value(Vector{{0.5, 0.5}}, visited, {2.0, 1.0}), 1.5, kTolerance);
  // The priority of that corner for S = {(2,0), (0,1)} is 1.5 - max(1, 0.5) = 0.5.
  EXPECT_NEAR(optimistic_value(Vector{{0.5, 0.5}}, visited, {2.0, 1.0}) -
                  envelope({Vector{{2.0, 0.0}}, Vector{{0.0, 1.0}}}, Vector{{0.5, 0.5}}),
              0.5, kTolerance);
}

TEST(Ols, RecoversTheConvexHullOfAFiniteSetOfValueVectors) {
  // The upper hull is (0,10), (4,9), (7,7), (9,4), (10,0); (5,5), (3,8), (6,6) and (2,9.4) lie
  // below it ((2,9.4) just under the segment from (0,10) to (4,9), which passes (2,9.5)).
  const std::vector<Vector> all{Vector{{0.0, 10.0}}, Vector{{4.0, 9.0}},  Vector{{7.0, 7.0}},
                                Vector{{9.0, 4.0}},  Vector{{10.0, 0.0}}, Vector{{5.0, 5.0}},
                                Vector{{3.0, 8.0}},  Vector{{6.0, 6.0}},  Vector{{2.0, 9.4}}};
  int calls = 0;
  const auto solve = [&](const Vector& w) {
    ++calls;
    std::size_t best = 0;
    for (std::size_t i = 1; i < all.size(); ++i)
      if (w.dot(all[i]) > w.dot(all[best])) best = i;
    return std::pair<Vector, int>{all[best], static_cast<int>(best)};
  };
  const auto found = ols<int>(2, solve);
  std::vector<int> ids;
  ids.reserve(found.size());
  for (const auto& f : found) ids.push_back(f.policy);
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_LE(calls, 2 * 5 + 1);  // OLS needs at most one call per hull point and per corner
}

class OlsOverSql : public ::testing::TestWithParam<Backend> {};

TEST_P(OlsOverSql, RecoversAtLeastNineOfTheTenConvexTreasuresDiscounted) {
  RunConfig config{.world = {.name = "dst-convex", .backend = GetParam()},
                   .algorithm = Algorithm::kOls,
                   .sql = {.gamma = 0.99},
                   .preferences = {Vector{{0.5, 0.5}}},
                   .episodes_per_preference = 1,
                   .window = 1};
  const RunResult r = run_once(config, 7);
  const auto truth = exact_ccs(canonical_layout("dst-convex"), 0.99);
  int recovered = 0;
  for (const auto& t : truth) {
    bool found = false;
    for (const auto& p : r.coverage.policies)
      found = found || (p.value - t.value).cwiseAbs().maxCoeff() < 1e-6;
    recovered += found;
  }
  EXPECT_GE(recovered, 9) << backend_name(GetParam());
  ASSERT_TRUE(r.quality.has_value());
  EXPECT_GE(r.quality->cardinality, 9);
}

TEST(OlsOverSql, FindsBothEndsOfTheUndiscountedDeepSeaTreasureFront) {
  // The exact CCS of dst (gamma 1) is (-19, 124) and (-1, 1). At the corner weight (0, 1) time
  // costs nothing, and SQ-L asked there may wander before taking the 124; SQ-L asked at the
  // interior weight (0.01, 0.99) takes it in 19 steps, so OLS's set holds exactly the two ends.
  RunConfig config{.world = {.name = "dst", .backend = Backend::kGrid},
                   .algorithm = Algorithm::kOls,
                   .preferences = {Vector{{0.5, 0.5}}},
                   .episodes_per_preference = 1};
  EXPECT_EQ(config.offline.ols_weight_floor, 0.01);
  for (std::uint64_t seed : {1, 2, 3}) {
    const RunResult r = run_once(config, seed);
    std::vector<std::pair<double, double>> values;
    for (const auto& p : r.coverage.policies) values.emplace_back(p.value[0], p.value[1]);
    std::sort(values.begin(), values.end());
    EXPECT_EQ(values, (std::vector<std::pair<double, double>>{{-19, 124}, {-1, 1}})) << "seed " << seed;
  }
  EXPECT_TRUE(interior_weight(Vector{{1.0, 0.0}}, 0.01).isApprox(Vector{{0.99, 0.01}}, 1e-12));
  EXPECT_TRUE(interior_weight(Vector{{0.0, 0.0, 1.0}}, 0.1).isApprox(Vector{{0.1, 0.1, 0.8}}, 1e-12));
}

INSTANTIATE_TEST_SUITE_P(Backends, OlsOverSql, ::testing::Values(Backend::kGrid, Backend::kBullet),
                         [](const auto& info) { return std::string(backend_name(info.param)); });

}  // namespace
}  // namespace rpb
