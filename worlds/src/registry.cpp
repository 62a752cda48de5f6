#include "rpb/worlds/registry.h"

#include <fmt/format.h>

#include <stdexcept>

#include "rpb/worlds/input.h"
#include "rpb/worlds/planning_model.h"

namespace rpb {

// The worlds, one line each: X(id) names the definition `id_world()` in the world's own source.
#define RPB_WORLDS(X) \
  X(sar)              \
  X(dst)              \
  X(dst_convex)       \
  X(rg)               \
  X(rg3)

#define RPB_DECLARE_WORLD(id) const WorldDefinition& id##_world();
RPB_WORLDS(RPB_DECLARE_WORLD)
#undef RPB_DECLARE_WORLD

std::span<const WorldDefinition> world_registry() {
  static const std::vector<WorldDefinition> worlds = [] {
    std::vector<WorldDefinition> all;
#define RPB_ADD_WORLD(id) all.push_back(id##_world());
    RPB_WORLDS(RPB_ADD_WORLD)
#undef RPB_ADD_WORLD
    return all;
  }();
  return worlds;
}

const WorldDefinition* find_world(std::string_view name) {
  for (const WorldDefinition& d : world_registry())
    if (d.name == name) return &d;
  return nullptr;
}

std::string world_list(std::string_view last_separator) {
  std::string list;
  const auto worlds = world_registry();
  for (std::size_t i = 0; i < worlds.size(); ++i)
    list += (i == 0 ? "" : (i + 1 == worlds.size() ? std::string(last_separator) : ", ")) + worlds[i].name;
  return list;
}

const WorldDefinition& world_definition(std::string_view name) {
  if (const WorldDefinition* d = find_world(name)) return *d;
  throw std::invalid_argument(
      fmt::format("unknown world '{}' (expected one of {})", excerpt(name), world_list(", ")));
}

const std::string& default_world() { return world_registry().front().name; }

std::vector<std::string> paper_worlds() {
  std::vector<std::string> names;
  for (const WorldDefinition& d : world_registry())
    if (d.paper_programme) names.push_back(d.name);
  return names;
}

std::vector<std::string> world_names() {
  std::vector<std::string> names;
  for (const WorldDefinition& d : world_registry()) names.push_back(d.name);
  return names;
}

std::unique_ptr<PlanningModel> planning_model(const Layout& layout) {
  const WorldDefinition* d = find_world(layout.world);
  if (d == nullptr || !d->planning)
    throw std::invalid_argument(fmt::format("no planning model for world '{}'", layout.world));
  return d->planning(layout);
}

}  // namespace rpb
