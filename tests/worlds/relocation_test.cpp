// Non-stationary relocation and random layouts keep every layout valid and move what they say.
#include "rpb/worlds/relocation.h"

#include <gtest/gtest.h>

#include <set>

#include "rpb/worlds/map_file.h"
#include "world_testing.h"

namespace rpb {
namespace {

// How many objects (items and obstacle cells) differ between two layouts.
int moved_objects(const Layout& a, const Layout& b) {
  int moved = 0;
  for (std::size_t i = 0; i < a.items.size(); ++i) moved += a.items[i].cell != b.items[i].cell;
  if (a.world != "dst" && a.world != "dst-convex") {
    int only_a = 0;
    for (int c = 0; c < a.cell_count(); ++c) only_a += a.is_solid(c) && !b.is_solid(c);
    moved += only_a;
  }
  return moved;
}

class Relocation : public ::testing::TestWithParam<std::string> {};

TEST_P(Relocation, MovesTheStatedShareOfObjectsAndKeepsTheLayoutValid) {
  const Layout base = canonical_layout(GetParam());
  Rng rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    Layout moved = base;
    relocate(moved, world_definition(base.world).relocation, 0.25, rng);
    ASSERT_EQ(layout_problem(moved), "") << trial;
    const int expected = relocation_count(base, world_definition(base.world).relocation, 0.25);
    EXPECT_LE(moved_objects(base, moved), expected);
    EXPECT_GE(moved_objects(base, moved), 1);
    ASSERT_EQ(moved.items.size(), base.items.size());
    for (std::size_t i = 0; i < base.items.size(); ++i) {
      EXPECT_EQ(moved.items[i].kind, base.items[i].kind);
      EXPECT_EQ(moved.items[i].value, base.items[i].value);
      EXPECT_EQ(moved.items[i].path.size(), base.items[i].path.size());
    }
  }
}

TEST_P(Relocation, RandomLayoutsAreValidAndDiffer) {
  const Layout base = canonical_layout(GetParam());
  Rng rng(1);
  const Layout a = random_layout(base, world_definition(base.world).relocation, rng);
  const Layout b = random_layout(base, world_definition(base.world).relocation, rng);
  EXPECT_EQ(layout_problem(a), "");
  EXPECT_EQ(layout_problem(b), "");
  EXPECT_NE(a, b);
  EXPECT_NE(a, base);
}

INSTANTIATE_TEST_SUITE_P(Worlds, Relocation, ::testing::ValuesIn(testing::all_worlds()),
                         [](const auto& info) { return testing::test_name(info.param); });

TEST(DeepSeaTreasureRelocation, TreasureKeepsValueAndColumnAndRockFollows) {
  const Layout base = canonical_layout("dst");
  Rng rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    Layout moved = base;
    relocate(moved, world_definition(base.world).relocation, 0.25, rng);
    for (std::size_t i = 0; i < base.items.size(); ++i) {
      const int col = base.col_of(base.items[i].cell);
      const int depth = moved.row_of(moved.items[i].cell);
      EXPECT_EQ(moved.col_of(moved.items[i].cell), col);
      EXPECT_GE(depth, 1);
      for (int r = 0; r < moved.rows; ++r) EXPECT_EQ(moved.is_solid(moved.cell(r, col)), r > depth);
    }
  }
}

TEST(WorldRelocation, ObjectsMoveExactlyEveryKEpisodes) {
  auto world = make_world(
      {.name = "rg", .backend = Backend::kGrid, .relocation = {.every_episodes = 3, .fraction = 0.25}});
  world->reset(8);
  Layout previous = world->layout();
  for (int episode = 2; episode <= 13; ++episode) {
    world->reset();
    const bool changed = world->layout() != previous;
    EXPECT_EQ(changed, (episode - 1) % 3 == 0) << "episode " << episode;
    previous = world->layout();
  }
}

TEST(WorldRelocation, SeededResetRestoresTheBaseLayout) {
  auto world = make_world(
      {.name = "sar", .backend = Backend::kGrid, .relocation = {.every_episodes = 1, .fraction = 0.5}});
  world->reset(4);
  const Layout first = world->layout();
  for (int i = 0; i < 5; ++i) world->reset();
  EXPECT_NE(world->layout(), first);
  world->reset(4);
  EXPECT_EQ(world->layout(), first);
}

TEST(WorldStart, SearchAndRescueStartIsDrawnPerRunOtherWorldsKeepTheirs) {
  std::set<int> starts;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    auto sar = testing::make("sar", Backend::kGrid);
    sar->reset(seed);
    starts.insert(sar->layout().start);
    auto dst = testing::make("dst", Backend::kGrid);
    dst->reset(seed);
    EXPECT_EQ(dst->layout().start, 0);
  }
  EXPECT_GT(starts.size(), 5u);
}

}  // namespace
}  // namespace rpb

namespace rpb {
namespace {

TEST(WorldStart, FixedStartKeepsTheMapsStart) {
  const Layout canonical = canonical_layout("sar");
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    auto sar = make_world({.name = "sar", .backend = Backend::kGrid, .fixed_start = true});
    sar->reset(seed);
    EXPECT_EQ(sar->layout().start, canonical.start);
  }
}

}  // namespace
}  // namespace rpb
