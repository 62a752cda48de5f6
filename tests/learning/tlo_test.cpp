// TLO's action choice on hand-made Q-vectors, and its thresholds respected on a small task.
#include "rpb/learning/tlo.h"

#include <gtest/gtest.h>

#include <limits>

#include "rpb/learning/offline.h"
#include "rpb/worlds/map_file.h"

namespace rpb {
namespace {

QTable one_state(const std::vector<std::pair<double, double>>& q) {
  const WorldSpec spec{
      .objectives = {"a", "b"}, .state_count = 1, .action_count = 4, .return_max = Vector{{0.0, 0.0}}};
  QTable t = initial_table(spec, Vector{{0.5, 0.5}});
  for (int a = 0; a < 4; ++a) {
    t.vec(0, a)[0] = q[static_cast<std::size_t>(a)].first;
    t.vec(0, a)[1] = q[static_cast<std::size_t>(a)].second;
  }
  return t;
}

TEST(TloChoice, ThresholdedFirstObjectiveThenTheLast) {
  Rng rng(1);
  // Threshold 5 on objective 0: actions 1 and 2 both reach it; 2 has more of objective 1.
  const QTable t = one_state({{3, 9}, {6, 1}, {8, 2}, {4, 50}});
  EXPECT_EQ(tlo_choice(t, 0, Vector{{5.0}}, rng), 2);
  // Threshold 10: nobody reaches it, so objective 0 decides alone.
  EXPECT_EQ(tlo_choice(t, 0, Vector{{10.0}}, rng), 2);
  // Threshold 2: all reach it; objective 1 decides.
  EXPECT_EQ(tlo_choice(t, 0, Vector{{2.0}}, rng), 3);
}

TEST(TloChoice, TiesAreBrokenOnRawValuesThenAtRandom) {
  Rng rng(2);
  // Thresholded values tie (min(., 5) = 5, objective 1 = 1) for actions 0, 1, 2; raw objective 0
  // breaks it for action 2.
  EXPECT_EQ(tlo_choice(one_state({{6, 1}, {7, 1}, {9, 1}, {1, 1}}), 0, Vector{{5.0}}, rng), 2);
  // A full tie between 0 and 3 is broken uniformly.
  const QTable t = one_state({{6, 1}, {1, 0}, {1, 0}, {6, 1}});
  int zero = 0;
  for (int i = 0; i < 4000; ++i) zero += tlo_choice(t, 0, Vector{{5.0}}, rng) == 0;
  EXPECT_NEAR(zero, 2000, 200);
}

// Two treasures: value 1 one step south, value 10 three steps east.
Layout two_treasures() {
  return parse_map("world dst\nmap\nS..T\nT###\nend\nat 0 3 value=10\nat 1 0 value=1\n", "two");
}

Episode trained(double threshold) {
  auto world = make_world({.name = "dst", .backend = Backend::kGrid, .layout = two_treasures()});
  QTable table = initial_table(world->spec(), Vector{{0.5, 0.5}});
  Rng rng(5);
  world->reset(1);
  const SqlConfig config{.gamma = 1.0};
  for (int e = 0; e < 500; ++e)
    tlo_learn_episode(*world, world->reset(), table, Vector{{threshold}}, config, rng);
  return tlo_greedy_episode(*world, world->reset(), table, Vector{{threshold}}, rng);
}

TEST(Tlo, ThresholdOnTimeIsRespected) {
  // Time budget -2: only the near treasure (1 step) keeps time >= -2.
  const Episode near = trained(-2.0);
  EXPECT_EQ(near.steps, 1);
  EXPECT_EQ(near.returns[1], 1.0);
  // Budget -3.5: the far treasure (3 steps) fits, and has more treasure.
  const Episode far = trained(-3.5);
  EXPECT_EQ(far.steps, 3);
  EXPECT_EQ(far.returns[1], 10.0);
  // No budget at all (-inf): treasure decides.
  EXPECT_EQ(trained(-std::numeric_limits<double>::infinity()).returns[1], 10.0);
}

}  // namespace
}  // namespace rpb
