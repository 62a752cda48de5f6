// The `rpb` command line: subcommands over the library, each error one line on stderr and a
// non-zero exit.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "output.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/world.h"
#include "simulate.h"

namespace {

using rpb::WorldOptions;

// A whole number >= 0 written in digits (CLI11's own range checks print the whole double range).
const CLI::Validator kCount(
    [](std::string& s) -> std::string {
      if (s.empty() || s.size() > 19 || s.find_first_not_of("0123456789") != std::string::npos)
        return "must be a whole number >= 0, got '" + s + "'";
      return {};
    },
    "COUNT");

// A whole number >= 1.
const CLI::Validator kPositiveCount(
    [](std::string& s) -> std::string {
      if (!kCount(s).empty() || s.find_first_not_of('0') == std::string::npos)
        return "must be a whole number >= 1, got '" + s + "'";
      return {};
    },
    "N>=1");

// A finite real number > 0.
const CLI::Validator kPositiveReal(
    [](std::string& s) -> std::string {
      double v = 0;
      if (!CLI::detail::lexical_cast(s, v) || !(v > 0) || !std::isfinite(v))
        return "must be a number > 0, got '" + s + "'";
      return {};
    },
    "X>0");

// A fraction in (0, 1].
const CLI::Validator kFraction(
    [](std::string& s) -> std::string {
      double v = 0;
      if (!CLI::detail::lexical_cast(s, v) || !(v > 0 && v <= 1))
        return "must be a number in (0, 1], got '" + s + "'";
      return {};
    },
    "(0,1]");

// Options every world-running subcommand shares.
struct WorldArgs {
  std::string world = "sar";
  std::string backend = "bullet";
  std::string map;
  bool nonstationary = false;
  int relocate_every = 100;
  double relocate_fraction = 0.25;
  bool random_layout = false;
  bool fixed_start = false;
  int ticks_per_action = rpb::PhysicsSettings{}.ticks_per_action;
};

void add_world_options(CLI::App& cmd, WorldArgs& args) {
  cmd.add_option("--world", args.world, "World: sar, dst, dst-convex or rg")->capture_default_str();
  cmd.add_option("--backend", args.backend, "Motion backend: bullet or grid")->capture_default_str();
  cmd.add_option("--map", args.map, "A map file to use instead of the canonical layout");
  cmd.add_flag("--nonstationary", args.nonstationary,
               "Move a fraction of the objects every --relocate-every episodes");
  cmd.add_option("--relocate-every", args.relocate_every, "Episodes between relocations")
      ->check(kPositiveCount)->capture_default_str();
  cmd.add_option("--relocate-fraction", args.relocate_fraction, "Fraction of objects that move")
      ->check(kFraction)->capture_default_str();
  cmd.add_flag("--random-layout", args.random_layout, "Draw a random layout from the seed");
  cmd.add_flag("--fixed-start", args.fixed_start, "Keep the map's start (sar draws one per run otherwise)");
  cmd.add_option("--ticks-per-action", args.ticks_per_action, "Physics ticks per action (bullet)")
      ->check(kPositiveCount)->capture_default_str();
}

WorldOptions world_options(const WorldArgs& args) {
  WorldOptions options{.name = args.world, .random_layout = args.random_layout, .fixed_start = args.fixed_start};
  const auto backend = rpb::parse_backend(args.backend);
  if (!backend) throw std::invalid_argument(fmt::format("unknown backend '{}' (expected bullet or grid)", args.backend));
  options.backend = *backend;
  if (!args.map.empty()) options.layout = rpb::read_map_file(args.map);
  if (args.nonstationary)
    options.relocation = {.every_episodes = args.relocate_every, .fraction = args.relocate_fraction};
  options.physics.ticks_per_action = args.ticks_per_action;
  return options;
}

int run_worlds(bool json) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& name : rpb::world_names()) {
    const auto world = rpb::make_world({.name = name, .backend = rpb::Backend::kGrid});
    const rpb::WorldSpec& s = world->spec();
    list.push_back({{"world", s.name}, {"version", s.version}, {"objectives", s.objectives},
                    {"states", s.state_count}, {"actions", s.action_count}, {"step_limit", s.step_limit}});
  }
  if (json) {
    std::cout << list.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{:<12} {:<20} {:>8} {:>8} {:>11} {:>8}\n", "world", "objectives", "states",
                           "actions", "step_limit", "version");
  for (const auto& w : list) {
    std::string objectives;
    for (const auto& o : w["objectives"]) objectives += (objectives.empty() ? "" : ",") + o.get<std::string>();
    std::cout << fmt::format("{:<12} {:<20} {:>8} {:>8} {:>11} {:>8}\n", w["world"].get<std::string>(), objectives,
                             w["states"].get<int>(), w["actions"].get<int>(), w["step_limit"].get<int>(),
                             w["version"].get<int>());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rpb: multi-objective reinforcement learning in non-stationary physical worlds"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(RPB_VERSION));

  bool worlds_json = false;
  auto* worlds = app.add_subcommand("worlds", "List the worlds with their objectives, states and actions");
  worlds->add_flag("--json", worlds_json, "Print JSON instead of a table");

  WorldArgs sim_args;
  std::int64_t episodes = 10;
  std::uint64_t sim_seed = 0;
  std::string sim_out;
  auto* simulate = app.add_subcommand("simulate", "Run a uniformly random policy; one CSV row per episode");
  add_world_options(*simulate, sim_args);
  simulate->add_option("--episodes", episodes, "Number of episodes")->check(kCount)->capture_default_str();
  simulate->add_option("--seed", sim_seed, "Seed of the run")->check(kCount)->capture_default_str();
  simulate->add_option("--out", sim_out, "CSV file to write (default: stdout)");

  WorldArgs bench_args;
  double seconds = 2.0;
  std::uint64_t bench_seed = 0;
  auto* benchmark = app.add_subcommand("bench", "Measure raw environment steps per second on one core");
  add_world_options(*benchmark, bench_args);
  benchmark->add_option("--seconds", seconds, "Wall time to measure for, seconds")->check(kPositiveReal)->capture_default_str();
  benchmark->add_option("--seed", bench_seed, "Seed")->check(kCount)->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    if (what.empty()) what = e.get_name();
    std::fprintf(stderr, "rpb: error: %s\n", what.c_str());
    return 2;
  }

  try {
    if (worlds->parsed()) return run_worlds(worlds_json);
    if (simulate->parsed()) {
      const auto world = rpb::make_world(world_options(sim_args));
      const std::string csv = rpb::app::simulate_csv(*world, episodes, sim_seed);
      if (sim_out.empty())
        std::cout << csv;
      else
        rpb::app::write_file_atomically(sim_out, csv);
      return 0;
    }
    if (benchmark->parsed()) {
      const auto world = rpb::make_world(world_options(bench_args));
      const auto r = rpb::app::bench(*world, seconds, bench_seed);
      nlohmann::ordered_json out = {{"world", world->spec().name},
                                    {"backend", bench_args.backend},
                                    {"steps_per_second", r.steps_per_second()},
                                    {"steps", r.steps},
                                    {"episodes", r.episodes},
                                    {"seconds", r.seconds},
                                    {"ticks_per_action", bench_args.ticks_per_action}};
      std::cout << out.dump() << "\n";
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rpb: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
