#include "rpb/worlds/map_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "rpb/worlds/input.h"
#include "rpb/worlds/kinds.h"
#include "rpb/worlds/parse.h"
#include "rpb/worlds/registry.h"

namespace rpb {
namespace {

constexpr int kMinSide = 2;
constexpr int kMaxSide = 64;
constexpr int kMaxItems = 64;
constexpr std::size_t kMaxPathCells = 4096;  // as many as the cells of the largest grid
constexpr long kMaxPeriod = 1'000'000;       // actions; far beyond every world's step limit
constexpr double kMaxFloorHeight = 10.0;     // metres up or down: ten cells
constexpr double kMaxSlopeDegrees = 45.0;    // steeper than any thrust climbs (16 N on 1 kg: 1.6 g)
constexpr double kMaxRise = 1.0;             // tan 45 deg: metres up per metre along the steepest way
// Values beyond this put the corner weights of a coverage set within 1e-8 of the simplex's
// corners, closer than corner_weights tells weights apart (about 1e-9).
constexpr double kMaxValue = 1e8;
// Blanks around words, one set for trimming and splitting (a line of blanks is empty).
constexpr std::string_view kBlanks = " \t\r\v\f";

// The kinds that may patrol, or carry a value, named for messages ("fires and enemies").
std::string kinds_that(bool KindInfo::*property, bool plural) {
  std::vector<std::string> names;
  for (const KindInfo& k : item_kinds())
    if (k.*property) names.emplace_back(plural ? k.plural : k.name);
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : (i + 1 == names.size() ? " and " : ", ")) + names[i];
  return out;
}
std::string patrolling_kinds() { return kinds_that(&KindInfo::may_patrol, true); }
std::string valued_kinds() { return kinds_that(&KindInfo::has_value, false); }

// The grid characters a world's maps may hold: free, solid, its start, its objects.
std::string map_characters(const WorldDefinition& d) {
  return std::string(".#") + d.start_symbol + std::string(d.map_symbols);
}

// A semantic problem of a layout, located at a cell (or -1 for the whole map).
struct Problem {
  int cell = -1;
  std::string what;
};

std::optional<Problem> find_problem(const Layout& l) {
  const WorldDefinition* world = find_world(l.world);
  if (world == nullptr) return Problem{-1, fmt::format("unknown world '{}'", excerpt(l.world))};
  if (l.rows < kMinSide || l.rows > kMaxSide || l.cols < kMinSide || l.cols > kMaxSide)
    return Problem{-1, fmt::format("grid is {}x{}; each side must be {} to {} cells", l.rows, l.cols,
                                   kMinSide, kMaxSide)};
  if (l.solid.size() != static_cast<std::size_t>(l.cell_count()))
    return Problem{-1, "solid flags do not match the grid size"};
  if (l.start < 0 || l.start >= l.cell_count() || l.is_solid(l.start))
    return Problem{l.start, "the start must be a free cell"};
  if (static_cast<int>(l.items.size()) > kMaxItems)
    return Problem{-1, fmt::format("{} objects; at most {}", l.items.size(), kMaxItems)};

  std::vector<int> owner(static_cast<std::size_t>(l.cell_count()), -1);
  std::vector<std::uint8_t> stops(static_cast<std::size_t>(l.cell_count()), 0);
  for (std::size_t i = 0; i < l.items.size(); ++i) {
    const Item& item = l.items[i];
    const KindInfo& kind = kind_info(item.kind);
    if (item.cell < 0 || item.cell >= l.cell_count()) return Problem{-1, "object outside the grid"};
    if (world->map_symbols.find(kind.symbol) == std::string_view::npos)
      return Problem{item.cell, fmt::format("a {} does not belong in world '{}'", kind.name, l.world)};
    if (l.is_solid(item.cell)) return Problem{item.cell, fmt::format("{} on a solid cell", kind.name)};
    if (item.cell == l.start) return Problem{item.cell, fmt::format("{} on the start cell", kind.name)};
    if (owner[static_cast<std::size_t>(item.cell)] >= 0) return Problem{item.cell, "two objects on one cell"};
    owner[static_cast<std::size_t>(item.cell)] = static_cast<int>(i);
    // A goal that ends the episode (a treasure) can be entered but not passed through.
    if (kind.has_value) stops[static_cast<std::size_t>(item.cell)] = 1;
    if (kind.has_value && !std::isfinite(item.value))
      return Problem{item.cell,
                     fmt::format("{} needs a finite value (an 'at ROW COL value=V' line)", kind.name)};
    if (std::abs(item.value) > kMaxValue)
      return Problem{item.cell, fmt::format("{} value {} is beyond the limit of {:g} either way", kind.name,
                                            item.value, kMaxValue)};
    if (item.period < 1 || item.period > kMaxPeriod)
      return Problem{item.cell, fmt::format("period must be 1 to {} actions", kMaxPeriod)};
    if (item.path.size() > kMaxPathCells)
      return Problem{item.cell, fmt::format("a path has at most {} cells", kMaxPathCells)};
    if (!item.path.empty()) {
      if (!kind.may_patrol)
        return Problem{item.cell,
                       fmt::format("a {} cannot move; only {} patrol", kind.name, patrolling_kinds())};
      if (item.path.front() != item.cell)
        return Problem{item.cell, "a path must begin at the object's own cell"};
      for (std::size_t k = 0; k < item.path.size(); ++k) {
        const int c = item.path[k];
        if (c < 0 || c >= l.cell_count()) return Problem{item.cell, "path leaves the grid"};
        if (l.is_solid(c)) return Problem{item.cell, "path crosses a solid cell"};
        if (k > 0) {
          const int p = item.path[k - 1];
          const int dr = std::abs(l.row_of(c) - l.row_of(p));
          const int dc = std::abs(l.col_of(c) - l.col_of(p));
          if (dr + dc != 1) return Problem{item.cell, "path cells must be side by side, one step apart"};
        }
      }
    }
  }

  if (world->check)
    if (std::string problem = world->check(l); !problem.empty()) return Problem{-1, std::move(problem)};

  const auto reach = reachable_cells(l, l.start, stops);
  for (const Item& item : l.items)
    if (kind_info(item.kind).goal && !reach[static_cast<std::size_t>(item.cell)])
      return Problem{item.cell,
                     fmt::format("{} cannot be reached from the start", kind_info(item.kind).name)};
  return std::nullopt;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(kBlanks);
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(kBlanks);
  return std::string(s.substr(b, e - b + 1));
}

// The words of a trimmed, non-empty line: never empty.
std::vector<std::string> split_words(std::string_view s) {
  std::vector<std::string> words;
  for (std::size_t b = s.find_first_not_of(kBlanks); b != std::string_view::npos;
       b = s.find_first_not_of(kBlanks, b)) {
    const std::size_t e = std::min(s.find_first_of(kBlanks, b), s.size());
    words.emplace_back(s.substr(b, e - b));
    b = e;
  }
  return words;
}

// A whole number of at most 9 digits, with an optional minus sign.
std::optional<long> parse_int(std::string_view s) {
  const bool negative = !s.empty() && s[0] == '-';
  if (negative) s.remove_prefix(1);
  if (s.size() > 9) return std::nullopt;
  const auto v = parse_count(s);
  if (!v) return std::nullopt;
  return negative ? -static_cast<long>(*v) : static_cast<long>(*v);
}

class Parser {
 public:
  Parser(std::string_view text, std::string_view source) : text_(text), source_(source) {}

