// A Bullet rigid-body scene: one agent among static solids, a floor, sensor volumes and dynamic
// balls. It serves both dynamics of the physical backend (docs/physics.md, "The Bullet backend").
//
// `Scene` owns every Bullet object (through an opaque implementation; Bullet never appears in
// this header). A tick is one fixed Bullet step of `tick_seconds` (never Bullet's variable-rate
// accumulator); deterministic pair ordering is on; placing bodies restores a state that replays
// bit-identically.
// - The servo scene (`SceneSettings::free_agent` false): no gravity; the agent is a dynamic sphere
//   locked to the plane z = agent_radius that never turns, whose velocity a controller sets every
//   tick; solids are static boxes that stop it by contact; sensors are spheres without contact
//   response (Bullet "ghost" volumes) that report overlap and may be moved kinematically. Only
//   pairs that involve the agent are tested.
// - The free scene (`free_agent` true, the force dynamics): gravity pulls the agent, a free rigid
//   body, onto the floor (static boxes or a triangle mesh, which may slope); a thrust force acts
//   on it every tick; its drag is Bullet's linear damping; every body's restitution and friction
//   come from its Material, combined by product at a contact as Bullet does; the solver settings
//   make the rebound ratio equal the combined restitution (no restitution threshold, split impulse
//   always, no speculative contacts). Balls are dynamic spheres that roll on the floor (debris) or
//   whose horizontal velocity a controller sets (pursuers).
//
// Units: metres, seconds, kilograms, newtons. Axes: x east, y north, z up.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

namespace rpb::physics {

/// A 3D vector in metres (or metres per second for velocities, newtons for forces).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  bool operator==(const Vec3&) const = default;
};

/// A unit quaternion (w, x, y, z): a body's orientation.
struct Quat {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  bool operator==(const Quat&) const = default;
};

/// What a body's surface is made of. At a contact Bullet multiplies the two bodies' values.
struct Material {
  double friction = 0.0;          ///< Coulomb friction coefficient (dimensionless, >= 0).
  double rolling_friction = 0.0;  ///< Rolling resistance, metres (torque over normal force, >= 0).
  double restitution = 0.0;       ///< Normal speed after a contact over before, in [0, 1].
  bool operator==(const Material&) const = default;
};

/// Physical constants of a scene; defaults are the ones documented in docs/physics.md.
struct SceneSettings {
  double tick_seconds = 1.0 / 16.0;  ///< Length of one physics tick, seconds.
  double agent_radius = 0.3;         ///< Radius of the agent sphere, metres.
  double agent_mass = 1.0;           ///< Mass of the agent, kilograms.
  double sensor_radius = 0.35;       ///< Radius of every sensor sphere, metres.
  /// The free scene of the force dynamics (see the file's comment); false: the servo scene.
  bool free_agent = false;
  double gravity = 9.81;    ///< Free scene: the downward acceleration of gravity, m/s^2.
  Material agent_material;  ///< Free scene: the agent's surface.
  double agent_drag = 0.0;  ///< Free scene: the agent's linear drag rate k, 1/s (dv/dt = -k v).
  bool continuous = false;  ///< Free scene: continuous collision detection for the agent.
};

/// Largest number of sensors a scene can hold (contacts are reported as a 64-bit mask).
inline constexpr int kMaxSensors = 64;
/// Largest number of balls a scene can hold (contacts are reported as a 64-bit mask).
inline constexpr int kMaxBalls = 64;

/// What a ball is: its size, mass, surface and drag.
struct BallSettings {
  double radius = 0.45;  ///< Metres (> 0).
  double mass = 2.0;     ///< Kilograms (> 0).
  Material material;     ///< Its surface.
  double drag = 0.0;     ///< Linear and angular drag rate, 1/s: v and the spin both decay as e^{-drag t}.
  bool operator==(const BallSettings&) const = default;
};

/// A ball's (or the agent's) state: pose and velocities.
struct BodyState {
  Vec3 position;          ///< Centre, metres.
  Quat orientation;       ///< Orientation.
  Vec3 velocity;          ///< m/s.
  Vec3 angular_velocity;  ///< rad/s.
};

