// `rpb golden record` and `rpb golden check`: golden runs that pin a scenario's behaviour in a
// user's own CI (docs/scenarios.md, "Golden runs").
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rpb::app {

/// Adds the `golden` subcommand with `record` and `check`; the callable returns -1 unless given.
std::function<int()> add_golden_command(CLI::App& app);

}  // namespace rpb::app
