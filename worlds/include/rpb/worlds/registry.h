// The world registry: one definition per world, in a table. A world is its own header and source
// (its rules as a model and an episode state, rules.h), its canonical map `maps/NAME.map`, and
// one line in the registry's list (worlds/src/registry.cpp). Everything that differs between
// worlds is a field here — names, objectives, map characters and checks, relocation, random
// starts, looks, defaults, the paper's settings, the planning model — and the rest of the code
// reads it instead of asking which world it is (docs/worlds.md, "Adding a world").
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rpb/worlds/kinds.h"
#include "rpb/worlds/world.h"

namespace rpb {

class PlanningModel;

/// How non-stationary relocation and random layouts move a world's objects (relocation.h).
enum class RelocationPolicy : std::uint8_t {
  kAnywhere,     ///< Items and obstacles move to random free cells.
  kColumnDepth,  ///< Deep Sea Treasure: a treasure moves to another depth of its column, rock following.
};

/// How a world's scene looks beyond its objects' own looks (kinds.h).
struct WorldLook {
  Rgb ground{0.86f, 0.83f, 0.74f};        ///< The floor.
  Rgb grid_lines{0.62f, 0.59f, 0.52f};    ///< Lines between cells.
  Rgb walls{0.45f, 0.45f, 0.50f};         ///< The outer wall.
  std::optional<Rgb> wall_tops;           ///< The wall's upward faces, when not the kinds table's.
  BodyKind solids = BodyKind::kObstacle;  ///< The body a solid cell becomes (kWall: drawn like the walls).
  bool home_pad = false;                  ///< Draw a pad on the start cell (a home).
};

/// Everything that makes a world itself.
struct WorldDefinition {
  std::string name;                     ///< The world's name ("sar", ...), and its map's.
  int version = 1;                      ///< Bumped by any change that can alter learning results.
  std::vector<std::string> objectives;  ///< Objective names, in reward order.
  std::string title;                    ///< A one-line description for `rpb worlds` and docs.
  std::string_view map_symbols;         ///< Item characters its maps may hold (kinds.h).
  char start_symbol = 'S';              ///< The character that marks the start.
  /// A problem of a layout particular to this world (empty when fine); the generic checks
  /// (size, start, objects on free cells, reachable goals, paths) come first.
  std::function<std::string(const Layout&)> check;
  RelocationPolicy relocation = RelocationPolicy::kAnywhere;
  bool random_start = false;  ///< Draw the agent's start per run (unless --fixed-start).
  WorldLook look;
  double default_gamma = 1.0;                 ///< The discount rpb uses unless told otherwise.
  double paper_phi = 0.15;                    ///< The paper's RPB threshold for the world (Euclidean units).
  bool paper_programme = false;               ///< One of the paper's three tasks (`--world all`).
  std::vector<std::vector<double>> schedule;  ///< The default preference schedule (`--prefs paper`).
  /// Its rolling debris, rolled by the force dynamics with `--debris on` (docs/physics.md, "Rolling debris").
  std::vector<Debris> debris;
  /// Its pursuing items, let loose by the force dynamics with `--pursuit on` (zone 0: none).
  Pursuit pursuit;
  /// Its canonical sloped map (maps/slopes/NAME.map, compiled in as "slopes/NAME"), the same
  /// grid and objects as its canonical map on floors of their own (docs/physics.md, "Floors and
  /// slopes"); empty: none.
  std::string_view sloped_map;
  /// Builds a world on a backend from a checked layout.
  std::function<std::unique_ptr<World>(const WorldOptions&, Layout)> make;
  /// The world's rules as the exact planner sees them, on a layout (planning_model.h).
  std::function<std::unique_ptr<PlanningModel>(const Layout&)> planning;
};

/// Every world, in the order `rpb worlds` lists them.
std::span<const WorldDefinition> world_registry();

/// The definition of world `name`, or nullptr.
const WorldDefinition* find_world(std::string_view name);

/// The definition of world `name`; throws std::invalid_argument naming the known worlds.
const WorldDefinition& world_definition(std::string_view name);

/// The known worlds' names joined as "a, b, c or d" (for help texts and messages).
std::string world_list(std::string_view last_separator = " or ");

/// The world a command uses when none is given (the registry's first).
const std::string& default_world();

/// The paper's three tasks, in registry order (`--world all` of `rpb experiment`).
std::vector<std::string> paper_worlds();

}  // namespace rpb
