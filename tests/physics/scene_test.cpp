// The Bullet scene against closed-form motion and contact geometry.
#include "rpb/physics/scene.h"

#include <gtest/gtest.h>

namespace rpb::physics {
namespace {

constexpr double kFloatTolerance = 1e-5;    // metres: Bullet runs in single precision
constexpr double kContactTolerance = 0.03;  // metres: solver slop at a resting contact

TEST(Scene, FreeAgentMovesAtConstantVelocity) {
  Scene scene;
  scene.place_agent({0, 0, 0});
  const double dt = scene.settings().tick_seconds;
  for (int i = 0; i < 16; ++i) {
    scene.set_agent_velocity({2.0, -1.0, 0});
    scene.step();
  }
  const Vec3 p = scene.agent_position();
  EXPECT_NEAR(p.x, 2.0 * 16 * dt, kFloatTolerance);
  EXPECT_NEAR(p.y, -1.0 * 16 * dt, kFloatTolerance);
  EXPECT_NEAR(p.z, scene.settings().agent_radius, kFloatTolerance);
}

TEST(Scene, SolidBoxStopsTheAgentAtItsFace) {
  Scene scene;
  scene.add_solid_box({2.5, 0, 0.5}, {0.5, 0.5, 0.5});  // face at x = 2
  scene.place_agent({0, 0, 0});
  for (int i = 0; i < 40; ++i) {
    scene.set_agent_velocity({2.0, 0, 0});
    scene.step();
  }
  EXPECT_NEAR(scene.agent_position().x, 2.0 - scene.settings().agent_radius, kContactTolerance);
  EXPECT_NEAR(scene.agent_position().y, 0.0, kFloatTolerance);
}

TEST(Scene, SensorReportsOverlapOnlyWithinTheSumOfRadii) {
  Scene scene;
  const double reach = scene.settings().agent_radius + scene.settings().sensor_radius;  // 0.65 m
  const int near = scene.add_sensor({reach - 0.05, 0, 0.3}, false);
  const int far = scene.add_sensor({0, reach + 0.05, 0.3}, true);
  scene.place_agent({0, 0, 0});
  EXPECT_EQ(scene.touching().sensors, std::uint64_t{1} << near);
  scene.move_sensor(far, {0, reach - 0.05, 0.3});
  EXPECT_EQ(scene.touching().sensors, (std::uint64_t{1} << near) | (std::uint64_t{1} << far));
  scene.move_sensor(far, {0, 3, 0.3});
  EXPECT_EQ(scene.touching().sensors, std::uint64_t{1} << near);
}

TEST(Scene, SensorsDoNotPushTheAgent) {
  Scene scene;
  scene.add_sensor({1, 0, 0.3}, false);
  scene.place_agent({0, 0, 0});
  for (int i = 0; i < 16; ++i) {
    scene.set_agent_velocity({1.0, 0, 0});
    scene.step();
  }
  EXPECT_NEAR(scene.agent_position().x, 16 * scene.settings().tick_seconds, kFloatTolerance);
}

// Drives the agent into a corner and back, returning every position bit for bit.
std::vector<Vec3> corner_run(Scene& scene) {
  std::vector<Vec3> trace;
  scene.place_agent({0, 0, 0});
  for (int i = 0; i < 60; ++i) {
    scene.set_agent_velocity({i < 30 ? 3.0 : -2.0, i < 30 ? 2.0 : -1.0, 0});
    scene.step();
    trace.push_back(scene.agent_position());
  }
  return trace;
}

TEST(Scene, PlacingTheAgentReplaysBitIdentically) {
  auto build = [] {
    Scene scene;
    scene.add_solid_box({2.5, 0, 0.5}, {0.5, 2, 0.5});
    scene.add_solid_box({0, 2.5, 0.5}, {2, 0.5, 0.5});
    scene.add_sensor({1, 1, 0.3}, true);
    return scene;
  };
  Scene fresh = build();
  Scene reused = build();
  corner_run(reused);
  corner_run(reused);
  EXPECT_EQ(corner_run(fresh), corner_run(reused));
}

}  // namespace
}  // namespace rpb::physics
