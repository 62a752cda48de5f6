#include "rpb/worlds/world.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "rpb/worlds/input.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/registry.h"
#include "rpb/worlds/rules.h"

namespace rpb {

std::uint64_t items_of_kind(const Layout& layout, ItemKind kind) {
  std::uint64_t mask = 0;
  for (std::size_t i = 0; i < layout.items.size(); ++i)
    if (layout.items[i].kind == kind) mask |= std::uint64_t{1} << i;
  return mask;
}

Move grid_move(const Layout& layout, int cell, int action, std::int64_t step) {
  const int n = neighbour(layout, cell, action);
  const int to = (n < 0 || layout.is_solid(n)) ? cell : n;
  std::uint64_t touched = 0;
  for (std::size_t i = 0; i < layout.items.size(); ++i)
    if (item_cell_at(layout.items[i], step + 1) == to) touched |= std::uint64_t{1} << i;
  return {.from = cell, .cell = to, .touched = touched};
}

std::optional<Backend> parse_backend(std::string_view name) {
  if (name == "grid") return Backend::kGrid;
  if (name == "bullet") return Backend::kBullet;
  return std::nullopt;
}

std::string_view backend_name(Backend backend) { return backend == Backend::kGrid ? "grid" : "bullet"; }

std::optional<StateEncoding> parse_state_encoding(std::string_view name) {
  if (name == "markov") return StateEncoding::kMarkov;
  if (name == "paper") return StateEncoding::kPaper;
  return std::nullopt;
}

std::string_view state_encoding_name(StateEncoding encoding) {
  return encoding == StateEncoding::kPaper ? "paper" : "markov";
}

namespace {

void check_options(const WorldOptions& o) {
  const PhysicsSettings& p = o.physics;
  if (o.relocation.every_episodes < 0)
    throw std::invalid_argument("relocation interval must not be negative");
  if (!(o.relocation.fraction > 0.0 && o.relocation.fraction <= 1.0))
    throw std::invalid_argument("relocation fraction must be in (0, 1]");
  if (p.ticks_per_action < 1 || p.ticks_per_action > kMaxTicksPerAction)
    throw std::invalid_argument(fmt::format("ticks per action must be 1 to {}", kMaxTicksPerAction));
  if (!(p.action_seconds > 0.0) || !(p.agent_mass > 0.0) || !(p.max_speed_factor >= 1.0))
    throw std::invalid_argument("action duration and agent mass must be positive, speed factor >= 1");
  if (!(p.agent_radius > 0.0 && p.agent_radius < 0.5) || !(p.sensor_radius > 0.0) ||
      !(p.agent_radius + p.sensor_radius < 1.0))
    throw std::invalid_argument("agent radius must be in (0, 0.5) m and agent + sensor radius below 1 m");
}

}  // namespace

std::unique_ptr<World> make_world(const WorldOptions& options) {
  const std::string& name = options.name.empty() ? default_world() : options.name;
  const WorldDefinition& definition = world_definition(name);
  check_options(options);
  Layout layout = options.layout ? *options.layout : canonical_layout(name);
  if (layout.world != name)
    throw std::invalid_argument(fmt::format("the map is for world '{}', not '{}'", layout.world, name));
  if (const std::string problem = layout_problem(layout); !problem.empty())
    throw std::invalid_argument(fmt::format("invalid layout: {}", problem));
  auto world = definition.make(options, std::move(layout));
  if (const int states = world->spec().state_count; states > kMaxStates)
    throw std::invalid_argument(
        fmt::format("the layout has {} states; a world has at most {}", states, kMaxStates));
  return world;
}

}  // namespace rpb
