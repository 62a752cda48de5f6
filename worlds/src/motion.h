// The two motion backends (internal to the worlds module).
//
// GridMotion is the exact reference model, grid_move (rules.h), with its time-independent part
// cached per layout: the agent jumps to the neighbouring cell unless it is solid or outside the
// grid, and touches the objects whose cell (item_cell_at) is its new cell.
// BulletMotion drives a dynamic sphere through a physics::Scene: each action is
// `ticks_per_action` fixed ticks of a velocity controller aimed at the neighbouring cell's
// centre; walls and obstacles stop it by contact; hazards are kinematic sensors gliding along
// item_position_at; the new cell is read back from the pose by cell_at. An item counts as touched
// when the agent overlaps it at the end of the action, or overlaps it during the action without
// having overlapped it at the start.
// ForceMotion is the force dynamics (docs/physics.md, "Force dynamics"): the agent is a free
// rigid body in a physics::Scene's free scene (gravity, a floor, the same walls and obstacles as
// servo, per-body materials); an action is a thrust in the action's direction, with seeded noise
// in direction and magnitude, applied at every Bullet step of its `ticks_per_action` ticks of
// `steps_per_tick` steps; the agent keeps its velocity between actions. Items are touched by the
// same rule as servo, their overlap volumes tested as circles of `sensor_radius`. Rolling debris
// (ForceSettings::debris, "Rolling debris") and pursuers (ForceSettings::pursuit, "Pursuing
// enemies") are Bullet balls; a pursuer touches the agent by Bullet contact. A layout's floors
// ("Floors and slopes") are the scene's triangle-mesh floor.
// Every motion has `debris` (the debris bodies where they are now; none but in the force
// dynamics), `seed` (the noise stream, from each seeded reset), `set_physics` (drift; only
// the force dynamics drifts) and `velocity_classes` (the factor the velocity class multiplies the
// state count by; 1 where the state holds none).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "rpb/physics/scene.h"
#include "rpb/worlds/rules.h"

namespace rpb {

/// A debris body where it is: centre (metres), radius and orientation (it rolls).
struct DebrisPose {
  Point at;
  double radius = 0.0;
  physics::Quat turn;
};

/// The grid reference model.
class GridMotion {
 public:
  explicit GridMotion(const PhysicsSettings&) {}
  void load(const Layout& layout);
  void seed(std::uint64_t) {}
  void set_physics(const PhysicsSettings&) {}
  static int velocity_classes(const PhysicsSettings&) { return 1; }
  int velocity_class() const { return 0; }
  static std::span<const DebrisPose> debris() { return {}; }
  static int pursuer_slot(std::size_t) { return -1; }
  static std::span<const Point> pursuers() { return {}; }
  void place(int cell, std::int64_t step);
  Move move(int action, std::int64_t step, const TickObserver* observer = nullptr);
  Point agent_position() const { return cell_center(*layout_, cell_); }
  /// Starts loading what move() reads (World::prefetch).
  void prefetch() const {
    __builtin_prefetch(moves_.data() + static_cast<std::size_t>(cell_) * kActionCount);
    __builtin_prefetch(patrols_.data());
  }
  Point item_position(const Item& item, std::int64_t step) const {
    return cell_center(*layout_, item_cell_at(item, step));
  }

 private:
  const Layout* layout_ = nullptr;
  int cell_ = 0;
  // grid_move's cell, and the items that never move and are there: one line read per move.
  struct Next {
    std::uint64_t fixed = 0;
    int cell = 0;
  };
  std::vector<Next> moves_;  // cell * 4 + action
  // The moving items' patrols, one record after another: the item's index, the length L of its
  // cycle (period x back-and-forth path) and its cell at steps 0 .. L - 1 (item_cell_at is
  // periodic in L), so that a move reads a cell instead of dividing twice per item; L is 0 (no
  // cells, computed at each move) for a cycle over kPatrolTableCells.
  std::vector<int> patrols_;
};

/// The Bullet model.
class BulletMotion {
 public:
  explicit BulletMotion(const PhysicsSettings& settings) : settings_(settings) {}
  void load(const Layout& layout);
  void seed(std::uint64_t) {}
  void set_physics(const PhysicsSettings&) {}
  static int velocity_classes(const PhysicsSettings&) { return 1; }
  int velocity_class() const { return 0; }
  static std::span<const DebrisPose> debris() { return {}; }
  static int pursuer_slot(std::size_t) { return -1; }
  static std::span<const Point> pursuers() { return {}; }
  void place(int cell, std::int64_t step);
  Move move(int action, std::int64_t step, const TickObserver* observer = nullptr);
  Point agent_position() const;
  void prefetch() const {}
  Point item_position(const Item& item, std::int64_t step) const {
    return item_position_at(*layout_, item, static_cast<double>(step));
  }

