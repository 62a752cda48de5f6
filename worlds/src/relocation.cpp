#include "rpb/worlds/relocation.h"

#include <cmath>
#include <vector>

#include "rpb/worlds/map_file.h"

namespace rpb {
namespace {

// An object that relocation can move: item i (i >= 0) or the obstacle at cell -1 - i.
std::vector<int> movable_objects(const Layout& l, RelocationPolicy policy) {
  std::vector<int> objects;
  for (std::size_t i = 0; i < l.items.size(); ++i) objects.push_back(static_cast<int>(i));
  if (policy == RelocationPolicy::kAnywhere)
    for (int c = 0; c < l.cell_count(); ++c)
      if (l.is_solid(c)) objects.push_back(-1 - c);
  return objects;
}

// Cells taken by an item at any time (its cell and its path), other than item `except`.
std::vector<std::uint8_t> taken_cells(const Layout& l, int except) {
  std::vector<std::uint8_t> taken(static_cast<std::size_t>(l.cell_count()), 0);
  for (std::size_t i = 0; i < l.items.size(); ++i) {
    if (static_cast<int>(i) == except) continue;
    taken[static_cast<std::size_t>(l.items[i].cell)] = 1;
    for (int c : l.items[i].path) taken[static_cast<std::size_t>(c)] = 1;
  }
  taken[static_cast<std::size_t>(l.start)] = 1;
  return taken;
}

// Moves a DST treasure to another depth of its column, rock following; false if none is valid.
bool move_treasure_depth(Layout& l, int index, Rng& rng) {
  const int col = l.col_of(l.items[static_cast<std::size_t>(index)].cell);
  for (int attempt = 0; attempt < kPlaceAttempts; ++attempt) {
    Layout trial = l;
    const int depth = rng.between(1, l.rows - 1);
    for (int r = 0; r < l.rows; ++r) trial.solid[static_cast<std::size_t>(l.cell(r, col))] = r > depth;
    trial.items[static_cast<std::size_t>(index)].cell = l.cell(depth, col);
    if (trial.items[static_cast<std::size_t>(index)].cell == l.items[static_cast<std::size_t>(index)].cell)
      continue;
    if (!layout_problem(trial).empty()) continue;
    l = std::move(trial);
    return true;
  }
  return false;
}

// Moves item `index` (with its path) or the obstacle `-1 - cell` to a random valid free cell.
bool move_object(Layout& l, int object, Rng& rng) {
  const auto taken = taken_cells(l, object);
  for (int attempt = 0; attempt < kPlaceAttempts; ++attempt) {
    const int target = static_cast<int>(rng.below(static_cast<std::uint32_t>(l.cell_count())));
    if (l.is_solid(target) || taken[static_cast<std::size_t>(target)]) continue;
    if (object >= 0 && target == l.items[static_cast<std::size_t>(object)].cell) continue;
    Layout trial = l;
    if (object < 0) {
      trial.solid[static_cast<std::size_t>(-1 - object)] = 0;
      trial.solid[static_cast<std::size_t>(target)] = 1;
    } else {
      Item& item = trial.items[static_cast<std::size_t>(object)];
      const int dr = l.row_of(target) - l.row_of(item.cell);
      const int dc = l.col_of(target) - l.col_of(item.cell);
      bool fits = true;
      for (int& c : item.path) {
        const int r = l.row_of(c) + dr, k = l.col_of(c) + dc;
        if (r < 0 || r >= l.rows || k < 0 || k >= l.cols) {
          fits = false;
          break;
        }
        c = l.cell(r, k);
        if (taken[static_cast<std::size_t>(c)]) fits = false;
      }
      if (!fits) continue;
      item.cell = target;
    }
    if (!layout_problem(trial).empty()) continue;
    l = std::move(trial);
    return true;
  }
  return false;
}

}  // namespace

int relocation_count(const Layout& layout, RelocationPolicy policy, double fraction) {
  const auto n = static_cast<int>(movable_objects(layout, policy).size());
  const int count = static_cast<int>(std::lround(fraction * n));
  return count < 1 ? 1 : (count > n ? n : count);
}

void relocate(Layout& layout, RelocationPolicy policy, double fraction, Rng& rng) {
  std::vector<int> objects = movable_objects(layout, policy);
  if (objects.empty()) return;
  const int count = relocation_count(layout, policy, fraction);
  // Partial Fisher-Yates: the first `count` entries become a uniform sample without replacement.
  for (int i = 0; i < count; ++i) {
    const int j = i + static_cast<int>(rng.below(static_cast<std::uint32_t>(objects.size() - i)));
    std::swap(objects[static_cast<std::size_t>(i)], objects[static_cast<std::size_t>(j)]);
  }
  for (int i = 0; i < count; ++i) {
    int object = objects[static_cast<std::size_t>(i)];
    // An obstacle is named by its cell, which an earlier obstacle move may have vacated.
    if (object < 0 && !layout.is_solid(-1 - object)) continue;
    if (policy == RelocationPolicy::kColumnDepth)
      move_treasure_depth(layout, object, rng);
    else
      move_object(layout, object, rng);
  }
}

Layout random_layout(const Layout& base, RelocationPolicy policy, Rng& rng) {
  Layout layout = base;
  relocate(layout, policy, 1.0, rng);
  return layout;
}

int random_start(const Layout& layout, Rng& rng) {
  const auto taken = taken_cells(layout, -1);
  for (int attempt = 0; attempt < kPlaceAttempts; ++attempt) {
    const int cell = static_cast<int>(rng.below(static_cast<std::uint32_t>(layout.cell_count())));
    if (layout.is_solid(cell) || (taken[static_cast<std::size_t>(cell)] && cell != layout.start)) continue;
    Layout trial = layout;
    trial.start = cell;
    if (layout_problem(trial).empty()) return cell;
  }
  return layout.start;
}

}  // namespace rpb
