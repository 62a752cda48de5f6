// Several discs sliding on the floor among static boxes, colliding with each other: the agent and
// the rolling debris of the force dynamics (docs/worlds.md, "Rolling debris").
//
// Each disc moves between contacts in closed form, as PlanarDisc does (planar.h): under its own
// constant force F and its own floor friction rate k, v(t) = v0 e^{-kt} + F/(mk) (1 - e^{-kt}).
// A call of `advance` sweeps every moving disc's chord against the boxes (grown by its radius)
// and every pair's relative chord against the sum of their radii, takes the earliest contact,
// moves every disc there (the contact's fraction of the sweep taken as that fraction of the time,
// as PlanarDisc does), resolves it and continues with the rest of the time:
// - a disc against a box: as PlanarDisc, its normal velocity reversed and scaled by its
//   restitution, the thrust's component into the box cancelled for the rest of the call;
// - two discs: an impulse along the line of centres that conserves momentum and reverses their
//   relative normal velocity scaled by e, the smaller of their restitutions (e = 0 below
//   kRestingSpeed, so that a disc pushing another settles instead of bouncing ever more often);
//   where the constant parts of their accelerations press them together, both get the
//   mass-weighted mean normal component for the rest of the call (the push moves both).
// A disc without force whose speed falls below kSleepSpeed stops. Plain C++ in double precision:
// the same inputs replay bit-identically.
//
// Units: metres, seconds, kilograms, newtons. Axes: x east, y north.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "rpb/physics/planar.h"

namespace rpb::physics {

/// Below this relative normal speed, m/s, a contact between two discs is perfectly inelastic.
inline constexpr double kRestingSpeed = 0.1;
/// Below this speed, m/s, a disc that no force drives stops.
inline constexpr double kSleepSpeed = 1e-3;

/// One disc of a PlanarSystem: its constants and its motion.
struct DiscBody {
  DiscSettings settings;
  Vec2 position;  ///< Centre, metres.
  Vec2 velocity;  ///< m/s.
};

/// Discs among static boxes.
class PlanarSystem {
 public:
  /// Replaces the static boxes.
  void set_boxes(std::vector<Box2> boxes) { boxes_ = std::move(boxes); }
  /// Removes every disc.
  void clear_bodies() { bodies_.clear(); }
  /// Adds a disc at rest at `position`; returns its index.
  int add_body(const DiscSettings& settings, Vec2 position);

  int size() const { return static_cast<int>(bodies_.size()); }
  const DiscBody& body(int i) const { return bodies_[static_cast<std::size_t>(i)]; }
  DiscBody& body(int i) { return bodies_[static_cast<std::size_t>(i)]; }
  /// The contacts (with boxes or discs) body `i` had in the last `advance`.
  int contacts(int i) const { return contacts_[static_cast<std::size_t>(i)]; }

  /// Advances every disc `seconds`: disc i under the constant force `forces[i]` (newtons; none
  /// where the span is shorter) and the floor drift `currents[i]` (m/s; none likewise). Returns
  /// the number of contacts resolved; at most kMaxContactsPerAdvance per disc, after which what
  /// remains of the time is spent at rest.
  int advance(std::span<const Vec2> forces, double seconds, std::span<const Vec2> currents = {});

 private:
  std::vector<Box2> boxes_;
  std::vector<DiscBody> bodies_;
  std::vector<int> contacts_;
  std::vector<Vec2> accel_;  // scratch: each disc's constant acceleration
  std::vector<Vec2> shift_;  // scratch: each disc's chord over the time left
};

}  // namespace rpb::physics
