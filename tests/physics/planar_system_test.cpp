// The system of discs against closed-form answers: a head-on collision conserves momentum and
// gives the textbook post-collision velocities for the restitution e, an oblique one acts along
// the line of centres only, a free disc slows as v0 e^{-kt} under its friction k, a disc pushed
// by a thrusting one moves with it, and the system replays bit-identically.
#include "rpb/physics/planar_system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rpb::physics {
namespace {

constexpr double kExact = 1e-12;         // m/s: free motion is integrated in closed form
constexpr double kSkinTolerance = 1e-8;  // metres: a contact leaves the discs 1e-9 m apart
constexpr double kTick = 1.0 / 16.0;     // seconds

TEST(PlanarSystem, AHeadOnCollisionConservesMomentumAndReversesTheRelativeVelocityTimesE) {
  // Frictionless discs on the x axis: m1 = 1 kg at x = 0 moving at v1 = 3 m/s, m2 = 2 kg at
  // x = 2 moving at v2 = -0.5 m/s, radii 0.3 and 0.45 m, e = 0.5. They touch when the gap
  // 2 - 0.75 closes at 3.5 m/s: t_c = 1.25 / 3.5 s. Afterwards
  //   v1' = (m1 v1 + m2 v2 - m2 e (v1 - v2)) / (m1 + m2) = (3 - 1 - 3.5) / 3 = -0.5 m/s,
  //   v2' = (m1 v1 + m2 v2 + m1 e (v1 - v2)) / (m1 + m2) = (3 - 1 + 1.75) / 3 = 1.25 m/s.
  PlanarSystem s;
  const double e = 0.5;
  s.add_body({.radius = 0.3, .mass = 1.0, .friction = 0.0, .restitution = e}, {0, 0});
  s.add_body({.radius = 0.45, .mass = 2.0, .friction = 0.0, .restitution = e}, {2, 0});
  s.body(0).velocity = {3, 0};
  s.body(1).velocity = {-0.5, 0};
  const double t = 1.0;  // one call: the contact, then the rest of the second
  EXPECT_EQ(s.advance({}, t), 1);
  EXPECT_EQ(s.contacts(0), 1);
  EXPECT_EQ(s.contacts(1), 1);
  const double v1 = -0.5, v2 = 1.25;
  EXPECT_NEAR(s.body(0).velocity.x, v1, kExact);
  EXPECT_NEAR(s.body(1).velocity.x, v2, kExact);
  EXPECT_NEAR(1.0 * s.body(0).velocity.x + 2.0 * s.body(1).velocity.x, 1.0 * 3 + 2.0 * -0.5, kExact);
  EXPECT_NEAR(s.body(1).velocity.x - s.body(0).velocity.x, -e * (-0.5 - 3), kExact);
  EXPECT_EQ(s.body(0).velocity.y, 0.0);
  EXPECT_EQ(s.body(1).velocity.y, 0.0);
  // Positions: each moved at its old speed until t_c and at its new one after.
  const double tc = 1.25 / 3.5;
  EXPECT_NEAR(s.body(0).position.x, 3 * tc + v1 * (t - tc), kSkinTolerance);
  EXPECT_NEAR(s.body(1).position.x, 2 - 0.5 * tc + v2 * (t - tc), kSkinTolerance);
}

TEST(PlanarSystem, APerfectlyElasticHeadOnCollisionOfEqualMassesSwapsTheVelocities) {
  PlanarSystem s;
  s.add_body({.radius = 0.3, .mass = 1.5, .friction = 0.0, .restitution = 1.0}, {0, 1});
  s.add_body({.radius = 0.3, .mass = 1.5, .friction = 0.0, .restitution = 1.0}, {1, 1});
  s.body(0).velocity = {2, 0};
  for (int i = 0; i < 8; ++i) s.advance({}, kTick);
  EXPECT_NEAR(s.body(0).velocity.x, 0.0, kExact);
  EXPECT_NEAR(s.body(1).velocity.x, 2.0, kExact);
}

TEST(PlanarSystem, AnObliqueCollisionActsAlongTheLineOfCentresOnly) {
  // Disc 1 (1 kg) moves east at 2 m/s along y = 0 towards disc 2 (3 kg) at rest at (1, 0.5);
  // radii sum 0.75 m, so they touch at x = 1 - sqrt(0.75^2 - 0.5^2), normal n = (x - 1, -0.5) / 0.75.
  // The impulse J = (1 + e) (v1 . n) / (1/m1 + 1/m2) along n: v1' = v1 - J n / m1, v2' = J n / m2.
  PlanarSystem s;
  const double e = 0.8, m1 = 1.0, m2 = 3.0;
  s.add_body({.radius = 0.3, .mass = m1, .friction = 0.0, .restitution = e}, {0, 0});
  s.add_body({.radius = 0.45, .mass = m2, .friction = 0.0, .restitution = e}, {1, 0.5});
  s.body(0).velocity = {2, 0};
  s.advance({}, 0.5);
  const double xc = 1 - std::sqrt(0.75 * 0.75 - 0.25);
  const double nx = (xc - 1) / 0.75, ny = -0.5 / 0.75;
  const double vn = 2 * nx;  // v1 . n (negative: approaching)
  const double j = (1 + e) * vn / (1 / m1 + 1 / m2);
  EXPECT_NEAR(s.body(0).velocity.x, 2 - j * nx / m1, kExact);
  EXPECT_NEAR(s.body(0).velocity.y, -j * ny / m1, kExact);
  EXPECT_NEAR(s.body(1).velocity.x, j * nx / m2, kExact);
  EXPECT_NEAR(s.body(1).velocity.y, j * ny / m2, kExact);
  // Momentum in both axes is conserved; disc 1's velocity along the tangent is unchanged.
  EXPECT_NEAR(m1 * s.body(0).velocity.x + m2 * s.body(1).velocity.x, m1 * 2, kExact);
  EXPECT_NEAR(m1 * s.body(0).velocity.y + m2 * s.body(1).velocity.y, 0.0, kExact);
  EXPECT_NEAR(s.body(0).velocity.x * -ny + s.body(0).velocity.y * nx, 2 * -ny, kExact);
}

TEST(PlanarSystem, AFreeDiscSlowsAsV0TimesEToTheMinusKtUnderItsFriction) {
  // No force, friction k = 2 /s, v0 = 3 m/s: v(t) = v0 e^{-kt}, x(t) = v0 (1 - e^{-kt}) / k. The
  // other disc (friction 4 /s) lies far away and never moves.
  PlanarSystem s;
  s.add_body({.radius = 0.3, .mass = 1.0, .friction = 4.0}, {0, 5});
  s.add_body({.radius = 0.45, .mass = 2.0, .friction = 2.0}, {0, 0});
  s.body(1).velocity = {3, 0};
  const double k = 2.0, v0 = 3.0;
  for (int i = 1; i <= 16; ++i) {
    s.advance({}, kTick);
    const double t = i * kTick;
    EXPECT_NEAR(s.body(1).velocity.x, v0 * std::exp(-k * t), kExact);
    EXPECT_NEAR(s.body(1).position.x, v0 * (1 - std::exp(-k * t)) / k, kExact);
  }
  EXPECT_EQ(s.body(0).position.x, 0.0);
  EXPECT_EQ(s.body(0).position.y, 5.0);
  // Below kSleepSpeed it stops.
  for (int i = 0; i < 16 * 10; ++i) s.advance({}, kTick);
  EXPECT_EQ(s.body(1).velocity.x, 0.0);
}

TEST(PlanarSystem, AThrustingDiscPushesAnotherAndBothMoveAsOneAfterTheyTouch) {
  // Disc 1 (1 kg, friction 4 /s) thrusts east with 16 N against disc 2 (2 kg, friction 2 /s) at
  // rest, just touching it. Pushed together, both share F / (m1 + m2) = 16 / 3 m/s^2 and disc 2
  // (the lower friction) runs ahead as soon as the shared acceleration would slow it, so disc 2
  // moves east, never overlaps disc 1, and total momentum grows by at most the impulse F t.
  PlanarSystem s;
  s.add_body({.radius = 0.3, .mass = 1.0, .friction = 4.0, .restitution = 0.5}, {0, 0});
  s.add_body({.radius = 0.45, .mass = 2.0, .friction = 2.0, .restitution = 0.5}, {0.75 + 1e-6, 0});
  const Vec2 thrust{16, 0};
  for (int i = 0; i < 16; ++i) {
    s.advance({&thrust, 1}, kTick);
    const double gap = s.body(1).position.x - s.body(0).position.x;
    EXPECT_GE(gap, 0.75 - kSkinTolerance);
  }
  EXPECT_GT(s.body(1).position.x, 1.0);
  EXPECT_GT(s.body(1).velocity.x, 0.0);
  EXPECT_LE(1.0 * s.body(0).velocity.x + 2.0 * s.body(1).velocity.x, 16.0 * 1.0);
  EXPECT_EQ(s.body(1).position.y, 0.0);
}

// How far from the closed form a push may land. The momentum F t is shared exactly, so the
// velocities are the closed form's to rounding; the positions carry the contact skin (each
// resolved contact leaves the discs about 1e-9 m apart, and disc 2 is pushed on by it at every
// tick): 1.6e-8 m after 16 ticks, measured.
constexpr double kPushGap = 1e-9;                 // metres between the discs at the start
constexpr double kPushVelocityTolerance = 1e-12;  // m/s
constexpr double kPushPositionTolerance = 1e-7;   // metres

TEST(PlanarSystem, TwoDiscsPushedTogetherAccelerateAtThrustOverTheirTotalMass) {
  // Frictionless: disc 1 (1 kg) thrusts east with F = 16 N against disc 2 (2 kg) at rest, just
  // touching it. Pushed together both accelerate at a = F / (m1 + m2) = 16/3 m/s^2, so after
  // T = 1 s (16 ticks) both move at a T = 5.333 m/s and disc 2 has gone a T^2 / 2 = 2.667 m.
  PlanarSystem s;
  s.add_body({.radius = 0.3, .mass = 1.0, .friction = 0.0, .restitution = 0.5}, {0, 0});
  s.add_body({.radius = 0.45, .mass = 2.0, .friction = 0.0, .restitution = 0.5}, {0.75 + kPushGap, 0});
  const Vec2 thrust{16, 0};
  for (int i = 0; i < 16; ++i) s.advance({&thrust, 1}, kTick);
  const double a = 16.0 / 3.0, t = 16 * kTick;
  EXPECT_NEAR(s.body(0).velocity.x, a * t, kPushVelocityTolerance);
  EXPECT_NEAR(s.body(1).velocity.x, a * t, kPushVelocityTolerance);
  EXPECT_NEAR(s.body(1).position.x - (0.75 + kPushGap), a * t * t / 2, kPushPositionTolerance);
  EXPECT_NEAR(s.body(1).position.x - s.body(0).position.x, 0.75, kPushPositionTolerance);
}

TEST(PlanarSystem, TwoDiscsPushedTogetherUnderOneFrictionReachTheClosedFormVelocity) {
  // Both discs under friction k = 2 /s: pushed together, dv/dt = F / (m1 + m2) - k v, so
  // v(T) = F / ((m1 + m2) k) (1 - e^{-kT}) and the distance is F / ((m1 + m2) k) (T - (1 - e^{-kT}) / k):
  // with F = 16 N, m1 + m2 = 3 kg, T = 1 s: 2.306 m/s and 1.514 m.
  PlanarSystem s;
  const double k = 2.0;
  s.add_body({.radius = 0.3, .mass = 1.0, .friction = k, .restitution = 0.5}, {0, 0});
  s.add_body({.radius = 0.45, .mass = 2.0, .friction = k, .restitution = 0.5}, {0.75 + kPushGap, 0});
  const Vec2 thrust{16, 0};
  for (int i = 0; i < 16; ++i) s.advance({&thrust, 1}, kTick);
  const double terminal = 16.0 / (3.0 * k), t = 16 * kTick;
  const double v = terminal * (1 - std::exp(-k * t)), x = terminal * (t - (1 - std::exp(-k * t)) / k);
  EXPECT_NEAR(s.body(0).velocity.x, v, kPushVelocityTolerance);
  EXPECT_NEAR(s.body(1).velocity.x, v, kPushVelocityTolerance);
  EXPECT_NEAR(s.body(1).position.x - (0.75 + kPushGap), x, kPushPositionTolerance);
}

TEST(PlanarSystem, ADiscBouncesOffABoxAsTheSingleDiscDoes) {
  // Frictionless, 2 m/s east at a box face 1 m away (centre to face minus radius 0.3): after the
  // contact the velocity is -e times what it was, as PlanarDisc gives.
  PlanarSystem s;
  s.set_boxes({{1.3, -1, 2, 1}});
  s.add_body({.radius = 0.3, .mass = 1.0, .friction = 0.0, .restitution = 0.5}, {0, 0});
  s.body(0).velocity = {2, 0};
  s.advance({}, 1.0);
  EXPECT_NEAR(s.body(0).velocity.x, -1.0, kExact);
  EXPECT_NEAR(s.body(0).position.x, 1.0 - 1.0 * 0.5, kSkinTolerance);  // 0.5 s out, 0.5 s back at 1 m/s
}

TEST(PlanarSystem, TheSameInputsReplayBitIdentically) {
  auto run = [] {
    PlanarSystem s;
    s.set_boxes({{-3, -3, 3, -2}, {-3, 2, 3, 3}, {-3, -2, -2, 2}, {2, -2, 3, 2}});
    s.add_body({.radius = 0.3, .mass = 1.0, .friction = 4.0, .restitution = 0.5}, {-1, 0});
    s.add_body({.radius = 0.45, .mass = 2.0, .friction = 2.0, .restitution = 0.5}, {0, 0.2});
    s.add_body({.radius = 0.45, .mass = 2.0, .friction = 2.0, .restitution = 0.5}, {1, -0.3});
    std::vector<Vec2> trace;
    for (int i = 0; i < 200; ++i) {
      const Vec2 f{16 * std::cos(0.1 * i), 16 * std::sin(0.07 * i)};
      s.advance({&f, 1}, kTick);
      for (int b = 0; b < s.size(); ++b) trace.push_back(s.body(b).position);
    }
    return trace;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace rpb::physics
