// Deep Sea Treasure against the published Pareto front (Vamplew et al. 2011).
#include "rpb/worlds/dst.h"

#include <gtest/gtest.h>

#include "world_testing.h"

namespace rpb {
namespace {

class DeepSeaTreasure : public ::testing::TestWithParam<Backend> {};

// The shortest path to the treasure of column c: c moves east along the surface, then down.
std::vector<int> shortest_path(const Layout& l, int col) {
  std::vector<int> actions(static_cast<std::size_t>(col), kEast);
  for (const Item& t : l.items)
    if (l.col_of(t.cell) == col)
      actions.insert(actions.end(), static_cast<std::size_t>(l.row_of(t.cell)), kSouth);
  return actions;
}

TEST_P(DeepSeaTreasure, ShortestPathsGiveThePublishedFront) {
  // (treasure, steps) of the published front, one point per column.
  const double front[10][2] = {{1, 1},  {2, 3},   {3, 5},   {5, 7},   {8, 8},
                               {16, 9}, {24, 13}, {50, 14}, {74, 17}, {124, 19}};
  auto world = testing::make("dst", GetParam());
  for (int col = 0; col < 10; ++col) {
    world->reset(1);
    Vector total = Vector::Zero(2);
    StepResult r;
    const auto path = shortest_path(world->layout(), col);
    for (std::size_t i = 0; i < path.size(); ++i) {
      r = world->step(path[i]);
      total += r.reward;
      ASSERT_EQ(r.terminated, i + 1 == path.size()) << "column " << col << " step " << i;
    }
    EXPECT_EQ(total[0], -front[col][1]) << "column " << col;
    EXPECT_EQ(total[1], front[col][0]) << "column " << col;
  }
}

TEST_P(DeepSeaTreasure, MovesIntoRockOrOutOfTheGridLeaveTheAgentInPlace) {
  auto world = testing::make("dst", GetParam());
  const Layout& l = world->layout();
  int state = world->reset(1);
  EXPECT_EQ(world->step(kNorth).state, state);  // out of the grid
  EXPECT_EQ(world->step(kWest).state, state);
  for (int i = 0; i < 6; ++i) state = world->step(kEast).state;
  for (int i = 0; i < 5; ++i) state = world->step(kSouth).state;
  ASSERT_EQ(state, l.cell(5, 6));
  const StepResult r = world->step(kWest);  // (5, 5) is rock
  EXPECT_EQ(r.state, l.cell(5, 6));
  EXPECT_EQ(r.reward, (Vector{{-1.0, 0.0}}));
  EXPECT_FALSE(r.terminated);
}

TEST_P(DeepSeaTreasure, EpisodeIsTruncatedAtTheStepLimit) {
  auto world = testing::make("dst", GetParam());
  world->reset(1);
  for (int i = 1; i <= DstRules::kStepLimit; ++i) {
    const StepResult r = world->step(kNorth);
    EXPECT_FALSE(r.terminated);
    ASSERT_EQ(r.truncated, i == DstRules::kStepLimit) << i;
  }
}

TEST_P(DeepSeaTreasure, ConvexVariantPaysItsOwnValues) {
  auto world = testing::make("dst-convex", GetParam());
  world->reset(1);
  for (int i = 0; i < 9; ++i) world->step(kEast);
  StepResult r;
  for (int i = 0; i < 10; ++i) r = world->step(kSouth);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward[1], 23.7);
}

INSTANTIATE_TEST_SUITE_P(Backends, DeepSeaTreasure, ::testing::Values(Backend::kGrid, Backend::kBullet),
                         [](const auto& info) { return std::string(backend_name(info.param)); });

}  // namespace
}  // namespace rpb
