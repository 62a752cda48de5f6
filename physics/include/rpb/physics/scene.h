// A Bullet rigid-body scene for one agent among static solids and sensor volumes.
//
// `Scene` owns every Bullet object (through an opaque implementation; Bullet never appears in
// this header). The agent is a dynamic sphere locked to the ground plane; solids are static boxes
// that stop it by contact; sensors are spheres without contact response (Bullet "ghost" volumes)
// that report overlap with the agent and may be moved kinematically between ticks. A tick is one
// fixed Bullet step of `tick_seconds` (never Bullet's variable-rate accumulator). Only pairs that
// involve the agent are tested. `place_agent` restores a state that replays bit-identically.
//
// Units: metres, seconds, kilograms. Axes: x east, y north, z up.
#pragma once

#include <cstdint>
#include <memory>

namespace rpb::physics {

/// A 3D vector in metres (or metres per second for velocities).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  bool operator==(const Vec3&) const = default;
};

/// Physical constants of a scene; defaults are the ones documented in docs/worlds.md.
struct SceneSettings {
  double tick_seconds = 1.0 / 16.0;  ///< Length of one physics tick, seconds.
  double agent_radius = 0.3;         ///< Radius of the agent sphere, metres.
  double agent_mass = 1.0;           ///< Mass of the agent, kilograms.
  double sensor_radius = 0.35;       ///< Radius of every sensor sphere, metres.
};

/// Largest number of sensors a scene can hold (contacts are reported as a 64-bit mask).
inline constexpr int kMaxSensors = 64;

/// One agent, static solid boxes and sensor spheres in a Bullet dynamics world.
class Scene {
 public:
  /// Builds an empty scene (no gravity: the agent is held on the plane z = agent_radius).
  explicit Scene(const SceneSettings& settings = {});
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Adds a static box that stops the agent; `half_extents` in metres.
  void add_solid_box(Vec3 center, Vec3 half_extents);

  /// Adds a sensor sphere and returns its index (0, 1, 2, ... in order of addition).
  /// A `kinematic` sensor may be moved with `move_sensor`; at most kMaxSensors sensors.
  int add_sensor(Vec3 center, bool kinematic);

  /// Moves a kinematic sensor to `center` (takes effect for the next contact test).
  void move_sensor(int sensor, Vec3 center);

  /// Puts the agent at rest at `position` and forgets all contact history, so that what follows
  /// replays bit-identically whatever happened before.
  void place_agent(Vec3 position);

  /// Sets the agent's linear velocity (m/s) for the next tick; z is ignored.
  void set_agent_velocity(Vec3 velocity);

  /// The agent's centre, metres.
  Vec3 agent_position() const;

  /// Advances exactly one tick. Returns the mask of sensors overlapping the agent at the poses the
  /// tick started from (bit i is sensor i).
  std::uint64_t step();

  /// Runs contact detection at the current poses and returns the mask of overlapping sensors.
  std::uint64_t touching();

  /// The settings the scene was built with.
  const SceneSettings& settings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rpb::physics
