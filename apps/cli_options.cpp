#include "cli_options.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <optional>

#include "rpb/worlds/input.h"
#include "rpb/worlds/parse.h"

namespace rpb::app {

CLI::Validator count_in(std::uint64_t min, std::uint64_t max) {
  return CLI::Validator(
      [min, max](std::string& s) -> std::string {
        const std::optional<std::uint64_t> v = parse_count(s);
        if (!v || *v < min || *v > max)
          return fmt::format("must be a whole number from {} to {}, got '{}'", min, max, excerpt(s));
        return {};
      },
      fmt::format("{}..{}", min, max));
}

CLI::Validator real_in(double low, double high, bool closed_low) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        const std::optional<double> v = parse_number(s);
        if (!v || !std::isfinite(*v) || *v > high || *v < low || (!closed_low && *v == low))
          return fmt::format("must be a number in {}{}, {}], got '{}'", closed_low ? "[" : "(", low, high,
                             excerpt(s));
        return {};
      },
      fmt::format("{}{},{}]", closed_low ? "[" : "(", low, high));
}

const CLI::Validator kCount = count_in(0, std::numeric_limits<std::uint64_t>::max());
const CLI::Validator kPositiveCount = count_in(1, std::numeric_limits<int>::max());
const CLI::Validator kPositiveReal(
    [](std::string& s) -> std::string {
      const std::optional<double> v = parse_number(s);
      if (!v || !(*v > 0) || !std::isfinite(*v))
        return fmt::format("must be a number > 0, got '{}'", excerpt(s));
      return {};
    },
    "X>0");
const CLI::Validator kFraction = real_in(0, 1, false);
const CLI::Validator kUnitInterval = real_in(0, 1, true);
const CLI::Validator kPath([](std::string& s) -> std::string { return s.empty() ? "must not be empty" : ""; },
                           "PATH");

void add_world_options(CLI::App& cmd, WorldArgs& args) {
  cmd.add_option("--world", args.world, "World: " + world_list())->capture_default_str();
  cmd.add_option("--backend", args.backend, "Motion backend: bullet or grid")->capture_default_str();
  cmd.add_option("--map", args.map, "A map file to use instead of the canonical layout")->check(kPath);
  cmd.add_flag("--nonstationary", args.nonstationary,
               "Move a fraction of the objects every --relocate-every episodes");
  cmd.add_option("--relocate-every", args.relocate_every, "Episodes between relocations")
      ->check(kPositiveCount)
      ->capture_default_str();
  cmd.add_option("--relocate-fraction", args.relocate_fraction, "Fraction of objects that move")
      ->check(kFraction)
      ->capture_default_str();
  cmd.add_flag("--random-layout", args.random_layout, "Draw a random layout from the seed");
  cmd.add_flag("--fixed-start", args.fixed_start, "Keep the map's start (sar draws one per run otherwise)");
  cmd.add_option("--state", args.state, "State encoding: markov (default) or paper (the paper's tuples)");
  cmd.add_option("--ticks-per-action", args.ticks_per_action, "Physics ticks per action (bullet)")
      ->check(count_in(1, kMaxTicksPerAction))
      ->capture_default_str();
}

}  // namespace rpb::app
