// A world's layout: the grid, its solid cells, the start and the objects, and the geometry and
// hazard motion that both backends share.
//
// Cells are 1 m squares indexed row-major from the top-left (row 0 is the top, or the sea surface
// in Deep Sea Treasure). A cell's centre lies at x = col, y = rows - 1 - row (metres), so north
// is +y. A moving object patrols a path of adjacent cells back and forth, one cell every `period`
// actions; its continuous position (used by the physical backend) and its discrete cell (used by
// the grid backend) are both defined here, once.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rpb {

/// The kinds of objects a map can hold.
enum class ItemKind : std::uint8_t { kFire, kVictim, kTreasure, kGold, kGem, kEnemy };

/// One object of a layout.
struct Item {
  ItemKind kind = ItemKind::kFire;
  int cell = 0;           ///< Cell at time 0 (the first cell of `path` when it moves).
  double value = 0.0;     ///< Treasure value (Deep Sea Treasure); unused by other kinds.
  std::vector<int> path;  ///< Patrol path of adjacent cells, starting at `cell`; empty if fixed.
  int period = 2;         ///< Actions spent per cell of the path (>= 1).
  bool moves() const { return path.size() > 1; }
  bool operator==(const Item&) const = default;
};

/// A cell's floor (docs/physics.md, "Floors and slopes"): the plane through `height` at the cell's
/// centre rising by `rise_x` metres per metre east and `rise_y` per metre north. Only the force
/// dynamics feels it (the agent and the debris slide and roll on it under gravity); the grid model
/// and the servo controller ignore it.
struct Floor {
  double height = 0.0;  ///< Metres, at the cell's centre.
  double rise_x = 0.0;  ///< dz/dx: metres up per metre east.
  double rise_y = 0.0;  ///< dz/dy: metres up per metre north.
  bool operator==(const Floor&) const = default;
};

/// A world's layout: grid size, solid cells, start cell and objects.
struct Layout {
  std::string world;                ///< Name of the world the layout belongs to (registry.h).
  int rows = 0;                     ///< Number of rows (cells along -y).
  int cols = 0;                     ///< Number of columns (cells along +x).
  std::vector<std::uint8_t> solid;  ///< rows*cols flags: 1 where a wall, obstacle or rock is.
  int start = 0;                    ///< The agent's start cell (home in Resource Gathering).
  std::vector<Item> items;          ///< The objects, in map order.
  std::vector<Floor> floor;         ///< rows*cols floors, or empty: flat at z = 0 everywhere.

  int cell_count() const { return rows * cols; }
  int cell(int row, int col) const { return row * cols + col; }
  int row_of(int cell) const { return cell / cols; }
  int col_of(int cell) const { return cell % cols; }
  bool is_solid(int cell) const { return solid[static_cast<std::size_t>(cell)] != 0; }
  bool operator==(const Layout&) const = default;
};

/// A point in the plane, metres.
struct Point {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Point&) const = default;
};

/// The height of the floor under `p`, metres: the plane of the cell containing it (cell_at).
double floor_height(const Layout& layout, Point p);

/// The same for a grid of `rows` x `cols` cells with these floors (none: flat at 0).
double floor_height(const std::vector<Floor>& floor, int rows, int cols, Point p);

/// The four actions, in the order of their indices.
enum Action : int { kEast = 0, kWest = 1, kNorth = 2, kSouth = 3 };
inline constexpr int kActionCount = 4;

/// The neighbour of `cell` in direction `action`, or -1 outside the grid.
int neighbour(const Layout& layout, int cell, int action);

/// The centre of `cell`, metres.
Point cell_center(const Layout& layout, int cell);

/// The cell whose square contains `p` (nearest centre), clamped to the grid. Pure: the physical
/// backend reads the discrete state back from the agent's pose through this function alone.
int cell_at(const Layout& layout, Point p);

/// Index into `item.path` of the cell the item occupies at integer time `step` (actions since the
/// episode began): the item jumps to the next cell of its back-and-forth patrol every `period`.
int path_index_at(const Item& item, std::int64_t step);

/// The cell the item occupies at `step` in the grid model.
int item_cell_at(const Item& item, std::int64_t step);

/// The item's continuous position at `time` (in actions since the episode began): it glides at
/// constant speed from the centre of one path cell to the next, reaching the centre of path cell k
/// of the patrol exactly at time k * period.
Point item_position_at(const Layout& layout, const Item& item, double time);

/// Cells reachable from `from` by moves through non-solid cells (1 where reachable). Cells where
/// `stops` is non-zero (terminal cells, such as treasures) can be entered but not passed through.
std::vector<std::uint8_t> reachable_cells(const Layout& layout, int from,
                                          const std::vector<std::uint8_t>& stops = {});

}  // namespace rpb
