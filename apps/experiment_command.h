// The `experiment` and `merge` subcommands: the paper's five experiments as resumable,
// shardable sets of runs (docs/experiments.md).
//
// An experiment is a list of cells (world x condition), each of R runs; a unit is one run of one
// cell. Every unit's result is written atomically to DIR/<experiment>/<world>/<condition>/
// run-NNN.json, so a restarted experiment skips finished units, and `--shard K/N` runs only the
// units whose index is K-1 modulo N. Once every unit is present, the aggregates (results.json,
// runs.csv, prefs.csv) are written from the unit files alone: identical bytes whether the units
// came from one process or from merged shards.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rpb::app {

/// Adds `experiment` and `merge`; the returned callable runs whichever was given (-1: neither).
std::function<int()> add_experiment_commands(CLI::App& app);

}  // namespace rpb::app
