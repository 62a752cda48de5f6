// A disc sliding on the floor under thrust and linear friction, bouncing off static boxes: the
// agent of the force dynamics (docs/worlds.md, "Force dynamics").
//
// The disc's motion between contacts is integrated in closed form: under a constant force F and
// linear floor friction -m k v, the velocity over a time t is
//   v(t) = v0 e^{-kt} + (F / (m k)) (1 - e^{-kt})
// and the displacement its integral, so a tick of any length adds no integration error (k = 0
// falls back to the uniformly accelerated motion). A tick's path is swept as its chord against
// the boxes (each grown by the disc's radius: faces and rounded corners); at the first contact
// the disc stops there, the normal component of its velocity is reversed and scaled by the
// restitution (walls are frictionless: the tangential component is kept), the thrust's component
// into the contact is cancelled by the contact's reaction for the rest of the tick, and the rest
// of the tick continues from the contact. Plain C++ in double precision, no Bullet: a tick costs
// a few tens of nanoseconds and replays bit-identically.
//
// Units: metres, seconds, kilograms, newtons. Axes: x east, y north.
#pragma once

#include <utility>
#include <vector>

namespace rpb::physics {

/// A 2D vector: metres, metres per second, or newtons.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Vec2&) const = default;
};

/// An axis-aligned box on the floor, metres.
struct Box2 {
  double min_x = 0.0;
  double min_y = 0.0;
  double max_x = 0.0;
  double max_y = 0.0;
};

/// The disc's physical constants.
struct DiscSettings {
  double radius = 0.3;       ///< Radius, metres.
  double mass = 1.0;         ///< Mass, kilograms (> 0).
  double friction = 4.0;     ///< Linear floor friction rate k, 1/s: the friction force is -mass k v.
  double restitution = 0.5;  ///< Normal speed after a contact over normal speed before, in [0, 1].
};

/// The most contacts resolved within one call of `advance`; what remains of the time is spent at
/// rest against the last contact.
inline constexpr int kMaxContactsPerAdvance = 8;

/// A disc among static boxes.
class PlanarDisc {
 public:
  explicit PlanarDisc(const DiscSettings& settings = {}) : settings_(settings) {}

  /// Replaces the static boxes.
  void set_boxes(std::vector<Box2> boxes) { boxes_ = std::move(boxes); }
  /// Adds one static box.
  void add_box(Box2 box) { boxes_.push_back(box); }

  /// Puts the disc at `position` at rest.
  void place(Vec2 position) {
    position_ = position;
    velocity_ = {};
  }
  /// Sets the disc's velocity, m/s.
  void set_velocity(Vec2 velocity) { velocity_ = velocity; }
  /// Changes the constants (drift); position and velocity are kept.
  void set_settings(const DiscSettings& settings) { settings_ = settings; }

  Vec2 position() const { return position_; }
  Vec2 velocity() const { return velocity_; }
  const DiscSettings& settings() const { return settings_; }

  /// Advances `seconds` under the constant `force` (newtons) and a uniform floor drift `current`
  /// (m/s: the water's velocity, friction acts on the velocity relative to it). Returns the number
  /// of contacts with boxes.
  int advance(Vec2 force, double seconds, Vec2 current = {});

 private:
  DiscSettings settings_;
  std::vector<Box2> boxes_;
  Vec2 position_;
  Vec2 velocity_;
};

}  // namespace rpb::physics
