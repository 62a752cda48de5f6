// Rolling debris in the force dynamics (docs/physics.md, "Rolling debris"): a debris body lying at
// a cell's centre blocks that cell (the agent's centre never reads as it, and touching it is a
// blocked move), the agent pushes it out and can then enter, each episode lays it back at its
// cell, the learner's state does not hold it, it needs the force dynamics, and a seed replays it
// bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "rpb/worlds/rng.h"
#include "world_testing.h"

namespace rpb {
namespace {

// The agent (r 0.3 m) and a debris ball (r 0.45 m) both rest on the floor, so their centres are
// 0.15 m apart in height and touch at a horizontal distance of sqrt(0.75^2 - 0.15^2) = 2 sqrt(0.3 x
// 0.45) = 0.7348 m, still more than half a cell's diagonal (0.7071 m).
const double kTouching = 2 * std::sqrt(0.3 * 0.45);
// Bullet finds a contact once the bodies overlap (no speculative contacts, so that rebounds are
// exact: docs/physics.md), so a body arriving at speed v sinks up to v h into another within the
// step before the split impulse pushes it out: at most the agent's terminal speed, 4 m/s, times
// the step, 1/32 s.
constexpr double kSkinTolerance = 4.0 / 32;  // metres

WorldOptions sar_force(std::vector<Debris> debris, bool fixed_start = true) {
  WorldOptions o{.name = "sar", .fixed_start = fixed_start};
  o.physics.dynamics = Dynamics::kForce;
  o.physics.force.direction_noise = 0.0;
  o.physics.force.magnitude_noise = 0.0;
  o.physics.force.debris = std::move(debris);
  return o;
}

Point agent(const World& world) {
  const Snapshot snapshot = world.snapshot();
  const Body& a = snapshot.bodies.back();
  return {a.x, a.y};
}

std::vector<Point> debris(const World& world) {
  std::vector<Point> out;
  const Snapshot snapshot = world.snapshot();
  for (const Body& b : snapshot.bodies)
    if (b.kind == BodyKind::kDebris) out.push_back({b.x, b.y});
  return out;
}

TEST(RollingDebris, ADebrisBodyAtACellCentreBlocksThatCell) {
  // The canonical sar start is (4, 4) at (4, 4) m; an immovable debris body (10^6 kg) lies at the
  // centre of (4, 3), west of it, at (3, 4) m. Agent radius 0.3 plus debris radius 0.45 is
  // 0.75 m > sqrt(2) / 2: the agent's centre can come no closer than 0.75 m to the debris's, so
  // it is never in that cell, and every action that touches it is a blocked move.
  const auto world =
      make_world(sar_force({{.row = 4, .col = 3, .radius = 0.45, .mass = 1e6, .friction = 2}}));
  world->reset(3);
  const Layout& layout = world->layout();
  ASSERT_EQ(cell_at(layout, agent(*world)), layout.cell(4, 4));
  const int blocked_cell = layout.cell(4, 3);
  int bumps = 0;
  for (int i = 0; i < 12; ++i) {
    const StepResult r = world->step(kWest);
    EXPECT_NE(cell_at(layout, agent(*world)), blocked_cell) << "action " << i;
    EXPECT_GE(agent(*world).x, 3 + kTouching - kSkinTolerance) << "action " << i;
    if (r.events & kEventBump) ++bumps;
  }
  EXPECT_TRUE(bumps >= 6);  // pressed against it, the agent touches it on most actions
  const std::vector<Point> d = debris(*world);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].x, 3.0, 1e-4);
  EXPECT_NEAR(d[0].y, 4.0, kSkinTolerance);
  // The first action from rest: the agent starts 1 m from the debris's centre and is stopped by
  // it after 0.25 m, within the action (0.37 m of free travel): a blocked move.
  world->reset(3);
  EXPECT_TRUE(world->step(kWest).events & kEventBump);
}

