#include "world_args.h"

#include <fmt/format.h>

#include <stdexcept>

#include "rpb/worlds/input.h"
#include "rpb/worlds/map_file.h"

namespace rpb::app {

WorldOptions world_options(const WorldArgs& args, StateEncoding fallback) {
  WorldOptions options{.name = args.world,
                       .random_layout = args.random_layout,
                       .fixed_start = args.fixed_start,
                       .state = fallback};
  if (!args.state.empty()) {
    const auto state = parse_state_encoding(args.state);
    if (!state)
      throw std::invalid_argument(
          fmt::format("unknown state encoding '{}' (expected markov or paper)", excerpt(args.state)));
    options.state = *state;
  }
  const auto backend = parse_backend(args.backend);
  if (!backend)
    throw std::invalid_argument(
        fmt::format("unknown backend '{}' (expected bullet or grid)", excerpt(args.backend)));
  options.backend = *backend;
  if (!args.map.empty()) options.layout = read_map_file(args.map);
  if (args.nonstationary)
    options.relocation = {.every_episodes = args.relocate_every, .fraction = args.relocate_fraction};
  options.physics.ticks_per_action = args.ticks_per_action;
  return options;
}

}  // namespace rpb::app
