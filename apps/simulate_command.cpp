#include "simulate_command.h"

#include <fmt/format.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "cli_options.h"
#include "output_record.h"
#include "rpb/runs/output.h"
#include "rpb/worlds/rng.h"
#include "rpb/worlds/world.h"
#include "scenario_options.h"

namespace rpb::app {
namespace {

struct SimulateArgs {
  WorldArgs world;
  std::int64_t episodes = 10;
  std::uint64_t seed = 0;
  std::string out;  // empty: stdout
};

// Runs `episodes` episodes of a random policy and returns the CSV text, one row per episode:
// episode,steps,terminated,truncated,<one column per objective>.
std::string simulate_csv(World& world, std::int64_t episodes, std::uint64_t seed) {
  const WorldSpec& spec = world.spec();
  std::string csv = "episode,steps,terminated,truncated";
  for (const auto& name : spec.objectives) csv += "," + name;
  csv += "\n";
  Rng policy(derive_seed(seed, 1));
  for (std::int64_t e = 0; e < episodes; ++e) {
    world.reset(e == 0 ? std::optional<std::uint64_t>(seed) : std::nullopt);
    Vector total = Vector::Zero(static_cast<Eigen::Index>(spec.objectives.size()));
    std::int64_t steps = 0;
    StepResult r;
    do {
      r = world.step(static_cast<int>(policy.below(static_cast<std::uint32_t>(spec.action_count))));
      total += r.reward;
      ++steps;
    } while (!r.terminated && !r.truncated);
    csv += fmt::format("{},{},{},{}", e, steps, r.terminated ? 1 : 0, r.truncated ? 1 : 0);
    for (Eigen::Index k = 0; k < total.size(); ++k) csv += fmt::format(",{}", total[k]);
    csv += "\n";
  }
  return csv;
}

int execute(const SimulateArgs& a) {
  const WorldOptions options = world_options(a.world);
  const auto world = make_world(options);
  const std::string csv = simulate_csv(*world, a.episodes, a.seed);
  write_output(a.out, csv);
  if (!a.out.empty()) {  // the CSV on stdout has no file to sit beside
    nlohmann::ordered_json record = output_record("simulate", a.world, options, a.seed);
    record["episodes"] = a.episodes;
    write_output_record(a.out, record);
  }
  return 0;
}

}  // namespace

std::function<int()> add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* cmd = app.add_subcommand("simulate", "Run a uniformly random policy; one CSV row per episode");
  add_world_options(*cmd, args->world);
  add_scenario_option(*cmd, args->world);
  cmd->add_option("--episodes", args->episodes, "Number of episodes")
      ->check(count_in(0, kMaxSimulateEpisodes))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the run")->check(kCount)->capture_default_str();
  cmd->add_option("--out", args->out,
                  "CSV file to write (default: stdout); its record goes beside it, in OUT.json (the CSV's "
                  "name and .json)")
      ->check(kPath);
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    use_scenario(*cmd, args->world, &args->seed);
    return execute(*args);
  };
}

}  // namespace rpb::app
