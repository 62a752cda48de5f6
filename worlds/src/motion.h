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
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "rpb/physics/scene.h"
#include "rpb/worlds/rules.h"

namespace rpb {

/// The grid reference model.
class GridMotion {
 public:
  explicit GridMotion(const PhysicsSettings&) {}
  void load(const Layout& layout);
  void place(int cell, std::int64_t step);
  Move move(int action, std::int64_t step, const TickObserver* observer = nullptr);
  Point agent_position() const { return cell_center(*layout_, cell_); }
  Point item_position(const Item& item, std::int64_t step) const {
    return cell_center(*layout_, item_cell_at(item, step));
  }

 private:
  const Layout* layout_ = nullptr;
  int cell_ = 0;
  std::vector<int> next_;                   // cell * 4 + action -> grid_move's cell
  std::vector<std::uint64_t> static_mask_;  // per cell: the items that never move and are there
  std::vector<int> moving_;                 // indices of moving items
};

/// The Bullet model.
class BulletMotion {
 public:
  explicit BulletMotion(const PhysicsSettings& settings) : settings_(settings) {}
  void load(const Layout& layout);
  void place(int cell, std::int64_t step);
  Move move(int action, std::int64_t step, const TickObserver* observer = nullptr);
  Point agent_position() const;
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

}  // namespace rpb
