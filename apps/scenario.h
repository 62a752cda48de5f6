// Scenario files: one JSON file holding what a run's world is (world, map, backend, state
// encoding, dynamics and its physical parameters, non-stationarity) and its seed, validated with
// line-precise errors ("FILE:LINE: message"). docs/worlds.md, "Scenario files", lists the keys.
//
// A command that takes `--scenario FILE` reads it, then lets every option given on the command
// line override the file's value; its outputs record the scenario (path and contents).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "world_args.h"

namespace rpb::app {

/// A scenario as read from its file.
struct Scenario {
  std::string path;                   ///< The file it was read from.
  nlohmann::ordered_json contents;    ///< The file's JSON, as written (outputs record it).
  WorldArgs world;                    ///< The defaults with the file's values.
  std::vector<std::string> options;   ///< The command-line options the file sets ("--thrust", ...).
  std::optional<std::uint64_t> seed;  ///< The file's seed, if it has one.
  std::map<std::string, int> lines;   ///< The line of each key, by its dotted path ("physics.thrust").
};

/// The largest scenario file, bytes.
inline constexpr std::size_t kMaxScenarioBytes = 1 << 20;

/// Reads and validates a scenario file; throws InputError "FILE:LINE: message".
Scenario read_scenario(const std::string& path);

/// Parses and validates scenario text; `path` names it in messages and anchors a relative map.
Scenario parse_scenario(const std::string& text, const std::string& path);

/// Refuses a scenario key outside `allowed` (dotted paths, "physics.ticks_per_action"): throws
/// InputError "FILE:LINE: 'KEY' does not apply to `user` (...)" for the first such key.
void refuse_keys_except(const Scenario& scenario, const std::vector<std::string>& allowed,
                        const std::string& user);

/// Copies into `args` (and `seed`) every value of `scenario` whose option `cmd` was not given.
void apply_scenario(const Scenario& scenario, const CLI::App& cmd, WorldArgs& args, std::uint64_t* seed);

/// Adds `--scenario FILE` to `cmd` (into args.scenario).
void add_scenario_option(CLI::App& cmd, WorldArgs& args);

/// Where args.scenario names a file: reads it, applies it (apply_scenario) and sets
/// args.scenario_record.
void use_scenario(const CLI::App& cmd, WorldArgs& args, std::uint64_t* seed);

/// What outputs record of a scenario: null without one, else its path and contents.
nlohmann::ordered_json scenario_record(const std::optional<Scenario>& scenario);

}  // namespace rpb::app