/// What the agent touched at the start of a tick.
struct Contacts {
  std::uint64_t sensors = 0;  ///< Bit i: sensor i overlaps the agent.
  std::uint64_t balls = 0;    ///< Bit i: ball i touches the agent.
  bool solid = false;         ///< The agent touches a solid (not the floor).
};

/// One agent, static solids, a floor, sensor spheres and balls in a Bullet dynamics world.
class Scene {
 public:
  /// Builds an empty scene.
  explicit Scene(const SceneSettings& settings = {});
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Adds a static box that stops the agent and the balls; `half_extents` in metres.
  void add_solid_box(Vec3 center, Vec3 half_extents, const Material& material = {});

  /// Free scene: adds a static box of floor (touching it is no contact with a solid).
  void add_floor_box(Vec3 center, Vec3 half_extents, const Material& material = {});

  /// Free scene: adds a static flat floor, the plane z = `height` (Bullet's plane shape: a sphere's
  /// contact with it is found in closed form, not by a convex search).
  void add_floor_plane(double height, const Material& material = {});

  /// Free scene: adds a static floor of triangles (`indices` holds three vertex indices per
  /// triangle, counter-clockwise seen from above).
  void add_floor_mesh(std::span<const Vec3> vertices, std::span<const int> indices,
                      const Material& material = {});

  /// Adds a sensor sphere and returns its index (0, 1, 2, ... in order of addition).
  /// A `kinematic` sensor may be moved with `move_sensor`; at most kMaxSensors sensors.
  int add_sensor(Vec3 center, bool kinematic);

  /// Moves a kinematic sensor to `center` (takes effect for the next contact test).
  void move_sensor(int sensor, Vec3 center);

  /// Free scene: adds a ball, away from everything until `place_ball`; returns its index (0, 1, ...).
  /// At most kMaxBalls.
  int add_ball(const BallSettings& ball);

  /// Puts ball `ball` at rest at `position` (its orientation the identity) and forgets its contact
  /// history, or, with `present` false, takes it out of the simulation until placed again.
  void place_ball(int ball, Vec3 position, bool present = true);

  /// Changes a ball's mass, surface and drag (drift); its motion is kept.
  void set_ball(int ball, const BallSettings& settings);

  /// Sets ball `ball`'s horizontal velocity (m/s) for the next tick, keeping its vertical one.
  void set_ball_horizontal_velocity(int ball, double vx, double vy);

  /// Free scene: a force (newtons) acting on ball `ball`'s centre during the next tick only, with
  /// the drag correction of `set_agent_force`.
  void set_ball_force(int ball, Vec3 force);

  /// Ball `ball`'s state.
  BodyState ball(int ball) const;

  /// Ball `ball`'s centre, metres (cheaper than its whole state).
  Vec3 ball_position(int ball) const;

  /// Puts the agent at rest at `position` and forgets all contact history, so that what follows
  /// replays bit-identically whatever happened before.
  void place_agent(Vec3 position);

  /// Sets the agent's linear velocity (m/s) for the next tick; in the servo scene z is ignored.
  void set_agent_velocity(Vec3 velocity);

  /// Free scene: the thrust (newtons) acting on the agent's centre during the next tick only. It
  /// is applied scaled by (1 - e^{-kh}) / (kh) (k the drag, h the tick), so that a tick in free
  /// flight ends exactly at the closed-form velocity of dv/dt = F/m - k v (docs/physics.md).
  void set_agent_force(Vec3 force);

  /// Free scene: changes the agent's mass, surface and drag (drift); its motion is kept.
  void set_agent(double mass, const Material& material, double drag);

  /// Free scene: turns the agent's continuous collision detection on or off (SceneSettings::
  /// continuous); its motion is kept.
  void set_agent_continuous(bool on);

  /// The agent's centre, metres.
  Vec3 agent_position() const;

  /// The agent's state.
  BodyState agent() const;

  /// The agent's velocity, m/s (cheaper than its whole state).
  Vec3 agent_velocity() const;

  /// Advances exactly one tick. Returns what the agent touched at the poses the tick started from
  /// (Bullet detects contacts before it integrates).
  Contacts step();

  /// Runs contact detection at the current poses and returns what the agent touches.
  Contacts touching();

  /// The settings the scene was built with.
  const SceneSettings& settings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rpb::physics
