#include "scenario_options.h"

#include <string>

namespace rpb::app {

void add_scenario_option(CLI::App& cmd, WorldArgs& args) {
  cmd.add_option("--scenario", args.scenario,
                 "A scenario file (JSON: world, map, dynamics, physics, non-stationarity, seed); "
                 "options given here override it")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string { return s.empty() ? "must not be empty" : ""; }, "FILE"));
}

OptionGiven given_on(const CLI::App& cmd) {
  return [&cmd](const std::string& option) {
    const CLI::Option* o = cmd.get_option_no_throw(option);
    return o != nullptr && o->count() > 0;
  };
}

void use_scenario(const CLI::App& cmd, WorldArgs& args, std::uint64_t* seed) {
  rpb::use_scenario(given_on(cmd), args, seed);
}

}  // namespace rpb::app
