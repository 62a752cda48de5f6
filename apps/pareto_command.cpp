#include "pareto_command.h"

#include <fmt/format.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_options.h"
#include "rpb/learning/coverage_set.h"
#include "rpb/learning/offline.h"
#include "rpb/learning/pareto.h"
#include "rpb/runs/output.h"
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
  std::string policy;         // a coverage set: its policies' value vectors instead of the front
  int episodes = 10;          // evaluation episodes per policy of --policy
  std::uint64_t seed = 0;     // the evaluation's seed
};

// The value vector of each policy of the coverage set `path` in the layout: the one the set
// stores (OLS, TLO), else the mean return of `episodes` greedy episodes on the grid model
// (docs/rendering.md, "Reports"). One row per policy: the value, its preference, where it came from.
std::string policy_csv(const ParetoArgs& a) {
  const CoverageSet set = read_coverage_set(a.policy);
  const auto world = make_world({.name = a.world,
                                 .backend = Backend::kGrid,
                                 .layout = a.map.empty() ? std::nullopt : std::optional(read_map_file(a.map)),
                                 .fixed_start = true,
                                 .state = set.state});
  const WorldSpec& spec = world->spec();
  if (const std::string problem = coverage_world_problem(set, spec); !problem.empty())
    throw std::invalid_argument(problem);
  std::string csv = fmt::format("{},", fmt::join(spec.objectives, ","));
  for (const auto& o : spec.objectives) csv += fmt::format("w_{},", o);
  csv += "value\n";
  const auto m = static_cast<Eigen::Index>(spec.objectives.size());
  for (const SteppingStone& stone : set.policies) {
    if (stone.table.states != spec.state_count || stone.table.actions != spec.action_count)
      throw std::invalid_argument(fmt::format(
          "the policy has {} states and {} actions; this layout of '{}' has {} and {}", stone.table.states,
          stone.table.actions, spec.name, spec.state_count, spec.action_count));
    const bool stored = stone.value.size() == m;
    Vector v = stone.value;
    if (!stored) {
      world->reset(a.seed);
      Rng rng(derive_seed(a.seed, 1));
      v = evaluate_policy(
          *world, [&](int s, Rng& r) { return stone_action(stone, s, r); }, a.gamma, a.episodes, rng);
    }
    csv += fmt::format("{},{},{}\n", fmt::join(v.data(), v.data() + v.size(), ","),
                       fmt::join(stone.w.data(), stone.w.data() + stone.w.size(), ","),
                       stored ? "stored" : "evaluated");
  }
  return csv;
}

// The whole Pareto front: one row per point, one column per objective.
std::string pareto_csv(const Layout& layout, const std::vector<std::string>& objectives, double gamma) {
  std::string csv = fmt::format("{}\n", fmt::join(objectives, ","));
  for (const Vector& v : exact_pareto_front(layout, gamma))
    csv += fmt::format("{}\n", fmt::join(v.data(), v.data() + v.size(), ","));
  return csv;
}

int execute(const ParetoArgs& a) {
  if (!a.policy.empty()) {
    write_output(a.out, policy_csv(a));
    return 0;
  }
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
  cmd->add_option("--policy", args->policy,
                  "A coverage set (.rpbcs): print its policies' value vectors in the layout instead (stored, "
                  "else evaluated greedily on the grid model)")
      ->check(kPath);
  cmd->add_option("--episodes", args->episodes, "Evaluation episodes per policy of --policy")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "The evaluation's seed (--policy)")->capture_default_str();
  return [cmd, args]() -> int { return cmd->parsed() ? execute(*args) : -1; };
}

}  // namespace rpb::app