  Layout parse() {
    std::istringstream in{std::string(text_)};
    std::string raw;
    enum { kHeader, kGrid, kOptions } section = kHeader;
    std::vector<std::string> grid;
    int grid_line = 0;
    int line = 0;
    while (std::getline(in, raw)) {
      ++line;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      const std::string t = trim(raw);
      if (section == kGrid) {
        if (t == "end") {
          section = kOptions;
          build_grid(grid, grid_line);
          continue;
        }
        if (t.empty()) fail(line, 1, "blank line inside the grid");
        if (grid.empty()) grid_line = line;
        if (grid.size() == static_cast<std::size_t>(kMaxSide))
          fail(line, 1, fmt::format("the grid has more than {} rows", kMaxSide));
        if (t.size() > static_cast<std::size_t>(kMaxSide))
          fail(line, 1, fmt::format("a row has more than {} cells", kMaxSide));
        grid.push_back(t);
        continue;
      }
      if (t.empty() || t[0] == '#') continue;
      const auto words = split_words(t);
      const int col = static_cast<int>(raw.find_first_not_of(kBlanks)) + 1;
      if (section == kHeader) {
        if (words[0] == "world") {
          if (words.size() != 2) fail(line, col, "expected 'world NAME'");
          if (find_world(words[1]) == nullptr)
            fail(line, col, fmt::format("unknown world '{}'", excerpt(words[1])));
          layout_.world = words[1];
        } else if (words[0] == "map") {
          if (layout_.world.empty()) fail(line, col, "'world NAME' must come before 'map'");
          section = kGrid;
        } else {
          fail(line, col, fmt::format("unexpected '{}' (expected 'world' or 'map')", excerpt(words[0])));
        }
        continue;
      }
      if (words[0] == "floor") {
        apply_floor(words, line, col);
        continue;
      }
      if (words[0] != "at")
        fail(line, col,
             fmt::format("unexpected '{}' (expected 'at ROW COL key=value' or 'floor ROW COL ...')",
                         excerpt(words[0])));
      apply_options(words, line, col);
    }
    if (layout_.world.empty()) fail(line + 1, 1, "missing 'world NAME' line");
    if (section == kHeader) fail(line + 1, 1, "missing 'map' section");
    if (section == kGrid) fail(line + 1, 1, "the grid has no 'end' line");
    if (const auto problem = find_problem(layout_)) {
      if (problem->cell < 0) fail(grid_line_, 1, problem->what);
      fail(grid_line_ + layout_.row_of(problem->cell), layout_.col_of(problem->cell) + 1, problem->what);
    }
    return std::move(layout_);
  }

