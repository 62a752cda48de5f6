// Scalarized Q-learning finds, for each weight, the treasure that the published Deep Sea
// Treasure front makes optimal, within the paper's 800 episodes per preference.
#include "rpb/learning/sql.h"

#include <gtest/gtest.h>

#include <array>

namespace rpb {
namespace {

// The published front: steps to each treasure, and the values of dst and dst-convex.
constexpr std::array<double, 10> kSteps = {1, 3, 5, 7, 8, 9, 13, 14, 17, 19};
constexpr std::array<double, 10> kDst = {1, 2, 3, 5, 8, 16, 24, 50, 74, 124};
constexpr std::array<double, 10> kConvex = {0.7, 8.2, 11.5, 14.0, 15.1, 16.1, 19.6, 20.3, 22.4, 23.7};

// The treasure maximising w . (-steps, value).
int optimal_treasure(double w_time, const std::array<double, 10>& values) {
  int best = 0;
  for (int k = 1; k < 10; ++k)
    if (-w_time * kSteps[k] + (1 - w_time) * values[k] > -w_time * kSteps[best] + (1 - w_time) * values[best])
      best = k;
  return best;
}

void expect_optimal_treasures(const char* world_name, const std::array<double, 10>& values,
                              std::initializer_list<double> time_weights) {
  for (double w_time : time_weights) {
    const int best = optimal_treasure(w_time, values);
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      auto world = make_world({.name = world_name, .backend = Backend::kGrid});
      const Vector w{{w_time, 1 - w_time}};
      QTable table = initial_table(world->spec(), w);
      Rng rng(seed);
      int start = world->reset(seed);
      for (int e = 0; e < 800; ++e) {
        learn_episode(*world, start, table, w, SqlConfig{}, rng);
        start = world->reset();
      }
      const Episode greedy = greedy_episode(*world, start, table, w, rng);
      EXPECT_EQ(greedy.returns[1], values[best]) << world_name << " w_time " << w_time << " seed " << seed;
      EXPECT_EQ(greedy.steps, kSteps[best]) << world_name << " w_time " << w_time << " seed " << seed;
    }
  }
}

TEST(ScalarizedQLearning, FindsTheOptimalDeepSeaTreasureForEachWeight) {
  // 124 is optimal up to w_time = 123/141 = 0.872, the 1-step treasure beyond.
  EXPECT_EQ(optimal_treasure(0.66, kDst), 9);
  EXPECT_EQ(optimal_treasure(0.88, kDst), 0);
  expect_optimal_treasures("dst", kDst, {0.2, 0.5, 0.66, 0.8, 0.88, 0.95});
}

TEST(ScalarizedQLearning, FindsIntermediateTreasuresOfTheConvexVariant) {
  EXPECT_EQ(optimal_treasure(0.45, kConvex), 6);  // 19.6 in 13 steps
  EXPECT_EQ(optimal_treasure(0.6, kConvex), 2);   // 11.5 in 5 steps
  expect_optimal_treasures("dst-convex", kConvex, {0.2, 0.45, 0.6, 0.66, 0.8});
}

TEST(ScalarizedQLearning, UpdatesFollowTheBellmanRuleOnAHandComputedEpisode) {
  // A 2 x 2 Deep Sea Treasure: start top-left, a treasure of value 5 to its east. w = (0.5, 0.5),
  // alpha 0.3, epsilon 0. Q(start) = (east 1, west 3, north 0, south 0): the greedy move is west,
  // into the wall: rho = -0.5 and the target is -0.5 + max Q(start) = Q(west) - 0.5, so each bump
  // lowers Q(west) by 0.3 * 0.5 = 0.15. After 14 bumps Q(west) = 0.9 < 1 and the agent moves
  // east onto the treasure: terminal, rho = 0.5 * -1 + 0.5 * 5 = 2, Q(east) = 1 + 0.3 (2 - 1).
  auto world =
      make_world({.name = "dst",
                  .backend = Backend::kGrid,
                  .layout = Layout{.world = "dst",
                                   .rows = 2,
                                   .cols = 2,
                                   .solid = {0, 0, 0, 0},
                                   .start = 0,
                                   .items = {Item{.kind = ItemKind::kTreasure, .cell = 1, .value = 5}}}});
  const Vector w{{0.5, 0.5}};
  QTable table = initial_table(world->spec(), w);
  EXPECT_EQ(table.at(0, kWest), 2.0);  // optimistic: w . (-1, 5)
  const double start_values[4] = {1.0, 3.0, 0.0, 0.0};
  for (int a = 0; a < 4; ++a) table.at(0, a) = start_values[a];
  Rng rng(1);
  const int start = world->reset(1);
  const Episode ep = learn_episode(*world, start, table, w, SqlConfig{.alpha = 0.3, .epsilon = 0.0}, rng);
  EXPECT_EQ(ep.steps, 15);
  EXPECT_EQ(ep.returns, (Vector{{-15.0, 5.0}}));
  EXPECT_NEAR(table.at(0, kWest), 0.9, 1e-12);
  EXPECT_NEAR(table.at(0, kEast), 1.3, 1e-12);
  // Per objective, the terminal target of east is the reward itself; its initial value (-1, 5)
  // already equals it.
  EXPECT_NEAR(table.vec(0, kEast)[0], -1.0, 1e-12);
  EXPECT_NEAR(table.vec(0, kEast)[1], 5.0, 1e-12);
  // The first bump's vector target is (-1, 0) + Qv(west) = (-2, 5): Qv(west) = (-1.3, 5) after it.
  EXPECT_LT(table.vec(0, kWest)[0], -1.3 + 1e-12);
  EXPECT_NEAR(table.vec(0, kWest)[1], 5.0, 1e-12);
}

TEST(QTable, GreedyBreaksTiesUniformly) {
  const WorldSpec spec{
      .objectives = {"a", "b"}, .state_count = 1, .action_count = 4, .return_max = Vector{{1.0, 1.0}}};
  QTable t = initial_table(spec, Vector{{0.5, 0.5}});
  t.at(0, 1) = -1;  // actions 0, 2 and 3 tie
  Rng rng(3);
  int counts[4] = {};
  for (int i = 0; i < 30000; ++i) ++counts[t.greedy(0, rng)];
  EXPECT_EQ(counts[1], 0);
  for (int a : {0, 2, 3}) EXPECT_NEAR(counts[a], 10000, 400) << a;
}

}  // namespace
}  // namespace rpb