TEST(RollingDebris, TheAgentPushesTheWorldsDebrisOutOfItsCellAndThenEntersIt) {
  // --debris on: sar's own debris; one lies at (4, 3), west of the canonical start. Thrusting
  // west, the agent pushes it along row 4 (free to the wall, a fire at column 0 is no obstacle);
  // the debris leaves (4, 3) and the agent enters it.
  WorldOptions o = sar_force({});
  o.debris = true;
  const auto world = make_world(o);
  world->reset(5);
  const Layout& layout = world->layout();
  std::vector<Point> d = debris(*world);
  ASSERT_EQ(d.size(), world_definition("sar").debris.size());
  EXPECT_EQ(d[0].x, 3.0);
  EXPECT_EQ(d[0].y, 4.0);
  bool entered = false;
  int first_bump = -1;
  for (int i = 0; i < 12; ++i) {
    const StepResult r = world->step(kWest);
    if (first_bump < 0 && (r.events & kEventBump)) first_bump = i;
    if (cell_at(layout, agent(*world)) == layout.cell(4, 3)) entered = true;
    d = debris(*world);
    const double gap = std::hypot(d[0].x - agent(*world).x, d[0].y - agent(*world).y);
    EXPECT_GE(gap, kTouching - kSkinTolerance) << "action " << i;  // never overlapping
  }
  EXPECT_EQ(first_bump, 0);  // it touched the debris on its first action
  EXPECT_TRUE(entered);
  EXPECT_LT(d[0].x, 2.5);  // out of (4, 3), to the west
  EXPECT_NEAR(d[0].y, 4.0, 1e-6);
  // The other debris never moved.
  EXPECT_EQ(d[1].x, 2.0);
  EXPECT_EQ(d[1].y, 6.0);
  // The next episode lays it back at its cell's centre, at rest.
  world->reset();
  d = debris(*world);
  EXPECT_EQ(d[0].x, 3.0);
  EXPECT_EQ(d[0].y, 4.0);
}

TEST(RollingDebris, TheDebrisAreHiddenFromTheLearnersState) {
  WorldOptions on = sar_force({});
  on.debris = true;
  const auto with = make_world(on);
  const auto without = make_world(sar_force({}));
  EXPECT_EQ(with->spec().state_count, without->spec().state_count);
  // Same start, same first action into open space (east is an obstacle, north is free): the
  // same state, although the debris lie about.
  EXPECT_EQ(with->reset(1), without->reset(1));
  EXPECT_EQ(with->step(kNorth).state, without->step(kNorth).state);
}

TEST(RollingDebris, ADebrisCellThatIsTheStartIsLeftOutOfTheEpisode) {
  const auto world = make_world(sar_force({{.row = 4, .col = 4}, {.row = 4, .col = 3}}));
  world->reset(1);
  const std::vector<Point> d = debris(*world);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].x, 3.0);
}

TEST(RollingDebris, NeedsTheForceDynamicsAndAWorldWithDebris) {
  WorldOptions servo{.name = "sar", .debris = true};
  EXPECT_THROW(make_world(servo), std::invalid_argument);
  WorldOptions grid = sar_force({});
  grid.debris = true;
  grid.backend = Backend::kGrid;
  EXPECT_THROW(make_world(grid), std::invalid_argument);
  for (const WorldDefinition& d : world_registry()) {
    if (!d.debris.empty()) continue;
    WorldOptions none{.name = d.name, .debris = true};
    none.physics.dynamics = Dynamics::kForce;
    EXPECT_THROW(make_world(none), std::invalid_argument) << d.name;
  }
  EXPECT_THROW(make_world(sar_force({{.row = 9, .col = 0}})), std::invalid_argument);
  EXPECT_THROW(make_world(sar_force({{.row = 1, .col = 0, .radius = 0.5}})), std::invalid_argument);
  EXPECT_THROW(make_world(sar_force({{.row = 1, .col = 0, .mass = 0}})), std::invalid_argument);
}

