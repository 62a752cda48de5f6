// The free scene of the force dynamics against closed forms (docs/measurements.md, "Accuracy"): free
// flight under thrust and drag, the rebound ratio, a ball rolling down a slope, momentum in a
// collision of balls, a body pressed into a wall, and bit-identical replay. Each tolerance is
// derived from the step h: Bullet's integrator is semi-implicit Euler in single precision.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rpb/physics/scene.h"

namespace rpb::physics {
namespace {

// Single precision: each step rounds a velocity of a few m/s (damping, the thrust's impulse, the
// floor contact's normal) by up to about 16 units of 2^-24 relative, so n steps carry at most
// (n + 1) * 16 * 2^-24 * |v| of rounding.
double float_velocity(int steps, double speed) { return (steps + 1) * 16 * 0x1p-24 * std::max(1.0, speed); }
constexpr double kRebound = 1e-3;  // the bound on |ratio - restitution|
constexpr double kG = 9.81;
constexpr double kWallRebound = 1.0;  // walls rebound fully: the contact's restitution is the body's

SceneSettings free_scene(double h, double drag, double restitution, double gravity = kG) {
  return {.tick_seconds = h,
          .free_agent = true,
          .gravity = gravity,
          .agent_material = {.restitution = restitution},
          .agent_drag = drag};
}

// Bullet's combined rolling friction is r0 f1 + f0 r1: a floor of friction 1 and no rolling
// friction leaves a ball's own rolling friction, and its friction times 1.
void add_flat_floor(Scene& scene) { scene.add_floor_box({0, 0, -0.25}, {10, 10, 0.25}, {.friction = 1}); }

TEST(FreeScene, FreeFlightUnderThrustAndDragEndsEachStepAtTheClosedFormVelocity) {
  // dv/dt = F/m - k v from v0: v(t) = v0 e^{-kt} + (F/(mk)) (1 - e^{-kt}), x(t) its integral.
  // Semi-implicit Euler moves by h v(t_n) each step, so the position lags the integral by
  // sum_n (h v(t_n) - int v) = (h / 2) (v(T) - v(0)) plus the trapezoid rule's next term, at most
  // h^2 int |v''| / 12 = h^2 k |v0 - F/(mk)| (1 - e^{-kT}) / 12, which the 2 h^2 |F| / m allowed
  // here exceeds for every case below (it also covers the float rounding of positions).
  for (const double h : {1.0 / 16, 1.0 / 32, 1.0 / 64}) {
    const double k = 4.0, m = 1.0, fx = 16.0, fy = -8.0, v0x = 3.0, v0y = 2.0;
    Scene scene(free_scene(h, k, 0.5));
    add_flat_floor(scene);
    scene.place_agent({-5, 5, 0.3});
    scene.set_agent_velocity({v0x, v0y, 0});
    const int steps = static_cast<int>(std::lround(1.0 / h));
    for (int n = 1; n <= steps; ++n) {
      scene.set_agent_force({fx, fy, 0});
      scene.step();
      const double t = n * h, e = std::exp(-k * t);
      const BodyState a = scene.agent();
      const double vx = v0x * e + fx / (m * k) * (1 - e), vy = v0y * e + fy / (m * k) * (1 - e);
      EXPECT_NEAR(a.velocity.x, vx, float_velocity(n, vx)) << h << " step " << n;
      EXPECT_NEAR(a.velocity.y, vy, float_velocity(n, vy)) << h << " step " << n;
    }
    const double e = std::exp(-k), ax = fx / (m * k), ay = fy / (m * k);
    const double x = -5 + ax + (v0x - ax) * (1 - e) / k, y = 5 + ay + (v0y - ay) * (1 - e) / k;
    const double dvx = (v0x * e + ax * (1 - e)) - v0x, dvy = (v0y * e + ay * (1 - e)) - v0y;
    const BodyState a = scene.agent();
    EXPECT_NEAR(a.position.x, x, h / 2 * std::abs(dvx) + 2 * h * h * std::abs(fx)) << h;
    EXPECT_NEAR(a.position.y, y, h / 2 * std::abs(dvy) + 2 * h * h * std::abs(fy)) << h;
    EXPECT_NEAR(a.position.z, 0.3, 0.01) << h;  // on the floor
  }
}

// The agent slides at `speed` towards a wall (face at x = 1) from x0: the ratio of its normal
// speed after the bounce to its speed before.
double rebound_ratio(double h, double speed, double x0, double restitution) {
  Scene scene(free_scene(h, 0.0, restitution));
  add_flat_floor(scene);
  scene.add_solid_box({1.5, 0, 0.5}, {0.5, 5, 0.5}, {.restitution = kWallRebound});
  scene.place_agent({x0, 0, 0.3});
  scene.set_agent_velocity({speed, 0, 0});
  for (int i = 0; i < 100000 && scene.agent().velocity.x > 0; ++i) scene.step();
  return -scene.agent().velocity.x / speed;
}

TEST(FreeScene, TheReboundRatioEqualsTheRestitutionAtEverySpeedAndStep) {
  for (const double h : {1.0 / 16, 1.0 / 32, 1.0 / 64})
    for (const double speed : {0.1, 0.3, 1.0, 2.5, 4.0, 6.0})
      for (const double phase : {0.0, 0.13, 0.37, 0.61, 0.89})  // where in a step the contact falls
        for (const double e : {0.0, 0.5, 0.9}) {
          const double x0 = 0.7 - 3 * speed * h - phase * speed * h;  // three steps and a fraction away
          EXPECT_NEAR(rebound_ratio(h, speed, x0, e), e, kRebound)
              << "h " << h << " speed " << speed << " phase " << phase << " e " << e;
        }
}

TEST(FreeScene, ABounceUnderThrustLeavesTheMotionAlongTheWallAtItsClosedForm) {
  // The case the planar engine got wrong: v0 = (3, 2) m/s, 16 N at 30 degrees for 0.5 s, then
  // none, drag 4 /s, a wall's face at x = 1 m (the centre stops at 0.7), restitution 0.5. The wall
  // is frictionless, so however often and wherever the agent bounces, its motion along the wall
  // (y) is the closed form's, within the position lag (h/2) |dv_y|; across it (x) the agent never
  // sinks into the wall by more than one step's travel at its speed, and it bounces (v_x changes
  // sign): the closed form brings the centre to 0.7 m at 0.225 s; Bullet finds the overlap at the
  // start of the next step and resolves it within that step, so by 0.225 s + 2 h.
  for (const double h : {1.0 / 16, 1.0 / 32, 1.0 / 64}) {
    const double k = 4.0, f = 16.0, angle = 3.141592653589793 / 6, v0x = 3.0, v0y = 2.0;
    Scene scene(free_scene(h, k, 0.5));
    add_flat_floor(scene);
    scene.add_solid_box({1.5, 0, 0.5}, {0.5, 5, 0.5}, {.restitution = kWallRebound});
    scene.place_agent({0, 0, 0.3});
    scene.set_agent_velocity({v0x, v0y, 0});
    const int steps = static_cast<int>(std::lround(1.0 / h)), thrust_steps = steps / 2;
    bool bounced = false;
    double deepest = 0;
    for (int n = 1; n <= steps; ++n) {
      if (n <= thrust_steps) scene.set_agent_force({f * std::cos(angle), f * std::sin(angle), 0});
      scene.step();
      const BodyState a = scene.agent();
      if (a.velocity.x < 0 && n * h <= 0.225 + 2 * h) bounced = true;
      deepest = std::max(deepest, a.position.x - 0.7);
    }
    // y: dv/dt = F_y - k v for 0.5 s, then dv/dt = -k v.
    const double fy = f * std::sin(angle), e1 = std::exp(-k * 0.5);
    const double v1 = v0y * e1 + fy / k * (1 - e1);
    const double y1 = fy / k * 0.5 + (v0y - fy / k) * (1 - e1) / k;
    const double y = y1 + v1 * (1 - e1) / k, vy = v1 * e1;
    const BodyState a = scene.agent();
    EXPECT_NEAR(a.velocity.y, vy, float_velocity(steps, 4)) << h;
    EXPECT_NEAR(a.position.y, y, h / 2 * (std::abs(v1 - v0y) + std::abs(vy - v1)) + 2 * h * h * f) << h;
    EXPECT_TRUE(bounced) << h;
    EXPECT_LE(deepest, 5.0 * h) << h;  // the agent is slower than 5 m/s throughout
  }
}

TEST(FreeScene, AHitOnABoxsEdgeReboundsAlongTheLineThroughTheEdge) {
  // A box's vertical edge is where the sphere-box contact turns from one face's normal to the
  // other's. Aimed at the edge along the diagonal, the agent meets it head on whatever its
  // penetration when the contact is found: the normal is the diagonal, so the bounce reverses the
  // velocity times e and adds nothing across it (the frictionless contact's only impulse is along
  // the normal). Aimed beside the edge, at a face, it meets that face alone: the motion along the
  // face is kept. Both within the rebound bound, relative to the speed.
  for (const double h : {1.0 / 16, 1.0 / 32, 1.0 / 64})
    for (const double speed : {0.3, 1.0, 4.0})
      for (const double e : {0.0, 0.5, 0.9}) {
        Scene scene(free_scene(h, 0.0, e));
        add_flat_floor(scene);
        scene.add_solid_box({1.5, 1.5, 0.5}, {0.5, 0.5, 0.5}, {.restitution = kWallRebound});
        const double s = speed / std::sqrt(2.0);
        scene.place_agent({0, 0, 0.3});  // the edge at (1, 1) lies on the line x = y
        scene.set_agent_velocity({s, s, 0});
        for (int i = 0; i < 100000 && scene.agent().velocity.x > 0; ++i) scene.step();
        const BodyState a = scene.agent();
        EXPECT_NEAR(a.velocity.x, -e * s, kRebound * speed) << h << " " << speed << " " << e;
        EXPECT_NEAR(a.velocity.y, -e * s, kRebound * speed) << h << " " << speed << " " << e;

        Scene face(free_scene(h, 0.0, e));
        add_flat_floor(face);
        face.add_solid_box({1.5, 1.5, 0.5}, {0.5, 0.5, 0.5}, {.restitution = kWallRebound});
        face.place_agent({0, 1.2, 0.3});  // moving east at y 1.2: the west face, 0.2 m from the edge
        face.set_agent_velocity({speed, 0.25 * speed, 0});
        for (int i = 0; i < 100000 && face.agent().velocity.x > 0; ++i) face.step();
        EXPECT_NEAR(face.agent().velocity.x, -e * speed, kRebound * speed) << h << " " << speed << " " << e;
        EXPECT_NEAR(face.agent().velocity.y, 0.25 * speed, kRebound * speed) << h << " " << speed << " " << e;
      }
}

TEST(FreeScene, ABodyPressedIntoAWallComesToRestAgainstIt) {
  // 16 N into the wall for 4 s under drag 4 /s: the agent ends at rest against the face, its
  // centre one radius away, within the split impulse's residual penetration (well under 1 mm).
  for (const double h : {1.0 / 16, 1.0 / 32, 1.0 / 64}) {
    Scene scene(free_scene(h, 4.0, 0.5));
    add_flat_floor(scene);
    scene.add_solid_box({1.5, 0, 0.5}, {0.5, 5, 0.5}, {.restitution = kWallRebound});
    scene.place_agent({0, 0, 0.3});
    Contacts last;
    for (int i = 0; i < static_cast<int>(4 / h); ++i) {
      scene.set_agent_force({16, 0, 0});
      last = scene.step();
    }
    const BodyState a = scene.agent();
    EXPECT_TRUE(last.solid) << h;
    EXPECT_NEAR(a.velocity.x, 0.0, 16 * h) << h;  // one step's push, cancelled by the contact
    EXPECT_NEAR(a.position.x, 1.0 - 0.3, 1e-3) << h;
  }
}

TEST(FreeScene, ABallRollingWithoutSlippingDownASlopeAcceleratesAtFiveSeventhsGSinTheta) {
  // A solid sphere rolling without slipping down an incline of angle theta: a = (5/7) g sin(theta)
  // along the slope (I = (2/5) m r^2), and v = omega r. Semi-implicit Euler gives the velocity
  // exactly at each step end (constant acceleration) and leads the distance a t^2 / 2 by a h t / 2.
  // Placed touching the plane but not overlapping it, the ball falls freely for its first step
  // (Bullet processes only overlapping contacts): it gains g h sin(theta) along the slope where
  // rolling gains (5/7) of it, and the friction turns the (2/7) g h sin(theta) of sliding into
  // rolling at 5/7 of it: up to (2/7) g h sin(theta) more speed, and that times t more distance.
  for (const double degrees : {5.0, 10.0, 20.0}) {
    const double theta = degrees * 3.141592653589793 / 180, h = 1.0 / 32, r = 0.45;
    Scene scene(free_scene(h, 0.0, 0.0));
    // A plane through the origin falling towards +x: z = -x tan(theta).
    const double t = std::tan(theta);
    const std::vector<Vec3> v{{-20, -20, 20 * t}, {20, -20, -20 * t}, {20, 20, -20 * t}, {-20, 20, 20 * t}};
    const std::vector<int> tri{0, 1, 2, 0, 2, 3};
    scene.add_floor_mesh(v, tri, {.friction = 1});
    const int ball = scene.add_ball({.radius = r, .mass = 2, .material = {.friction = 0.8}});
    scene.place_agent({-15, 15, 20 * t + 0.3});  // out of the way
    // Centre one radius above the plane along its normal (sin theta, 0, cos theta), inside one
    // triangle (away from the diagonal edge between the two).
    const double y0 = -8;
    scene.place_ball(ball, {r * std::sin(theta), y0, r * std::cos(theta)});
    const double a = 5.0 / 7.0 * kG * std::sin(theta);
    const int steps = 32;
    for (int i = 0; i < steps; ++i) scene.step();
    const BodyState b = scene.ball(ball);
    const double time = steps * h;
    const double speed = std::hypot(b.velocity.x, b.velocity.z);
    const double start = 2.0 / 7.0 * kG * h * std::sin(theta);
    EXPECT_NEAR(speed, a * time, start) << degrees;
    EXPECT_NEAR(std::abs(b.angular_velocity.y) * r, speed, 1e-3 * speed) << degrees;
    const double along = (b.position.x - r * std::sin(theta)) / std::cos(theta);
    EXPECT_NEAR(along, a * time * time / 2, a * h * time / 2 + start * time) << degrees;
  }
}

TEST(FreeScene, ACollisionOfTwoBallsConservesMomentumAndReversesTheRelativeVelocityTimesE) {
  // Two balls on a frictionless floor, head on along x: momentum m1 v1 + m2 v2 is conserved and
  // the relative velocity after is -e times before (e = 0.5 x 1.0, the product of the materials).
  // Both balls rest on the floor at the same height, so the line of centres is level and the whole
  // impulse stays horizontal: what remains is float rounding, each step rounding each velocity by
  // up to 16 units of 2^-24 relative (float_velocity), so after n steps the momentum is within
  // (n + 1) 16 2^-24 of m1 |v1| + m2 |v2|, and so is the sideways velocity of |v1|.
  Scene scene(free_scene(1.0 / 32, 0.0, 0.0));
  add_flat_floor(scene);
  const double m1 = 2, m2 = 3, v1 = 3, v2 = -1;
  const int a = scene.add_ball({.radius = 0.4, .mass = m1, .material = {.restitution = 0.5}});
  const int b = scene.add_ball({.radius = 0.4, .mass = m2, .material = {.restitution = 1.0}});
  scene.place_agent({0, 20, 0.3});
  scene.place_ball(a, {-2, 0, 0.4});
  scene.place_ball(b, {2, 0, 0.4});
  scene.set_ball_horizontal_velocity(a, v1, 0);
  scene.set_ball_horizontal_velocity(b, v2, 0);
  const int steps = 64;
  for (int i = 0; i < steps; ++i) scene.step();
  const double u1 = scene.ball(a).velocity.x, u2 = scene.ball(b).velocity.x;
  const double scale = m1 * std::abs(v1) + m2 * std::abs(v2);
  EXPECT_NEAR(m1 * u1 + m2 * u2, m1 * v1 + m2 * v2, float_velocity(steps, 1) * scale);
  EXPECT_NEAR(u2 - u1, -0.5 * (v2 - v1), kRebound * std::abs(v2 - v1));
  EXPECT_NEAR(scene.ball(a).velocity.y, 0.0, float_velocity(steps, 1) * std::abs(v1));
}

// A random walk of thrusts among walls with two balls: every pose, bit for bit.
std::vector<double> walk(Scene& scene, int a, int b) {
  scene.place_agent({0, 0, 0.3});
  scene.place_ball(a, {1, 0.2, 0.45});
  scene.place_ball(b, {-1, -0.5, 0.45});
  std::vector<double> out;
  unsigned x = 12345;
  for (int i = 0; i < 2000; ++i) {
    x = x * 1103515245u + 12345u;
    const double angle = (x >> 8) * 6.283185307179586 / (1u << 24);
    scene.set_agent_force({16 * std::cos(angle), 16 * std::sin(angle), 0});
    scene.step();
    for (const BodyState& s : {scene.agent(), scene.ball(a), scene.ball(b)})
      out.insert(out.end(), {s.position.x, s.position.y, s.position.z, s.orientation.w, s.velocity.x});
  }
  return out;
}

TEST(FreeScene, PlacingTheBodiesReplaysBitIdentically) {
  auto build = [](Scene& scene, int& a, int& b) {
    add_flat_floor(scene);
    scene.add_solid_box({3.5, 0, 0.5}, {0.5, 4, 0.5}, {.restitution = 1});
    scene.add_solid_box({-3.5, 0, 0.5}, {0.5, 4, 0.5}, {.restitution = 1});
    scene.add_solid_box({0, 3.5, 0.5}, {4, 0.5, 0.5}, {.restitution = 1});
    scene.add_solid_box({0, -3.5, 0.5}, {4, 0.5, 0.5}, {.restitution = 1});
    a = scene.add_ball({.material = {.friction = 0.8, .restitution = 0.5}, .drag = 2});
    b = scene.add_ball({.material = {.friction = 0.8, .restitution = 0.5}, .drag = 2});
  };
  Scene fresh(free_scene(1.0 / 32, 4, 0.5)), reused(free_scene(1.0 / 32, 4, 0.5));
  int fa = 0, fb = 0, ra = 0, rb = 0;
  build(fresh, fa, fb);
  build(reused, ra, rb);
  const std::vector<double> first = walk(reused, ra, rb);
  walk(reused, ra, rb);
  EXPECT_EQ(walk(fresh, fa, fb), first);
  EXPECT_EQ(walk(reused, ra, rb), first);
}

}  // namespace
}  // namespace rpb::physics
