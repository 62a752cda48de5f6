// Search and Rescue: death times, rescues, fire and the obstacle penalty.
#include "rpb/worlds/sar.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "rpb/worlds/map_file.h"
#include "world_testing.h"

namespace rpb {
namespace {

constexpr int kVictims = 4;
constexpr int kWaitingMask = (1 << kVictims) - 1;

TEST(SarRules, VictimLeftAloneDiesAtItsDeathTime) {
  const Layout l = canonical_layout("sar");
  const SarRules::Model model = SarRules::model(l, StateEncoding::kMarkov);
  Rng rng(17);
  SarRules::State state = SarRules::begin(model, rng);
  int last = 0;
  for (int v = 0; v < kVictims; ++v) {
    EXPECT_GE(state.death[v], SarRules::kDeathMin);
    EXPECT_LE(state.death[v], SarRules::kDeathMax);
    last = std::max(last, state.death[v]);
  }
  const auto death = state.death;
  const Move still{.from = l.start, .cell = l.start, .touched = 0};
  WorldChance chance(rng);
  for (int step = 1; step <= last; ++step) {
    const Outcome out = SarRules::step(model, state, still, step, chance);
    for (int v = 0; v < kVictims; ++v)
      EXPECT_EQ((out.state >> v) & 1, step < death[v] ? 1 : 0) << "victim " << v << " step " << step;
    EXPECT_EQ(out.terminated, step == last);
  }
}

TEST(SarRules, DeathTimesAreUniformOverTheDocumentedRange) {
  const Layout l = canonical_layout("sar");
  const SarRules::Model model = SarRules::model(l, StateEncoding::kMarkov);
  Rng rng(5);
  std::vector<int> seen(SarRules::kDeathMax + 1, 0);
  const int episodes = 20000;
  double sum = 0;
  for (int e = 0; e < episodes; ++e) {
    const SarRules::State state = SarRules::begin(model, rng);
    for (int v = 0; v < kVictims; ++v) {
      ++seen[static_cast<std::size_t>(state.death[v])];
      sum += state.death[v];
    }
  }
  for (int t = 0; t <= SarRules::kDeathMax; ++t)
    EXPECT_EQ(seen[static_cast<std::size_t>(t)] > 0, t >= SarRules::kDeathMin) << t;
  const double mean = sum / (episodes * kVictims);
  EXPECT_NEAR(mean, (SarRules::kDeathMin + SarRules::kDeathMax) / 2.0, 0.3);  // sd of the mean 0.15
}

TEST(SarRules, TheDeathHazardIsThatOfTheUniformDeathTime) {
  // A death time uniform on 25..100 survives action k with probability (100 - k) / 76: the
  // planner's per-action hazards must multiply to exactly that survival.
  double survive = 1.0;
  for (int t = 1; t <= SarRules::kDeathMax; ++t) {
    survive *= 1.0 - SarRules::death_hazard(t);
    const double expected = t < SarRules::kDeathMin ? 1.0 : (SarRules::kDeathMax - t) / 76.0;
    EXPECT_NEAR(survive, expected, 1e-12) << "after action " << t;
  }
  EXPECT_EQ(SarRules::death_hazard(SarRules::kDeathMax), 1.0);
}

class SearchAndRescue : public ::testing::TestWithParam<Backend> {};

TEST_P(SearchAndRescue, StandingStillEndsWhenTheLastVictimDies) {
  auto world = testing::make("sar", GetParam());
  world->reset(3);
  world->teleport(world->layout().cell(0, 1));
  StepResult r;
  int steps = 0;
  int waiting = kWaitingMask;
  do {
    r = world->step(kNorth);  // into the outer wall
    ++steps;
    EXPECT_EQ(r.reward, (Vector{{0.0, -1.0 + SarRules::kBumpPenalty}}));
    EXPECT_EQ(r.state & ~kWaitingMask & 0b10 << kVictims, 0b10 << kVictims) << "O flag: blocked";
    EXPECT_EQ(r.state & waiting, r.state & kWaitingMask) << "a dead victim never comes back";
    waiting = r.state & kWaitingMask;
  } while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.terminated);
  EXPECT_GE(steps, SarRules::kDeathMin);
  EXPECT_LE(steps, SarRules::kDeathMax);
}

TEST_P(SearchAndRescue, ReachingAVictimRescuesIt) {
  auto world = testing::make("sar", GetParam());
  const Layout& l = world->layout();
  world->reset(3);
  world->teleport(l.cell(0, 1));
  const StepResult r = world->step(kWest);  // victim 0 at (0, 0)
  EXPECT_EQ(r.reward, (Vector{{0.0, -1.0}}));
  EXPECT_EQ(r.state, ((l.cell(0, 0) * 8 + 1) << kVictims) | (kWaitingMask & ~1));  // H flag, victim 0 gone
  EXPECT_FALSE(r.terminated);
}

TEST_P(SearchAndRescue, SteppingIntoFireCostsFive) {
  auto world = testing::make("sar", GetParam());
  const Layout& l = world->layout();
  world->reset(3);
  world->teleport(l.cell(3, 0));
  const StepResult r = world->step(kSouth);  // fire at (4, 0)
  EXPECT_EQ(r.reward, (Vector{{SarRules::kFirePenalty, -1.0}}));
  EXPECT_EQ(r.state >> kVictims, l.cell(4, 0) * 8 + 4);  // F flag
}

TEST_P(SearchAndRescue, RescuingEveryVictimEndsTheEpisode) {
  // Map: start between two victims; both are rescued long before any can die.
  const Layout l = parse_map("world sar\nmap\nV.S.V\n.....\nend\n", "two");
  auto world = testing::make("sar", GetParam(), l);
  world->reset(1);
  world->teleport(l.cell(0, 2));
  world->step(kWest);
  EXPECT_FALSE(world->step(kWest).terminated);
  world->step(kEast);
  world->step(kEast);
  world->step(kEast);
  EXPECT_TRUE(world->step(kEast).terminated);
}

// The grid backend keeps short patrol cycles as a table and computes long ones at each move
// (docs/measurements.md, "Speed"): both must put the fire where its path and period say. A fire on the
// top row patrols from column 1 one cell every `period` actions, back and forth; the agent steps
// east to column `wait` and then bumps north, staying there, while the steps at which the fire is
// in that column are listed by hand. Waiting at the path's far end (seen once per cycle) catches a
// table of the wrong length; waiting at its second cell checks a cycle beyond the table.
TEST(SarWorld, PatrollingFireIsWherePathAndPeriodSayForShortAndLongCycles) {
  struct Case {
    int cells;                  // path length (columns 1 .. cells)
    int period;                 // actions per cell
    int wait;                   // the column the agent waits in
    std::vector<int> on_agent;  // steps wait + 1 .. 24 at which the fire is in that column
  };
  const std::vector<Case> cases = {
      // cycle 2 x 2 x 3 = 12 actions (a table): column 3, the far end, at [6, 9) and [18, 21).
      {.cells = 3, .period = 3, .wait = 3, .on_agent = {6, 7, 8, 18, 19, 20}},
      // cycle 2 x 44 x 12 = 1056 actions (beyond the table): column 2 at [12, 24).
      {.cells = 45, .period = 12, .wait = 2, .on_agent = {12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23}},
  };
  for (const Case& c : cases) {
    std::string path;
    for (int col = 1; col <= c.cells; ++col) path += (col > 1 ? ";" : "") + fmt::format("0,{}", col);
    const auto width = static_cast<std::size_t>(c.cells) + 2;  // S, the path, one more cell
    const std::string text =
        fmt::format("world sar\nmap\nSF{}\n{}V\nend\nat 0 1 path={} period={}\n", std::string(width - 2, '.'),
                    std::string(width - 1, '.'), path, c.period);
    auto world = make_world({.name = "sar",
                             .backend = Backend::kGrid,
                             .layout = parse_map(text, "patrol.map"),
                             .fixed_start = true});
    world->reset(1);
    // On the way: the fire is in column 1 at step 1 (so is the agent), a column behind it after.
    for (int t = 1; t <= c.wait; ++t)
      EXPECT_EQ((world->step(0).events & kEventFire) != 0, t == 1) << "period " << c.period << " step " << t;
    for (int t = c.wait + 1; t <= 24; ++t) {
      const bool expected = std::find(c.on_agent.begin(), c.on_agent.end(), t) != c.on_agent.end();
      EXPECT_EQ((world->step(2).events & kEventFire) != 0, expected)
          << "period " << c.period << " step " << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, SearchAndRescue, ::testing::Values(Backend::kGrid, Backend::kBullet),
                         [](const auto& info) { return std::string(backend_name(info.param)); });

}  // namespace
}  // namespace rpb