 private:
  [[noreturn]] void fail(int line, int col, const std::string& what) const {
    throw MapError(fmt::format("{}:{}:{}: {}", quote_path(source_), line, col, what));
  }

  void build_grid(const std::vector<std::string>& grid, int first_line) {
    grid_line_ = first_line;
    if (grid.empty()) fail(first_line, 1, "empty grid");
    const WorldDefinition& world = world_definition(layout_.world);
    const std::string chars = map_characters(world);
    layout_.rows = static_cast<int>(grid.size());
    layout_.cols = static_cast<int>(grid[0].size());
    if (layout_.rows > kMaxSide || layout_.cols > kMaxSide || layout_.rows < kMinSide ||
        layout_.cols < kMinSide)
      fail(first_line, 1,
           fmt::format("grid is {}x{}; each side must be {} to {} cells", layout_.rows, layout_.cols,
                       kMinSide, kMaxSide));
    layout_.solid.assign(static_cast<std::size_t>(layout_.cell_count()), 0);
    int start_line = 0, start_col = 0;
    for (int r = 0; r < layout_.rows; ++r) {
      const std::string& row = grid[static_cast<std::size_t>(r)];
      if (static_cast<int>(row.size()) != layout_.cols)
        fail(first_line + r, 1,
             fmt::format("row has {} cells; the first row has {}", row.size(), layout_.cols));
      for (int c = 0; c < layout_.cols; ++c) {
        const char ch = row[static_cast<std::size_t>(c)];
        const int cell = layout_.cell(r, c);
        if (chars.find(ch) == std::string::npos)
          fail(first_line + r, c + 1,
               fmt::format("unknown character '{}' for world '{}' (expected one of {})",
                           excerpt(std::string_view(&ch, 1)), layout_.world, chars));
        if (ch == '#') {
          layout_.solid[static_cast<std::size_t>(cell)] = 1;
        } else if (ch == world.start_symbol) {
          if (start_line != 0)
            fail(first_line + r, c + 1,
                 fmt::format("duplicate start (the first is at line {}, column {})", start_line, start_col));
          start_line = first_line + r;
          start_col = c + 1;
          layout_.start = cell;
        } else if (const KindInfo* kind = kind_of_symbol(ch)) {
          layout_.items.push_back(
              Item{.kind = kind->kind, .cell = cell, .value = kind->has_value ? NAN : 0.0});
        }
      }
    }
    if (start_line == 0) fail(first_line, 1, fmt::format("no start cell ('{}')", world.start_symbol));
  }

