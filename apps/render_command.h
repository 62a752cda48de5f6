// The `render` subcommand: episode videos of a saved policy, a freshly trained one, or a random
// policy, through the render library.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rpb::app {

/// Adds `render` to the command line; the returned callable executes it after parsing (-1 when
/// the subcommand was not given).
std::function<int()> add_render_command(CLI::App& app);

}  // namespace rpb::app
