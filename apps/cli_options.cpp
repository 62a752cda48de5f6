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
        if (!v || *v < min || *v > max) return count_message(min, max, s);
        return {};
      },
      fmt::format("{}..{}", min, max));
}

CLI::Validator real_in(double low, double high, bool closed_low) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        const std::optional<double> v = parse_number(s);
        const RealRange range{low, high, closed_low};
        if (!v || !in_range(range, *v)) return range_message(range, s);
        return {};
      },
      fmt::format("{}{},{}]", closed_low ? "[" : "(", low, high));
}

CLI::Validator real_in(const RealRange& range) { return real_in(range.low, range.high, range.closed_low); }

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
      ->check(count_in(1, kMaxIntervalEpisodes))
      ->capture_default_str();
  cmd.add_option("--relocate-fraction", args.relocate_fraction, "Fraction of objects that move")
      ->check(real_in(kRelocateFractionRange))
      ->capture_default_str();
  cmd.add_flag("--random-layout", args.random_layout, "Draw a random layout from the seed");
  cmd.add_flag("--fixed-start", args.fixed_start,
               "Keep the map's start (a world that draws a start per run otherwise)");
  cmd.add_option("--state", args.state, "State encoding: markov (default) or paper (the paper's tuples)");
  cmd.add_option("--ticks-per-action", args.ticks_per_action, "Physics ticks per action (bullet)")
      ->check(count_in(1, kMaxTicksPerAction))
      ->capture_default_str();
  cmd.add_option("--action-seconds", args.action_seconds,
                 "Simulated duration of one action, seconds (bullet)")
      ->check(real_in(kActionSecondsRange))
      ->capture_default_str();
  cmd.add_option("--mass", args.mass, "Agent mass, kilograms (bullet)")
      ->check(real_in(kMassRange))
      ->capture_default_str();
  cmd.add_option("--dynamics", args.dynamics,
                 "How an action moves the agent (bullet): servo (to the next cell centre, the paper's "
                 "MOMDPs) or force (thrust, momentum, friction, bounces)")
      ->capture_default_str();
  cmd.add_option("--thrust", args.thrust, "Force dynamics: thrust of an action, newtons")
      ->check(real_in(kNonNegativePhysicalRange))
      ->capture_default_str();
  cmd.add_option(
         "--friction", args.friction,
         "Force dynamics: the agent's drag rate k, 1/s (dv/dt = -k v; the agent has no contact friction)")
      ->check(real_in(kNonNegativePhysicalRange))
      ->capture_default_str();
  cmd.add_option("--restitution", args.restitution,
                 "Force dynamics: rebound off walls and obstacles, in [0, 1]")
      ->check(real_in(kRestitutionRange))
      ->capture_default_str();
  cmd.add_option("--direction-noise", args.direction_noise,
                 "Force dynamics: half-width of the uniform thrust-direction error, radians")
      ->check(real_in(kDirectionNoiseRange))
      ->capture_default_str();
  cmd.add_option("--magnitude-noise", args.magnitude_noise,
                 "Force dynamics: half-width of the uniform relative thrust error, in [0, 1)")
      ->check(real_in(kMagnitudeNoiseRange))
      ->capture_default_str();
  cmd.add_option("--still-speed", args.still_speed,
                 "Force dynamics: speed below which the agent counts as still, m/s")
      ->check(real_in(kNonNegativePhysicalRange))
      ->capture_default_str();
  cmd.add_option(
         "--current", args.current,
         "Force dynamics: an eastward floor current growing with depth below the top row, m/s per metre")
      ->check(real_in(kCurrentRange))
      ->capture_default_str();
  cmd.add_option(
      "--drift", args.drift,
      "Force dynamics: a parameter drifting on a schedule, PARAMETER=LOW:HIGH,every=N (friction, thrust, "
      "mass, current, thruster-east/-west/-north/-south, restitution, debris-mass, debris-grip); "
      "repeatable; none: no drift, over a scenario's");
  cmd.add_option(
         "--velocity-state", args.velocity_state,
         "Force dynamics: on (the state holds the velocity class still/E/W/N/S) or off (the cell alone)")
      ->capture_default_str();
  cmd.add_option("--debris", args.debris,
                 "Force dynamics: on (roll the world's debris, which the agent pushes and which block where "
                 "they lie) or off")
      ->capture_default_str();
  cmd.add_option("--pursuit", args.pursuit,
                 "Force dynamics: on (the world's enemies pursue the agent inside their zone) or off")
      ->capture_default_str();
}

}  // namespace rpb::app
