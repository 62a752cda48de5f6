#include "worlds_command.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "rpb/worlds/registry.h"
#include "rpb/worlds/world.h"

namespace rpb::app {
namespace {

int execute(bool json) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const WorldDefinition& d : world_registry()) {
    const auto world = make_world({.name = d.name, .backend = Backend::kGrid});
    const WorldSpec& s = world->spec();
    list.push_back({{"world", s.name},
                    {"version", s.version},
                    {"objectives", s.objectives},
                    {"states", s.state_count},
                    {"actions", s.action_count},
                    {"step_limit", s.step_limit},
                    {"gamma", d.default_gamma},
                    {"paper_phi", d.paper_phi},
                    {"paper_task", d.paper_programme},
                    {"title", d.title}});
  }
  if (json) {
    std::cout << list.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{:<12} {:<20} {:>8} {:>8} {:>11} {:>8} {:>6} {:>5}  {}\n", "world", "objectives",
                           "states", "actions", "step_limit", "version", "gamma", "phi", "title");
  for (const auto& w : list) {
    std::string objectives;
    for (const auto& o : w["objectives"])
      objectives += (objectives.empty() ? "" : ",") + o.get<std::string>();
    std::cout << fmt::format(
        "{:<12} {:<20} {:>8} {:>8} {:>11} {:>8} {:>6} {:>5}  {}\n", w["world"].get<std::string>(), objectives,
        w["states"].get<int>(), w["actions"].get<int>(), w["step_limit"].get<int>(), w["version"].get<int>(),
        w["gamma"].get<double>(), w["paper_phi"].get<double>(), w["title"].get<std::string>());
  }
  return 0;
}

}  // namespace

std::function<int()> add_worlds_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand(
      "worlds",
      "List the worlds: objectives, states, actions, step limit, version, default gamma, the paper's phi");
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  return [cmd, json]() -> int { return cmd->parsed() ? execute(*json) : -1; };
}

}  // namespace rpb::app
