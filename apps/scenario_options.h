// The command line's side of scenario files (rpb/runs/scenario.h holds the reader): the
// `--scenario FILE` option, and reading the file into a command's arguments where the command
// line did not give a value.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>

#include "rpb/runs/scenario.h"

namespace rpb::app {

/// Adds `--scenario FILE` to `cmd` (into args.scenario).
void add_scenario_option(CLI::App& cmd, WorldArgs& args);

/// Whether `cmd` was given `option` (an option it does not have is not given).
OptionGiven given_on(const CLI::App& cmd);

/// use_scenario (rpb/runs/scenario.h) with the options `cmd` was given.
void use_scenario(const CLI::App& cmd, WorldArgs& args, std::uint64_t* seed);

}  // namespace rpb::app
