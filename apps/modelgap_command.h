// The `modelgap` subcommand: the grid model's exact plan, and a policy learned in each dynamics,
// played in servo and in force dynamics at named parameter settings (docs/measurements.md, "The model
// gap"); one CSV row per world, setting, policy and preference.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rpb::app {

/// Adds `modelgap` to the command line; the returned callable executes it after parsing (-1 when
/// the subcommand was not given).
std::function<int()> add_modelgap_command(CLI::App& app);

}  // namespace rpb::app
