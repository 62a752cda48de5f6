// The force dynamics in a world: thrust from rest moves the analytic distance, the state holds
// the cell and the velocity class, collisions count as blocked moves, a seed replays bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "rpb/worlds/rng.h"
#include "world_testing.h"

namespace rpb {
namespace {

// Bullet integrates in single precision: positions near 10 m carry about 1e-6 m of rounding.
constexpr double kFloat = 1e-5;  // metres
// The force dynamics' Bullet step, seconds (action_seconds / (ticks_per_action * steps_per_tick)).
constexpr double kStep = 0.25 / (4 * 2);
// Bullet's semi-implicit Euler ends each step at the closed-form velocity (the drag correction,
// docs/physics.md) and moves h v(t_n) per step: the position lags the closed form's integral by at
// most (h / 2) |v(t) - v(0)| (the trapezoid rule's error, the velocity being monotone here).
double lag(double dv) { return kStep / 2 * std::abs(dv) + kFloat; }

WorldOptions force_options(const std::string& world, double noise = 0.0) {
  WorldOptions o{.name = world};
  o.physics.dynamics = Dynamics::kForce;
  o.physics.force.direction_noise = noise;
  o.physics.force.magnitude_noise = noise;
  return o;
}

Point agent(const World& world) {
  const Snapshot snapshot = world.snapshot();  // a temporary's bodies would not outlive the line
  const Body& a = snapshot.bodies.back();
  return {a.x, a.y};
}

TEST(ForceDynamics, ThrustFromRestMovesTheAnalyticDistanceAndTheStateHoldsCellAndVelocity) {
  // dst starts at the surface's west end, (0, 10); east is open water. Without noise, thrust
  // a = F / m = 16 m/s^2 under friction k = 4 /s: x(t) = (a / k) (t - (1 - e^{-kt}) / k).
  const auto world = make_world(force_options("dst"));
  const int cells = world->layout().cell_count();
  EXPECT_EQ(world->spec().state_count, cells * kVelocityClasses);
  EXPECT_EQ(world->reset(1), 0 * kVelocityClasses + 0);  // cell 0, still
  const double a = 16.0, k = 4.0, tau = 0.25;
  auto x = [&](double t) { return (a / k) * (t - (1 - std::exp(-k * t)) / k); };
  auto v = [&](double t) { return (a / k) * (1 - std::exp(-k * t)); };
  StepResult r = world->step(kEast);
  EXPECT_NEAR(agent(*world).x, x(tau), lag(v(tau)));  // 0.37 m: still in cell 0
  EXPECT_NEAR(agent(*world).y, 10.0, kFloat);
  EXPECT_EQ(r.state, 0 * kVelocityClasses + 1 + kEast);  // moving east at 2.5 m/s
  r = world->step(kEast);
  EXPECT_NEAR(agent(*world).x, x(2 * tau), lag(v(2 * tau)));  // 1.14 m: cell 1
  EXPECT_EQ(r.state, 1 * kVelocityClasses + 1 + kEast);
  EXPECT_FALSE(r.events & kEventBump);
}

TEST(ForceDynamics, AHitOnTheWallIsABlockedMove) {
  const auto world = make_world(force_options("dst"));
  world->reset(1);
  // North of the surface is the outer wall, its face 0.5 m above the start's centre: the agent's
  // centre stops 0.3 m below it, within one step's travel at the 2.5 m/s of its impact.
  const StepResult r = world->step(kNorth);
  EXPECT_TRUE(r.events & kEventBump);
  EXPECT_LT(agent(*world).y, 10.2 + 2.5 * kStep);
}

TEST(ForceDynamics, WithoutTheVelocityStateTheStateIsTheRulesState) {
  WorldOptions o = force_options("sar");
  o.physics.force.velocity_state = false;
  const auto force = make_world(o);
  const auto servo = make_world({.name = "sar"});
  EXPECT_EQ(force->spec().state_count, servo->spec().state_count);
}

// A random policy's trajectory: states, rewards, flags and exact positions.
std::vector<double> trajectory(World& world, std::uint64_t seed, int steps) {
  std::vector<double> out;
  Rng policy(derive_seed(seed, 1));
  out.push_back(world.reset(seed));
  for (int i = 0; i < steps; ++i) {
    const StepResult r = world.step(static_cast<int>(policy.below(kActionCount)));
    out.insert(out.end(), {static_cast<double>(r.state), r.reward[0], r.reward[1],
                           static_cast<double>(r.terminated), static_cast<double>(r.truncated)});
    const Point p = agent(world);
    out.insert(out.end(), {p.x, p.y});
    if (r.terminated || r.truncated) out.push_back(world.reset());
  }
  return out;
}

TEST(ForceDynamics, ASeedReplaysBitIdenticallyAndAnotherSeedDiffers) {
  for (const std::string name : {"sar", "dst", "rg"}) {
    const auto a = make_world(force_options(name, 0.1));
    const auto b = make_world(force_options(name, 0.1));
    const std::vector<double> first = trajectory(*a, 7, 3000);
    EXPECT_EQ(first, trajectory(*b, 7, 3000)) << name;
    EXPECT_EQ(first, trajectory(*a, 7, 3000)) << name << ": a seeded reset replays";
    EXPECT_NE(first, trajectory(*b, 8, 3000)) << name;
  }
}

TEST(ForceDynamics, FastStepsNeverCarryTheAgentThroughAWall) {
  // One action as one step of 1/8 s under 22 N with a drag of 2 /s: the terminal speed, 11 m/s
  // (12.1 with the noise), carries the agent up to 1.5 m in a step, farther than a wall is thick,
  // so the world turns on continuous collision detection (docs/physics.md, "Force dynamics"),
  // which stops the agent at the first contact along the step. In a random walk of 4,000 actions
  // its surface then never passes the outer wall's inner face by a radius (its centre stays in
  // the world). The same walk at the defaults (no CCD: at most 4.4 m/s, 0.14 m a step) sinks no
  // deeper than one step's travel.
  for (const bool fast : {true, false}) {
    WorldOptions o = force_options("sar", 0.1);
    if (fast) {
      o.physics.ticks_per_action = 1;
      o.physics.force.steps_per_tick = 1;
      o.physics.force.thrust = 22;
      o.physics.force.friction = 2;
    }
    const auto world = make_world(o);
    world->reset(3);
    const Layout& l = world->layout();
    Rng rng(11);
    double worst = 0;  // the farthest the centre came past the bounds, metres
    for (int i = 0; i < 4000; ++i) {
      const StepResult r = world->step(static_cast<int>(rng.below(4)));
      const Point p = agent(*world);
      const double low = -0.5 + 0.3, high_x = l.cols - 0.5 - 0.3, high_y = l.rows - 0.5 - 0.3;
      worst = std::max({worst, low - p.x, low - p.y, p.x - high_x, p.y - high_y});
      if (r.terminated || r.truncated) world->reset();
    }
    EXPECT_LT(worst, fast ? 0.3 : 0.14) << (fast ? "fast" : "defaults");
  }
}

TEST(ForceDynamics, NoiseChangesTheMotion) {
  const auto quiet = make_world(force_options("sar", 0.0));
  const auto noisy = make_world(force_options("sar", 0.2));
  EXPECT_NE(trajectory(*quiet, 3, 200), trajectory(*noisy, 3, 200));
}

TEST(ForceDynamics, TheSeaCurrentDisplacesAnIdleAgentAsIntegratedByHand) {
  // Without thrust the agent obeys dv/dt = k (c - v), c = current_per_depth * depth: from rest
  // x(t) = c (t - (1 - e^{-kt}) / k). On dst's surface (depth 0) nothing moves it; at depth 5
  // (row 5, column 6: open water) c = 0.1 * 5 = 0.5 m/s.
  WorldOptions o = force_options("dst");
  o.physics.force.thrust = 0;
  o.physics.force.current_per_depth = 0.1;
  const auto world = make_world(o);
  world->reset(1);
  world->step(kSouth);
  EXPECT_NEAR(agent(*world).x, 0.0, kFloat);
  const Layout& layout = world->layout();
  world->teleport(layout.cell(5, 6));
  const double k = 4.0, c = 0.5;
  auto x = [&](double t) { return 6.0 + c * (t - (1 - std::exp(-k * t)) / k); };
  auto v = [&](double t) { return c * (1 - std::exp(-k * t)); };
  world->step(kSouth);
  EXPECT_NEAR(agent(*world).x, x(0.25), lag(v(0.25)));
  world->step(kNorth);
  EXPECT_NEAR(agent(*world).x, x(0.5), lag(v(0.5)));
  EXPECT_NEAR(agent(*world).y, 5.0, kFloat);
}

TEST(ForceDynamics, ADriftingThrusterWeakensOnItsScheduleAndReplays) {
  // The east thruster drifts to a factor in [0, 0] every 2 episodes: from the third episode on,
  // thrusting east from rest leaves the agent where it is; west still works.
  WorldOptions o = force_options("dst");
  o.drift = {
      {.parameter = DriftParameter::kThruster, .low = 0, .high = 0, .every_episodes = 2, .thruster = kEast}};
  const auto world = make_world(o);
  for (int episode = 1; episode <= 3; ++episode) {
    world->reset(episode == 1 ? std::optional<std::uint64_t>(4) : std::nullopt);
    EXPECT_EQ((world->episode_events() & kEventDrift) != 0, episode == 3) << episode;
    world->step(kEast);
    if (episode < 3)
      EXPECT_GT(agent(*world).x, 0.3) << episode;
    else
      EXPECT_NEAR(agent(*world).x, 0.0, kFloat);
  }
  // A seeded reset restores the physics the world was built with.
  world->reset(4);
  world->step(kEast);
  EXPECT_GT(agent(*world).x, 0.3);
}

TEST(ForceDynamics, DriftingFrictionIsDrawnFromTheSeededGeneratorInItsRange) {
  // Friction drifts every episode in [0.5, 0.5]: the second episode's first action moves the
  // analytic distance under k = 0.5.
  WorldOptions o = force_options("dst");
  o.drift = {{.parameter = DriftParameter::kFriction, .low = 0.5, .high = 0.5, .every_episodes = 1}};
  const auto world = make_world(o);
  world->reset(2);
  world->step(kEast);
  world->reset();
  world->step(kEast);
  const double a = 16.0, k = 0.5, t = 0.25;
  EXPECT_NEAR(agent(*world).x, (a / k) * (t - (1 - std::exp(-k * t)) / k),
              lag((a / k) * (1 - std::exp(-k * t))));
  EXPECT_THROW(make_world({.name = "dst", .drift = o.drift}), std::invalid_argument);  // servo
}

TEST(ForceDynamics, AfterARestitutionDriftTheAgentMovesAsInAWorldBuiltWithTheDrawnValue) {
  // Restitution drifts to 0 from the second episode on. Without noise dst's episodes all start
  // at rest at the start, and placing the bodies forgets everything before, so the second
  // episode's poses, thrusting north into the wall and then east, are bit for bit those of a world
  // built with restitution 0, and differ from the first episode's (restitution 0.5).
  auto poses = [](World& world) {
    std::vector<double> out;
    for (const int action : {kNorth, kNorth, kEast, kNorth, kEast})
      out.push_back((world.step(action), agent(world).y));
    return out;
  };
  WorldOptions o = force_options("dst");
  o.drift = {{.parameter = DriftParameter::kRestitution, .low = 0, .high = 0, .every_episodes = 1}};
  const auto drifting = make_world(o);
  drifting->reset(3);
  const std::vector<double> before = poses(*drifting);
  drifting->reset();
  EXPECT_EQ(drift_value(drifting->physics(), o.drift[0]), 0.0);
  const std::vector<double> after = poses(*drifting);
  WorldOptions plain = force_options("dst");
  plain.physics.force.restitution = 0;
  const auto built = make_world(plain);
  built->reset(3);
  EXPECT_EQ(after, poses(*built));
  EXPECT_NE(after, before);
}

TEST(ForceDynamics, RejectsTheGridBackendAndImpossibleParameters) {
  WorldOptions o = force_options("sar");
  o.backend = Backend::kGrid;
  EXPECT_THROW(make_world(o), std::invalid_argument);
  o = force_options("sar");
  o.physics.force.restitution = 1.5;
  EXPECT_THROW(make_world(o), std::invalid_argument);
  o = force_options("sar");
  o.physics.force.friction = -1;
  EXPECT_THROW(make_world(o), std::invalid_argument);
  o = force_options("sar");
  o.physics.force.magnitude_noise = 1.0;
  EXPECT_THROW(make_world(o), std::invalid_argument);
}

}  // namespace
}  // namespace rpb
