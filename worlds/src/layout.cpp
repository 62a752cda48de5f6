#include "rpb/worlds/layout.h"

#include <cassert>
#include <cmath>
#include <deque>

namespace rpb {

int neighbour(const Layout& layout, int cell, int action) {
  int row = layout.row_of(cell);
  int col = layout.col_of(cell);
  switch (action) {
    case kEast:
      ++col;
      break;
    case kWest:
      --col;
      break;
    case kNorth:
      --row;
      break;
    case kSouth:
      ++row;
      break;
    default:
      assert(false && "action out of range");
      return -1;
  }
  if (row < 0 || row >= layout.rows || col < 0 || col >= layout.cols) return -1;
  return layout.cell(row, col);
}

Point cell_center(const Layout& layout, int cell) {
  return {static_cast<double>(layout.col_of(cell)),
          static_cast<double>(layout.rows - 1 - layout.row_of(cell))};
}

int cell_at(const Layout& layout, Point p) {
  auto clamp = [](long v, int hi) { return static_cast<int>(v < 0 ? 0 : (v > hi ? hi : v)); };
  const int col = clamp(std::lround(p.x), layout.cols - 1);
  const int row = layout.rows - 1 - clamp(std::lround(p.y), layout.rows - 1);
  return layout.cell(row, col);
}

namespace {

// Index into a path of `length` cells after `k` moves of a back-and-forth patrol.
int patrol_index(std::size_t length, std::int64_t k) {
  if (length < 2) return 0;
  const auto cycle = static_cast<std::int64_t>(2 * (length - 1));
  const std::int64_t phase = k % cycle;
  return static_cast<int>(phase < static_cast<std::int64_t>(length) ? phase : cycle - phase);
}

}  // namespace

int path_index_at(const Item& item, std::int64_t step) {
  return patrol_index(item.path.size(), step / item.period);
}

int item_cell_at(const Item& item, std::int64_t step) {
  if (!item.moves()) return item.cell;
  return item.path[static_cast<std::size_t>(path_index_at(item, step))];
}

Point item_position_at(const Layout& layout, const Item& item, double time) {
  if (!item.moves()) return cell_center(layout, item.cell);
  const double s = time / item.period;
  const double k = std::floor(s);
  const double frac = s - k;
  const auto ki = static_cast<std::int64_t>(k);
  const Point a =
      cell_center(layout, item.path[static_cast<std::size_t>(patrol_index(item.path.size(), ki))]);
  const Point b =
      cell_center(layout, item.path[static_cast<std::size_t>(patrol_index(item.path.size(), ki + 1))]);
  return {a.x + (b.x - a.x) * frac, a.y + (b.y - a.y) * frac};
}

std::vector<std::uint8_t> reachable_cells(const Layout& layout, int from,
                                          const std::vector<std::uint8_t>& stops) {
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(layout.cell_count()), 0);
  if (layout.is_solid(from)) return seen;
  std::deque<int> frontier{from};
  seen[static_cast<std::size_t>(from)] = 1;
  while (!frontier.empty()) {
    const int cell = frontier.front();
    frontier.pop_front();
    if (cell != from && !stops.empty() && stops[static_cast<std::size_t>(cell)]) continue;
    for (int a = 0; a < kActionCount; ++a) {
      const int next = neighbour(layout, cell, a);
      if (next < 0 || layout.is_solid(next) || seen[static_cast<std::size_t>(next)]) continue;
      seen[static_cast<std::size_t>(next)] = 1;
      frontier.push_back(next);
    }
  }
  return seen;
}

double floor_height(const std::vector<Floor>& floor, int rows, int cols, Point p) {
  if (floor.empty()) return 0.0;
  Layout grid{.rows = rows, .cols = cols};
  const int cell = cell_at(grid, p);
  const Floor& f = floor[static_cast<std::size_t>(cell)];
  const Point c = cell_center(grid, cell);
  return f.height + f.rise_x * (p.x - c.x) + f.rise_y * (p.y - c.y);
}

double floor_height(const Layout& layout, Point p) {
  return floor_height(layout.floor, layout.rows, layout.cols, p);
}

}  // namespace rpb