 private:
  void move_hazards(double time);

  PhysicsSettings settings_;
  const Layout* layout_ = nullptr;
  std::optional<physics::Scene> scene_;
  std::vector<int> moving_;  // indices of moving items (= their sensor indices)
  int cell_ = 0;
};

/// The force dynamics.
class ForceMotion {
 public:
  explicit ForceMotion(const PhysicsSettings& settings) : settings_(settings) {}
  void load(const Layout& layout);
  void seed(std::uint64_t seed) { noise_.seed(seed); }
  /// Takes new physical settings (drift); the bodies' positions and velocities are kept.
  void set_physics(const PhysicsSettings& settings);
  static int velocity_classes(const PhysicsSettings& s) {
    return s.force.velocity_state ? kVelocityClasses : 1;
  }
  /// 0 still, 1 + the action whose direction the velocity is closest to (east, west, north, south).
  int velocity_class() const;
  std::span<const DebrisPose> debris() const { return debris_; }
  /// The index of item `item` among the pursuers (docs/physics.md, "Pursuing enemies"), or -1.
  int pursuer_slot(std::size_t item) const { return slot_.empty() ? -1 : slot_[item]; }
  /// Where the pursuers are, by slot.
  std::span<const Point> pursuers() const { return chase_; }
  /// Puts the agent at rest at `cell`; at step 0 (an episode's beginning) also lays each debris
  /// body at rest at its cell's centre, leaving out any whose cell is outside the grid, solid or
  /// `cell` itself, and each pursuer at rest on its post.
  void place(int cell, std::int64_t step);
  Move move(int action, std::int64_t step, const TickObserver* observer = nullptr);
  Point agent_position() const { return agent_; }
  void prefetch() const {}
  Point item_position(const Item& item, std::int64_t step) const {
    return item_position_at(*layout_, item, static_cast<double>(step));
  }

 private:
  // The items the agent overlaps at `time` (actions since the episode began); pursuers excluded
  // (their contact is Bullet's).
  std::uint64_t overlaps(double time) const;
  // The current's velocity at height y, m/s east.
  double current_at(double y) const;
  // Sets the pursuers' velocities for the next Bullet step, which ends at `time` (actions): towards
  // the agent's centre, or their posts at that time.
  void pursue(double time, double dt);
  // Reads the bodies' positions back from the scene, and with `turns` the debris' orientations.
  void read_back(bool turns);
  // Adds the layout's floor to the scene; returns the lowest and highest heights walls must span.
  std::pair<double, double> add_floor(const Layout& layout);
  // The height of the centre of a sphere of `radius` resting on the floor at `p`, metres.
  double rest_height(Point p, double radius) const;
  physics::Material agent_material() const;
  physics::BallSettings debris_ball(const Debris& d) const;

  PhysicsSettings settings_;
  const Layout* layout_ = nullptr;
  std::optional<physics::Scene> scene_;
  Rng noise_;
  std::vector<Point> centres_;  // per item, its cell's centre (moving items: unused)
  int cell_ = 0;
  Point agent_;                      // where the agent is, metres
  std::vector<DebrisPose> debris_;   // per debris body of the settings, where it is (present ones)
  std::vector<int> debris_ball_;     // per present debris body, its ball in the scene
  std::uint64_t pursuer_balls_ = 0;  // the balls that are pursuers
  std::vector<int> slot_;            // per item, its index in chase_, or -1 (empty: no pursuit)
  std::vector<int> pursuer_items_;   // per slot, the item
  std::vector<Point> chase_;         // per slot, where the pursuer is
};

}  // namespace rpb
