// Initial values and the paper and tuned configurations.
#include "rpb/learning/configuration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rpb/learning/preferences.h"

namespace rpb {
namespace {

TEST(InitialValues, NamesReadBackAsTheSameValues) {
  for (const char* text : {"optimistic", "zero", "random:0,1", "random:-2.5,3", "random:bounds"}) {
    const auto init = parse_initial_values(text);
    ASSERT_TRUE(init) << text;
    EXPECT_EQ(initial_values_name(*init), text);
    EXPECT_EQ(parse_initial_values(initial_values_name(*init)), init);
  }
  EXPECT_EQ(parse_initial_values("random"), kPaperInit);
  for (const char* bad : {"", "random:", "random:1,0", "random:1,1", "random:0,inf", "random:nan,1",
                          "random:0;1", "random:0,1,2", "optimism", "Zero"})
    EXPECT_FALSE(parse_initial_values(bad)) << bad;
}

TEST(InitialValues, RandomTablesStayInTheirRangeAndKeepQEqualToWDotQv) {
  auto world = make_world({.name = "dst", .backend = Backend::kGrid});
  const Vector w{{0.3, 0.7}};
  Rng rng(5);
  const QTable t = initial_table(world->spec(), w, {.kind = InitKind::kRandom, .low = -2, .high = 3}, rng);
  double low = 1e9, high = -1e9, sum = 0;
  for (std::size_t e = 0; e < t.q.size(); ++e) {
    const double v0 = t.qv[2 * e], v1 = t.qv[2 * e + 1];
    low = std::min({low, v0, v1});
    high = std::max({high, v0, v1});
    sum += v0 + v1;
    EXPECT_DOUBLE_EQ(t.q[e], 0.3 * v0 + 0.7 * v1);
  }
  EXPECT_GE(low, -2.0);
  EXPECT_LT(high, 3.0);
  // 880 draws uniform on [-2, 3): mean 0.5, sd 5/sqrt(12); the sample mean within 4 standard errors.
  const double n = static_cast<double>(t.qv.size());
  EXPECT_NEAR(sum / n, 0.5, 4 * (5 / std::sqrt(12.0)) / std::sqrt(n));
  EXPECT_EQ(std::count(t.visited.begin(), t.visited.end(), 1), 0);
  // The same stream gives the same table; another stream another.
  Rng again(5), other(6);
  EXPECT_EQ(initial_table(world->spec(), w, {.kind = InitKind::kRandom, .low = -2, .high = 3}, again), t);
  EXPECT_NE(initial_table(world->spec(), w, {.kind = InitKind::kRandom, .low = -2, .high = 3}, other), t);
}

TEST(InitialValues, BoundsAndZeroAndOptimisticFollowTheWorldsReturnBounds) {
  auto world = make_world({.name = "dst", .backend = Backend::kGrid});
  const WorldSpec& spec = world->spec();  // returns in [-100, -1] x [0, 124]
  const Vector w{{0.5, 0.5}};
  Rng rng(1);
  const QTable bounded = initial_table(spec, w, *parse_initial_values("random:bounds"), rng);
  for (std::size_t e = 0; e < bounded.q.size(); ++e) {
    EXPECT_GE(bounded.qv[2 * e], -100.0);
    EXPECT_LT(bounded.qv[2 * e], -1.0);
    EXPECT_GE(bounded.qv[2 * e + 1], 0.0);
    EXPECT_LT(bounded.qv[2 * e + 1], 124.0);
  }
  const QTable zero = initial_table(spec, w, {.kind = InitKind::kZero}, rng);
  EXPECT_EQ(std::count(zero.q.begin(), zero.q.end(), 0.0), static_cast<long>(zero.q.size()));
  const QTable optimistic = initial_table(spec, w, {}, rng);
  EXPECT_EQ(optimistic.q.front(), 0.5 * -1 + 0.5 * 124);
  EXPECT_EQ(optimistic, initial_table(spec, w));
}

TEST(Presets, ThePaperConfigurationSetsWhatThePaperSets) {
  RunConfig c;
  apply_preset(Preset::kPaper, "sar", c);
  EXPECT_EQ(c.sql.init, kPaperInit);
  EXPECT_EQ(c.world.state, StateEncoding::kPaper);
  EXPECT_EQ(c.rpb.phi, 0.25);
  EXPECT_EQ(c.rpb.distance, Distance::kEuclidean);
  EXPECT_EQ(c.rpb.robustness, Robustness::kStability);
  apply_preset(Preset::kPaper, "dst", c);
  EXPECT_EQ(c.rpb.phi, 0.15);
  apply_preset(Preset::kTuned, "rg", c);
  EXPECT_EQ(c.sql.init.kind, InitKind::kOptimistic);
  EXPECT_EQ(c.world.state, StateEncoding::kMarkov);
  EXPECT_EQ(parse_preset("paper"), Preset::kPaper);
  EXPECT_EQ(parse_preset("tuned"), Preset::kTuned);
  EXPECT_FALSE(parse_preset("ours"));
}

}  // namespace
}  // namespace rpb
