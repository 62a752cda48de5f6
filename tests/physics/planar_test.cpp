// The force dynamics' disc against closed-form motion: constant thrust under linear friction,
// uniform acceleration, coasting, and rebounds off faces and corners with restitution.
#include "rpb/physics/planar.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rpb::physics {
namespace {

constexpr double kExact = 1e-12;         // relative: the motion between contacts is integrated in closed form
constexpr double kSkinTolerance = 1e-8;  // metres: a contact leaves the disc 1e-9 m off the box
constexpr double kTick = 1.0 / 16.0;     // seconds

// Advances `ticks` ticks of kTick under `force`.
void run(PlanarDisc& disc, Vec2 force, int ticks) {
  for (int i = 0; i < ticks; ++i) disc.advance(force, kTick);
}

TEST(PlanarDisc, ConstantThrustUnderLinearFrictionReachesTheAnalyticVelocityAndDistance) {
  // m dv/dt = F - m k v from rest: v(T) = F/(m k) (1 - e^{-kT}), x(T) = F/(m k) (T - (1 - e^{-kT}) / k).
  const double force = 12.0, mass = 2.0, k = 3.0;
  PlanarDisc disc({.mass = mass, .friction = k});
  disc.place({1.0, -2.0});
  run(disc, {force, 0}, 40);
  const double t = 40 * kTick, terminal = force / (mass * k);
  const double v = terminal * (1 - std::exp(-k * t));
  const double x = terminal * (t - (1 - std::exp(-k * t)) / k);
  EXPECT_NEAR(disc.velocity().x, v, kExact * v);
  EXPECT_NEAR(disc.position().x - 1.0, x, kExact * x);
  EXPECT_EQ(disc.velocity().y, 0.0);
  EXPECT_EQ(disc.position().y, -2.0);
  // Long enough, the speed is the terminal F / (m k) = 2 m/s.
  run(disc, {force, 0}, 400);
  EXPECT_NEAR(disc.velocity().x, terminal, 1e-9);
}

TEST(PlanarDisc, WithoutFrictionThrustIsUniformAcceleration) {
  PlanarDisc disc({.mass = 4.0, .friction = 0.0});
  disc.place({0, 0});
  run(disc, {0, -8.0}, 16);  // a = -2 m/s^2 for 1 s
  EXPECT_NEAR(disc.velocity().y, -2.0, kExact);
  EXPECT_NEAR(disc.position().y, -1.0, kExact);
}

TEST(PlanarDisc, CoastingStopsAtTheInitialSpeedOverTheFrictionRate) {
  PlanarDisc disc({.friction = 2.0});
  disc.place({0, 0});
  disc.set_velocity({3.0, 4.0});
  run(disc, {}, 16);  // 1 s: the distance is v0 (1 - e^{-k}) / k
  const double travelled = 5.0 * (1 - std::exp(-2.0)) / 2.0;
  EXPECT_NEAR(std::hypot(disc.position().x, disc.position().y), travelled, kExact * travelled);
  EXPECT_NEAR(disc.velocity().x, 3.0 * std::exp(-2.0), kExact);
}

TEST(PlanarDisc, HeadOnRestitutionAgainstAWallGivesTheAnalyticRebound) {
  // A disc of radius 0.3 coasting at 3 m/s towards a face at x = 2, without friction: it touches
  // at x = 1.7 after 1.7 / 3 s and comes back at e * 3 m/s.
  const double e = 0.6;
  PlanarDisc disc({.radius = 0.3, .friction = 0.0, .restitution = e});
  disc.add_box({2.0, -1.0, 3.0, 1.0});
  disc.place({0, 0});
  disc.set_velocity({3.0, 0});
  EXPECT_EQ(disc.advance({}, 1.0), 1);
  const double contact = 1.7 / 3.0;
  EXPECT_NEAR(disc.velocity().x, -e * 3.0, kExact);
  EXPECT_NEAR(disc.position().x, 1.7 - e * 3.0 * (1.0 - contact), kSkinTolerance);
  EXPECT_EQ(disc.position().y, 0.0);
}

TEST(PlanarDisc, ObliqueReboundReversesOnlyTheNormalVelocity) {
  PlanarDisc disc({.radius = 0.3, .friction = 0.0, .restitution = 0.5});
  disc.add_box({-5.0, 2.0, 5.0, 3.0});  // a ceiling with its face at y = 2
  disc.place({0, 0});
  disc.set_velocity({1.0, 2.0});
  disc.advance({}, 1.5);  // touches at y = 1.7 after 0.85 s
  EXPECT_NEAR(disc.velocity().x, 1.0, kExact);
  EXPECT_NEAR(disc.velocity().y, -1.0, kExact);
  EXPECT_NEAR(disc.position().x, 1.5, kExact);
  EXPECT_NEAR(disc.position().y, 1.7 - 1.0 * (1.5 - 0.85), kSkinTolerance);
}

TEST(PlanarDisc, AHitOnACornerReboundsAlongTheCornersNormal) {
  // Along the diagonal onto the corner (1, 1) of a box: contact where the centre is 0.3 m from the
  // corner, normal (-1, -1) / sqrt 2; with restitution 1 the velocity is reversed.
  PlanarDisc disc({.radius = 0.3, .friction = 0.0, .restitution = 1.0});
  disc.add_box({1.0, 1.0, 2.0, 2.0});
  disc.place({0, 0});
  disc.set_velocity({1.0, 1.0});
  const double to_contact = 1.0 - 0.3 / std::sqrt(2.0);  // in x, at 1 m/s: seconds
  disc.advance({}, to_contact + 0.5);
  EXPECT_NEAR(disc.velocity().x, -1.0, 1e-9);
  EXPECT_NEAR(disc.velocity().y, -1.0, 1e-9);
  EXPECT_NEAR(disc.position().x, to_contact - 0.5, kSkinTolerance);
}

TEST(PlanarDisc, ThrustIntoAWallWithoutReboundRestsAgainstIt) {
  PlanarDisc disc({.radius = 0.3, .friction = 1.0, .restitution = 0.0});
  disc.add_box({1.0, -100.0, 2.0, 100.0});  // long enough that the disc never slides off its end
  disc.place({0, 0});
  run(disc, {10.0, 1.0}, 64);
  EXPECT_NEAR(disc.position().x, 0.7, kSkinTolerance);
  EXPECT_LE(disc.position().x, 0.7);
  EXPECT_NEAR(disc.velocity().x, 0.0, 1e-9);
  // Along the wall the thrust of 1 N still works against friction alone: v -> 1 m/s.
  EXPECT_NEAR(disc.velocity().y, 1.0 * (1 - std::exp(-4.0)), 1e-9);
}

TEST(PlanarDisc, AWaterCurrentCarriesACoastingDiscAtItsOwnVelocity) {
  // Friction acts on the velocity relative to the water: dv/dt = k (c - v); from rest
  // v(T) = c (1 - e^{-kT}), x(T) = c (T - (1 - e^{-kT}) / k).
  const double k = 2.0, c = 0.5;
  PlanarDisc disc({.friction = k});
  disc.place({0, 0});
  for (int i = 0; i < 32; ++i) disc.advance({}, kTick, {c, 0});
  const double t = 2.0;
  EXPECT_NEAR(disc.velocity().x, c * (1 - std::exp(-k * t)), kExact);
  EXPECT_NEAR(disc.position().x, c * (t - (1 - std::exp(-k * t)) / k), kExact);
}

}  // namespace
}  // namespace rpb::physics
