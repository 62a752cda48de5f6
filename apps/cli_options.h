// Command-line pieces the subcommands share: strict validators with one-line messages (numbers
// in documented ranges, non-empty paths), and the options that choose and configure a world
// (their values in rpb/runs/world_args.h, the limits in rpb/runs/limits.h).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "rpb/runs/limits.h"
#include "rpb/runs/world_args.h"

namespace rpb::app {

/// A whole number from `min` to `max`, written in digits alone.
CLI::Validator count_in(std::uint64_t min, std::uint64_t max);
/// A finite real number x with `low` < x <= `high`, or `low` <= x <= `high` when `closed_low`.
CLI::Validator real_in(double low, double high, bool closed_low);
/// A finite real number in `range` (rpb/runs/limits.h).
CLI::Validator real_in(const RealRange& range);

/// A whole number >= 0 of 64 bits (seeds).
extern const CLI::Validator kCount;
/// A whole number from 1 to 2^31 - 1.
extern const CLI::Validator kPositiveCount;
/// A finite real number > 0.
extern const CLI::Validator kPositiveReal;
/// A number in (0, 1].
extern const CLI::Validator kFraction;
/// A number in [0, 1].
extern const CLI::Validator kUnitInterval;
/// A file or folder name: not empty (an empty --out would mean the current folder).
extern const CLI::Validator kPath;

/// Adds --world, --backend, --map, --nonstationary, --relocate-every, --relocate-fraction,
/// --random-layout, --fixed-start, --state and --ticks-per-action to `cmd`.
void add_world_options(CLI::App& cmd, WorldArgs& args);

}  // namespace rpb::app
