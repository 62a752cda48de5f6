#include "output_record.h"

#include "rpb/runs/output.h"

namespace rpb::app {

nlohmann::ordered_json output_record(const std::string& command, const WorldArgs& args,
                                     const WorldOptions& options, std::uint64_t seed) {
  return {{"format", "rpb-output"},
          {"command", command},
          {"rpb_version", RPB_VERSION},
          {"world", options.name},
          {"backend", backend_name(options.backend)},
          {"seed", seed},
          {"scenario", args.scenario_record},
          {"physics", physics_json(options.physics, options.drift)}};
}

std::string output_record_path(const std::string& path) { return path + ".json"; }

void write_output_record(const std::string& path, const nlohmann::ordered_json& record) {
  write_file_atomically(output_record_path(path), record.dump(2) + "\n");
}

}  // namespace rpb::app