TEST(RollingDebris, ASeedReplaysBitIdentically) {
  // Noise on, a random start per run, random actions: two worlds and a re-seeded one agree exactly.
  WorldOptions o = sar_force({}, false);
  o.physics.force.direction_noise = 0.1;
  o.physics.force.magnitude_noise = 0.1;
  o.debris = true;
  auto play = [](World& world, std::uint64_t seed) {
    std::vector<double> trace;
    Rng policy(seed + 1);
    world.reset(seed);
    for (int episode = 0; episode < 3; ++episode) {
      if (episode > 0) world.reset();
      for (bool done = false; !done;) {
        const StepResult r = world.step(static_cast<int>(policy.below(kActionCount)));
        done = r.terminated || r.truncated;
        trace.push_back(r.state);
        trace.push_back(r.reward[0] + 10 * r.reward[1]);
        const Snapshot s = world.snapshot();
        for (const Body& b : s.bodies)
          if (b.kind == BodyKind::kDebris || b.kind == BodyKind::kAgent)
            trace.insert(trace.end(), {b.x, b.y});
      }
    }
    return trace;
  };
  const auto a = make_world(o), b = make_world(o);
  const std::vector<double> first = play(*a, 11);
  EXPECT_EQ(first, play(*b, 11));
  EXPECT_EQ(first, play(*a, 11));
  EXPECT_NE(first, play(*a, 12));
}

TEST(RollingDebris, DriftChangesTheDebrisMassAndNeedsDebris) {
  // The debris' mass drifts to 10^6 kg from the second episode on: pushed west from the start,
  // sar's debris at (4, 3) moves in the first episode and stays put (within the 1e-3 m a 16 N push
  // moves 10^6 kg in an action's contacts) in the second. Neither it nor the grip drifts without
  // debris (the grip's effect: DriftOfTheGripToZeroLeavesAPushedBallSlidingUnturned).
  WorldOptions o = sar_force({});
  o.debris = true;
  o.drift = {{.parameter = DriftParameter::kDebrisMass, .low = 1e6, .high = 1e6, .every_episodes = 1}};
  const auto world = make_world(o);
  for (int episode = 1; episode <= 2; ++episode) {
    world->reset(episode == 1 ? std::optional<std::uint64_t>(5) : std::nullopt);
    EXPECT_EQ(drift_value(world->physics(), o.drift[0]), episode == 1 ? 2.0 : 1e6);
    for (int i = 0; i < 4; ++i) world->step(kWest);
    const double moved = 3.0 - debris(*world)[0].x;
    if (episode == 1)
      EXPECT_GT(moved, 0.1);
    else
      EXPECT_LT(moved, 1e-3);
  }
  WorldOptions none = sar_force({});
  none.drift = o.drift;
  EXPECT_THROW(make_world(none), std::invalid_argument);
}

TEST(RollingDebris, DriftOfTheGripToZeroLeavesAPushedBallSlidingUnturned) {
  // The grip is the ball's Coulomb friction with the floor; the agent has none. Pushed west from
  // the start, sar's ball at (4, 3) rolls with its grip of 0.8 in the first episode: the floor's
  // friction turns the slide into a roll, so it turns. With the grip drifted to 0 in the second,
  // no contact can make it turn: the agent's push and the floor's support act along lines through
  // its centre, and no contact has friction, so its spin stays zero up to the float rounding of
  // those lines (a lever arm of 2^-24 of the radius: a turn of about 1e-7 of the 2 rad a grip's
  // roll gives over the push; bound 1e-6), while it still slides away.
  WorldOptions o = sar_force({});
  o.debris = true;
  o.drift = {{.parameter = DriftParameter::kDebrisGrip, .low = 0, .high = 0, .every_episodes = 1}};
  const auto world = make_world(o);
  for (int episode = 1; episode <= 2; ++episode) {
    world->reset(episode == 1 ? std::optional<std::uint64_t>(5) : std::nullopt);
    for (int i = 0; i < 4; ++i) world->step(kWest);
    const Snapshot snapshot = world->snapshot();
    const Body* ball = nullptr;
    for (const Body& b : snapshot.bodies)
      if (b.kind == BodyKind::kDebris && (ball == nullptr || std::abs(b.y - 4) < std::abs(ball->y - 4)))
        ball = &b;
    ASSERT_NE(ball, nullptr);
    EXPECT_GT(3.0 - ball->x, 0.1) << episode;                                       // pushed west either way
    const double turned = std::hypot(ball->turn[1], ball->turn[2], ball->turn[3]);  // sin(angle / 2)
    if (episode == 1)
      EXPECT_GT(turned, 0.05) << episode;  // turned by more than 5 degrees
    else
      EXPECT_LT(turned, 1e-6) << episode;
  }
}

}  // namespace
}  // namespace rpb
