#include "experiment_command.h"

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_options.h"
#include "rpb/learning/experiment.h"
#include "rpb/runs/experiment_engine.h"
#include "rpb/worlds/registry.h"
#include "scenario_options.h"

namespace rpb::app {

std::function<int()> add_experiment_commands(CLI::App& app) {
  auto args = std::make_shared<ExperimentRequest>();
  auto* cmd = app.add_subcommand("experiment", "Run one of the paper's experiments (resumable, shardable)");
  cmd->add_option(
         "name", args->name,
         "phi, robustness, distance, stationary, nonstationary, baselines, init, physical (the comparison "
         "under drifting force dynamics), or all (the first six)")
      ->required();
  cmd->add_option("--config", args->config,
                  "paper (the paper's settings; the verdicts rest on it) or tuned (this project's)")
      ->capture_default_str();
  cmd->add_option("--world", args->world,
                  fmt::format("{}, or all (the paper's {})", world_list(), fmt::join(paper_worlds(), ", ")))
      ->capture_default_str();
  cmd->add_option("--backend", args->backend, "bullet or grid")->capture_default_str();
  cmd->add_option("--scale", args->scale, "paper (the paper's runs and episodes) or quick (a smoke test)")
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "Threads (default: all cores)")->check(count_in(1, kMaxJobs));
  cmd->add_option("--seed", args->seed, "Base seed")->check(kCount)->capture_default_str();
  cmd->add_option("--shard", args->shard, "Run only the K-th of N disjoint shares of the runs: K/N");
  cmd->add_option("--phase", args->phase, "sweeps (phi, robustness, distance), comparisons, or both")
      ->capture_default_str();
  cmd->add_option("--sweeps", args->sweeps,
                  "Folder with the sweeps' results that configure RPB in the comparisons (default: --out)")
      ->check(kPath);
  cmd->add_option("--ticks-per-action", args->ticks_per_action, "Physics ticks per action (bullet)")
      ->check(count_in(1, kMaxTicksPerAction))
      ->capture_default_str();
  cmd->add_option("--runs", args->runs, "physical only: runs per algorithm and world (default: the scale's)")
      ->check(count_in(1, kMaxRuns));
  cmd->add_option("--episodes-per-pref", args->episodes,
                  "physical only: episodes per preference (default: the scale's)")
      ->check(count_in(1, kMaxEpisodesPerPreference));
  cmd->add_option("--scenario", args->scenario,
                  "A scenario file giving the world, backend, ticks per action and seed; options given here "
                  "override it")
      ->check(kPath);
  cmd->add_option("--out", args->out, "Output folder")->required()->check(kPath);

  auto merge_out = std::make_shared<std::string>();
  auto merge_sources = std::make_shared<std::vector<std::string>>();
  auto* merge = app.add_subcommand("merge", "Combine the shard folders of an experiment");
  merge->add_option("--out", *merge_out, "The combined folder")->required()->check(kPath);
  merge->add_option("shards", *merge_sources, "Shard folders")->required()->check(kPath);
  return [cmd, args, merge, merge_out, merge_sources]() -> int {
    if (cmd->parsed()) {
      apply_experiment_scenario(given_on(*cmd), *args);
      const std::string wrote =
          run_experiment(*args, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
      std::printf("%s\n", wrote.c_str());
      return 0;
    }
    if (merge->parsed()) {
      std::printf("%s\n", merge_experiments(*merge_out, *merge_sources).c_str());
      return 0;
    }
    return -1;
  };
}

}  // namespace rpb::app
