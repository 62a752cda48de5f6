// Scenario files: one JSON file holding what a run's world is (world, map, backend, state
// encoding, dynamics and its physical parameters, non-stationarity) and its seed, validated with
// line-precise errors ("FILE:LINE: message"). docs/scenarios.md, "Scenario files", lists the keys.
//
// A command that takes `--scenario FILE` reads it, then lets every option given on the command
// line override the file's value (apply_scenario: the caller says which options were given); its outputs
// record the scenario: its contents and the contents of the map it names, with the path only as information
// (docs/scenarios.md, "What outputs record").
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rpb/runs/world_args.h"

namespace rpb {

/// A scenario as read from its file.
struct Scenario {
  std::string path;                   ///< The file it was read from (information: records compare contents).
  nlohmann::ordered_json contents;    ///< The file's JSON, as written (outputs record it).
  WorldArgs world;                    ///< The defaults with the file's values.
  std::vector<std::string> options;   ///< The command-line options the file sets ("--thrust", ...).
  std::optional<std::uint64_t> seed;  ///< The file's seed, if it has one.
  std::map<std::string, int> lines;   ///< The line of each key, by its dotted path ("physics.thrust").
};

/// The largest scenario file, bytes.
inline constexpr std::size_t kMaxScenarioBytes = 1 << 20;

/// Reads and validates a scenario file, and reads the map file it names (into world.map_text);
/// throws InputError "FILE:LINE: message" (a map that cannot be read: "MAP: message").
Scenario read_scenario(const std::string& path);

/// The scenario an output recorded (scenario_record): parsed from the stored contents, with the
/// stored map contents where the record holds them (a record without them reads the map file, as
/// named relative to the recorded path). Reads no scenario file. Throws InputError naming `source`.
Scenario scenario_from_record(const nlohmann::ordered_json& record, const std::string& source);

/// The first difference between two scenario records' contents and map contents (paths are
/// information, not compared), as "'physics.thrust' 12, not 16" (the first record's value first),
/// or empty when they hold the same scenario.
std::string scenario_difference(const nlohmann::ordered_json& recorded, const nlohmann::ordered_json& wanted);

/// Parses and validates scenario text; `path` names it in messages and anchors a relative map.
Scenario parse_scenario(const std::string& text, const std::string& path);

/// Refuses a scenario key outside `allowed` (dotted paths, "physics.ticks_per_action"): throws
/// InputError "FILE:LINE: 'KEY' does not apply to `user` (...)" for the first such key.
void refuse_keys_except(const Scenario& scenario, const std::vector<std::string>& allowed,
                        const std::string& user);

/// Whether a command-line option ("--thrust", "--seed") was given: the command line's values
/// override a scenario's.
using OptionGiven = std::function<bool(const std::string& option)>;

/// The options in `given` (a caller that knows them as a list: Python's keywords).
OptionGiven given_among(std::vector<std::string> given);

/// Copies into `args` (and `seed`) every value of `scenario` whose option was not `given`.
void apply_scenario(const Scenario& scenario, const OptionGiven& given, WorldArgs& args, std::uint64_t* seed);

/// Refuses a setting only the force dynamics reads (thrust, friction, ...) that was `given` on the
/// command line or set by `scenario` (null: none) while args.dynamics is servo: "--thrust needs
/// --dynamics force" or "FILE:LINE: 'physics.thrust' needs --dynamics force" (docs/physics.md,
/// "Dynamics: servo and force"). A default nobody gave is never refused.
void refuse_force_only_under_servo(const OptionGiven& given, const WorldArgs& args, const Scenario* scenario);

/// Where args.scenario names a file: reads it, applies it (apply_scenario) and sets
/// args.scenario_record; then, with or without a scenario, refuse_force_only_under_servo.
void use_scenario(const OptionGiven& given, WorldArgs& args, std::uint64_t* seed);

/// What outputs record of a scenario: null without one, else {"path", "contents"} and, where it
/// names a map, "map": {"path", "contents"} (the map file's text).
nlohmann::ordered_json scenario_record(const std::optional<Scenario>& scenario);

}  // namespace rpb