  std::pair<int, int> parse_cell(std::string_view s, int line, int col) const {
    const auto comma = s.find(',');
    const auto r = comma == std::string_view::npos ? std::nullopt : parse_int(s.substr(0, comma));
    const auto c = comma == std::string_view::npos ? std::nullopt : parse_int(s.substr(comma + 1));
    if (!r || !c) fail(line, col, fmt::format("expected ROW,COL but found '{}'", excerpt(s)));
    if (*r < 0 || *r >= layout_.rows || *c < 0 || *c >= layout_.cols)
      fail(line, col,
           fmt::format("cell {},{} is outside the {}x{} grid", *r, *c, layout_.rows, layout_.cols));
    return {static_cast<int>(*r), static_cast<int>(*c)};
  }

  void apply_options(const std::vector<std::string>& words, int line, int col) {
    if (words.size() < 4) fail(line, col, "expected 'at ROW COL key=value ...'");
    const auto row = parse_int(words[1]);
    const auto c = parse_int(words[2]);
    if (!row || !c) fail(line, col, "ROW and COL must be integers");
    if (*row < 0 || *row >= layout_.rows || *c < 0 || *c >= layout_.cols)
      fail(line, col,
           fmt::format("cell {},{} is outside the {}x{} grid", *row, *c, layout_.rows, layout_.cols));
    const int cell = layout_.cell(static_cast<int>(*row), static_cast<int>(*c));
    auto it = std::find_if(layout_.items.begin(), layout_.items.end(),
                           [&](const Item& i) { return i.cell == cell; });
    if (it == layout_.items.end()) fail(line, col, fmt::format("no object at row {}, column {}", *row, *c));
    for (std::size_t w = 3; w < words.size(); ++w) {
      const std::string& kv = words[w];
      const auto eq = kv.find('=');
      if (eq == std::string::npos)
        fail(line, col, fmt::format("expected key=value but found '{}'", excerpt(kv)));
      const std::string key = kv.substr(0, eq);
      const std::string value = kv.substr(eq + 1);
      if (key == "value") {
        const std::optional<double> v = parse_number(value);
        if (!v || !std::isfinite(*v))
          fail(line, col, fmt::format("value '{}' is not a finite number", excerpt(value)));
        if (!kind_info(it->kind).has_value)
          fail(line, col, fmt::format("only a {} has a value", valued_kinds()));
        it->value = *v;
      } else if (key == "period") {
        const auto p = parse_int(value);
        if (!p || *p < 1 || *p > kMaxPeriod)
          fail(line, col,
               fmt::format("period '{}' must be a whole number of actions, 1 to {}", excerpt(value),
                           kMaxPeriod));
        it->period = static_cast<int>(*p);
      } else if (key == "path") {
        it->path.clear();
        std::size_t from = 0;
        while (from <= value.size()) {
          auto to = value.find(';', from);
          if (to == std::string::npos) to = value.size();
          if (it->path.size() == kMaxPathCells)
            fail(line, col, fmt::format("a path has at most {} cells", kMaxPathCells));
          const auto [pr, pc] = parse_cell(std::string_view(value).substr(from, to - from), line, col);
          it->path.push_back(layout_.cell(pr, pc));
          from = to + 1;
        }
        if (it->path.size() < 2) fail(line, col, "a path needs at least two cells");
      } else {
        fail(line, col, fmt::format("unknown option '{}' (expected value, path or period)", excerpt(key)));
      }
    }
  }

