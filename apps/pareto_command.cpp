#include "pareto_command.h"

#include <fmt/format.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_options.h"
#include "output.h"
#include "rpb/learning/pareto.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/registry.h"
#include "rpb/worlds/world.h"

namespace rpb::app {
namespace {

struct ParetoArgs {
  std::string world = default_world();
  std::string map;  // empty: the canonical layout
  double gamma = 1.0;
  std::string front = "ccs";  // or "pareto"
  std::string out;            // empty: stdout
};

// The whole Pareto front: one row per point, one column per objective.
std::string pareto_csv(const Layout& layout, const std::vector<std::string>& objectives, double gamma) {
  std::string csv = fmt::format("{}\n", fmt::join(objectives, ","));
  for (const Vector& v : exact_pareto_front(layout, gamma))
    csv += fmt::format("{}\n", fmt::join(v.data(), v.data() + v.size(), ","));
  return csv;
}

int execute(const ParetoArgs& a) {
  const auto world =
      make_world({.name = a.world,
                  .backend = Backend::kGrid,
                  .layout = a.map.empty() ? std::nullopt : std::optional(read_map_file(a.map))});
  const auto& objectives = world->spec().objectives;
  if (a.front == "pareto") {
    write_output(a.out, pareto_csv(world->layout(), objectives, a.gamma));
    return 0;
  }
  // Two objectives: each point's range of the first weight. More: the corner weights of its region
  // of the envelope, "w1 w2 w3" each, separated by ';'.
  const bool two = objectives.size() == 2;
  std::string csv;
  for (const auto& o : objectives) csv += o + ",";
  csv += two ? fmt::format("w_{0}_from,w_{0}_to\n", objectives[0]) : std::string("corner_weights\n");
  for (const auto& p : exact_ccs(world->layout(), a.gamma)) {
    for (Eigen::Index k = 0; k < p.value.size(); ++k) csv += fmt::format("{},", p.value[k]);
    if (two) {
      csv += fmt::format("{},{}\n", p.weight_from[0], p.weight_to[0]);
      continue;
    }
    std::string corners;
    for (const Vector& c : p.corners)
      corners +=
          fmt::format("{}{}", corners.empty() ? "" : ";", fmt::join(c.data(), c.data() + c.size(), " "));
    csv += corners + "\n";
  }
  write_output(a.out, csv);
  return 0;
}

}  // namespace

std::function<int()> add_pareto_command(CLI::App& app) {
  auto args = std::make_shared<ParetoArgs>();
  auto* cmd = app.add_subcommand(
      "pareto", "Print the exact convex coverage set (OLS over exact planning) or Pareto front of a layout");
  cmd->add_option("--world", args->world, "World: " + world_list())->capture_default_str();
  cmd->add_option("--map", args->map, "A map file to use instead of the canonical layout")->check(kPath);
  cmd->add_option("--gamma", args->gamma, "Discount factor")->check(kUnitInterval)->capture_default_str();
  cmd->add_option("--front", args->front,
                  "ccs: the convex coverage set with each point's weights; pareto: the whole Pareto front "
                  "(deterministic policies, concave points included)")
      ->check(CLI::IsMember({"ccs", "pareto"}))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "CSV file to write (default: stdout)")->check(kPath);
  return [cmd, args]() -> int { return cmd->parsed() ? execute(*args) : -1; };
}

}  // namespace rpb::app
