// The record an output file carries beside it: `OUT.json` next to a CSV (`simulate --out`) or a
// video (`render`), holding what produced it — the command, rpb's version, the world and backend,
// the seed, the scenario (path and contents, or null) and the physics it ran with
// (docs/scenarios.md, "What outputs record"). The output itself keeps its own format, so that its
// readers are unchanged.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "rpb/runs/world_args.h"

namespace rpb::app {

/// The record of an output made by `command` (its name) from `args` (after the scenario was
/// applied), built as `options`, from `seed`.
nlohmann::ordered_json output_record(const std::string& command, const WorldArgs& args,
                                     const WorldOptions& options, std::uint64_t seed);

/// The path of the record beside output `path`: `path` + ".json".
std::string output_record_path(const std::string& path);

/// Writes `record` beside output `path`, atomically.
void write_output_record(const std::string& path, const nlohmann::ordered_json& record);

}  // namespace rpb::app