  // floor ROW COL [ROW2 COL2] key=value ...: the cells of the rectangle get the one plane through
  // `height` at the centre of (ROW, COL), falling by tan(angle) per metre towards `down`.
  void apply_floor(const std::vector<std::string>& words, int line, int col) {
    std::size_t w = 1;
    std::vector<long long> corners;
    while (w < words.size() && words[w].find('=') == std::string::npos) {
      const auto v = parse_int(words[w]);
      if (!v) fail(line, col, fmt::format("expected a row or column but found '{}'", excerpt(words[w])));
      corners.push_back(*v);
      ++w;
    }
    if (corners.size() != 2 && corners.size() != 4)
      fail(line, col, "expected 'floor ROW COL [ROW2 COL2] height=H [down=DIRECTION angle=DEGREES]'");
    if (corners.size() == 2) corners.insert(corners.end(), {corners[0], corners[1]});
    for (std::size_t i = 0; i < 4; ++i)
      if (corners[i] < 0 || corners[i] >= (i % 2 == 0 ? layout_.rows : layout_.cols))
        fail(line, col,
             fmt::format("cell {},{} is outside the {}x{} grid", corners[i & 2], corners[(i & 2) + 1],
                         layout_.rows, layout_.cols));
    double height = 0.0, angle = 0.0;
    std::optional<double> rise[2];
    int down = -1;
    std::vector<std::string> seen;
    for (; w < words.size(); ++w) {
      const std::string& kv = words[w];
      const auto eq = kv.find('=');
      if (eq == std::string::npos)
        fail(line, col, fmt::format("expected key=value but found '{}'", excerpt(kv)));
      const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
      if (std::find(seen.begin(), seen.end(), key) != seen.end())
        fail(line, col, fmt::format("floor option '{}' given twice", excerpt(key)));
      seen.push_back(key);
      const std::optional<double> v = parse_number(value);
      if (key == "height") {
        if (!v || !(std::abs(*v) <= kMaxFloorHeight))
          fail(line, col,
               fmt::format("height '{}' must be a number of metres within +-{}", excerpt(value),
                           kMaxFloorHeight));
        height = *v;
      } else if (key == "angle") {
        if (!v || !(*v >= 0 && *v <= kMaxSlopeDegrees))
          fail(line, col,
               fmt::format("angle '{}' must be 0 to {} degrees", excerpt(value), kMaxSlopeDegrees));
        angle = *v;
      } else if (key == "rise_x" || key == "rise_y") {
        if (!v || !std::isfinite(*v))
          fail(line, col, fmt::format("{} '{}' must be a number of metres per metre", key, excerpt(value)));
        rise[key == "rise_x" ? 0 : 1] = *v;
      } else if (key == "down") {
        static constexpr std::string_view kDirections[] = {"east", "west", "north", "south"};
        const auto* it = std::find(std::begin(kDirections), std::end(kDirections), value);
        if (it == std::end(kDirections))
          fail(line, col, fmt::format("down '{}' must be east, west, north or south", excerpt(value)));
        down = static_cast<int>(it - std::begin(kDirections));
      } else {
        fail(line, col,
             fmt::format("unknown floor option '{}' (expected height, down, angle, rise_x or rise_y)",
                         excerpt(key)));
      }
    }
    if (down < 0 && angle > 0) fail(line, col, "a sloped floor needs both down=DIRECTION and angle=DEGREES");
    if (down >= 0 && (rise[0] || rise[1]))
      fail(line, col, "a floor takes down and angle or rise_x and rise_y, not both");
    // The plane falls towards `down`: it rises the other way by tan(angle) per metre.
    static constexpr double kUp[kActionCount][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    const double tan_angle = std::tan(angle * 3.141592653589793 / 180.0);
    const double rx = down < 0 ? rise[0].value_or(0.0) : tan_angle * kUp[down][0];
    const double ry = down < 0 ? rise[1].value_or(0.0) : tan_angle * kUp[down][1];
    // The steepest direction of the plane rises by hypot(rx, ry) per metre: at most tan 45 deg = 1.
    if (!(std::hypot(rx, ry) <= kMaxRise))
      fail(line, col,
           fmt::format("the floor rises {} m per metre at its steepest, more than {} ({} degrees)",
                       std::hypot(rx, ry), kMaxRise, kMaxSlopeDegrees));
    if (layout_.floor.empty()) layout_.floor.assign(static_cast<std::size_t>(layout_.cell_count()), {});
    const int r0 = static_cast<int>(std::min(corners[0], corners[2])),
              r1 = static_cast<int>(std::max(corners[0], corners[2]));
    const int c0 = static_cast<int>(std::min(corners[1], corners[3])),
              c1 = static_cast<int>(std::max(corners[1], corners[3]));
    const Point origin =
        cell_center(layout_, layout_.cell(static_cast<int>(corners[0]), static_cast<int>(corners[1])));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const Point p = cell_center(layout_, layout_.cell(r, c));
        // + 0.0 turns a negative zero into zero, so that a written map reads back to the same text.
        const double at = height + rx * (p.x - origin.x) + ry * (p.y - origin.y) + 0.0;
        if (!(std::abs(at) <= kMaxFloorHeight))
          fail(line, col,
               fmt::format("the floor of cell {},{} would lie {} m high, beyond +-{}", r, c, at,
                           kMaxFloorHeight));
        layout_.floor[static_cast<std::size_t>(layout_.cell(r, c))] = {
            .height = at, .rise_x = rx + 0.0, .rise_y = ry + 0.0};
      }
    // A floor flat at 0 everywhere is no floor: the layout reads as the flat map it is.
    if (std::all_of(layout_.floor.begin(), layout_.floor.end(), [](const Floor& f) { return f == Floor{}; }))
      layout_.floor.clear();
  }

  std::string_view text_;
  std::string_view source_;
  Layout layout_;
  int grid_line_ = 1;
};

}  // namespace

Layout parse_map(std::string_view text, std::string_view source) { return Parser(text, source).parse(); }

Layout read_map_file(const std::string& path) {
  std::string text;
  try {
    text = read_input_file(path, kMaxMapBytes, "map file");
  } catch (const InputError& e) {
    throw MapError(e.what());
  }
  return parse_map(text, path);
}

std::string layout_problem(const Layout& layout) {
  const auto problem = find_problem(layout);
  if (!problem) return {};
  if (problem->cell < 0) return problem->what;
  return fmt::format("row {}, column {}: {}", layout.row_of(problem->cell), layout.col_of(problem->cell),
                     problem->what);
}

std::string format_map(const Layout& l) {
  std::string out = fmt::format("world {}\nmap\n", l.world);
  const WorldDefinition* world = find_world(l.world);
  const char start = world ? world->start_symbol : 'S';
  std::string grid(static_cast<std::size_t>(l.cell_count()), '.');
  for (int c = 0; c < l.cell_count(); ++c)
    if (l.is_solid(c)) grid[static_cast<std::size_t>(c)] = '#';
  grid[static_cast<std::size_t>(l.start)] = start;
  for (const Item& item : l.items) grid[static_cast<std::size_t>(item.cell)] = kind_info(item.kind).symbol;
  for (int r = 0; r < l.rows; ++r)
    out += grid.substr(static_cast<std::size_t>(r) * static_cast<std::size_t>(l.cols),
                       static_cast<std::size_t>(l.cols)) +
           "\n";
  out += "end\n";
  for (const Item& item : l.items) {
    std::string options;
    if (kind_info(item.kind).has_value) options += fmt::format(" value={}", item.value);
    if (item.moves()) {
      options += " path=";
      for (std::size_t k = 0; k < item.path.size(); ++k)
        options += fmt::format("{}{},{}", k ? ";" : "", l.row_of(item.path[k]), l.col_of(item.path[k]));
    }
    if (item.period != Item{}.period) options += fmt::format(" period={}", item.period);
    if (!options.empty())
      out += fmt::format("at {} {}{}\n", l.row_of(item.cell), l.col_of(item.cell), options);
  }
  for (int c = 0; c < static_cast<int>(l.floor.size()); ++c) {
    const Floor& f = l.floor[static_cast<std::size_t>(c)];
    if (f == Floor{}) continue;
    out += fmt::format("floor {} {} height={} rise_x={} rise_y={}\n", l.row_of(c), l.col_of(c), f.height,
                       f.rise_x, f.rise_y);
  }
  return out;
}

Layout canonical_layout(std::string_view world) {
  const std::string_view text = canonical_map_text(world);
  if (text.empty()) throw std::invalid_argument(fmt::format("unknown world '{}'", excerpt(world)));
  return parse_map(text, fmt::format("maps/{}.map", world));
}

}  // namespace rpb
