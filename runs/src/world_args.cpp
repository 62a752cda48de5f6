#include "rpb/runs/world_args.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "rpb/runs/limits.h"
#include "rpb/worlds/input.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/parse.h"

namespace rpb {

WorldOptions world_options(const WorldArgs& args, StateEncoding fallback) {
  // The command line's ranges with its messages, for every caller (rpb/runs/limits.h).
  check_count("--relocate-every", args.relocate_every, 1, kMaxIntervalEpisodes);
  check_real("--relocate-fraction", args.relocate_fraction, kRelocateFractionRange);
  check_count("--ticks-per-action", args.ticks_per_action, 1, kMaxTicksPerAction);
  check_real("--action-seconds", args.action_seconds, kActionSecondsRange);
  check_real("--mass", args.mass, kMassRange);
  check_real("--thrust", args.thrust, kNonNegativePhysicalRange);
  check_real("--friction", args.friction, kNonNegativePhysicalRange);
  check_real("--restitution", args.restitution, kRestitutionRange);
  check_real("--direction-noise", args.direction_noise, kDirectionNoiseRange);
  check_real("--magnitude-noise", args.magnitude_noise, kMagnitudeNoiseRange);
  check_real("--still-speed", args.still_speed, kNonNegativePhysicalRange);
  check_real("--current", args.current, kCurrentRange);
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
  if (!args.map.empty())
    options.layout = args.map_text ? parse_map(*args.map_text, args.map) : read_map_file(args.map);
  if (args.nonstationary)
    options.relocation = {.every_episodes = args.relocate_every, .fraction = args.relocate_fraction};
  options.physics.ticks_per_action = args.ticks_per_action;
  options.physics.action_seconds = args.action_seconds;
  options.physics.agent_mass = args.mass;
  const auto dynamics = parse_dynamics(args.dynamics);
  if (!dynamics)
    throw std::invalid_argument(
        fmt::format("unknown dynamics '{}' (expected servo or force)", excerpt(args.dynamics)));
  options.physics.dynamics = *dynamics;
  if (args.velocity_state != "on" && args.velocity_state != "off")
    throw std::invalid_argument(
        fmt::format("--velocity-state must be on or off, got '{}'", excerpt(args.velocity_state)));
  options.physics.force = {.thrust = args.thrust,
                           .friction = args.friction,
                           .restitution = args.restitution,
                           .direction_noise = args.direction_noise,
                           .magnitude_noise = args.magnitude_noise,
                           .still_speed = args.still_speed,
                           .velocity_state = args.velocity_state == "on",
                           .current_per_depth = args.current};
  // `--drift none` alone clears the drift a scenario gave (docs/physics.md, "Phenomena and physical drift").
  if (!drift_cleared(args))
    for (const std::string& d : args.drift) {
      if (d == "none")
        throw std::invalid_argument("--drift none clears the drift and takes no other --drift");
      const Drift drift = parse_drift(d);
      for (const Drift& other : options.drift)
        if (other.parameter == drift.parameter && other.thruster == drift.thruster)
          throw std::invalid_argument(
              fmt::format("--drift '{}' drifts '{}' a second time (one drift per parameter)", excerpt(d),
                          excerpt(d.substr(0, d.find('=')))));
      options.drift.push_back(drift);
    }
  if (args.debris != "on" && args.debris != "off")
    throw std::invalid_argument(fmt::format("--debris must be on or off, got '{}'", excerpt(args.debris)));
  options.debris = args.debris == "on";
  // The world's debris, here already so that outputs record them (make_world takes them again).
  if (options.debris) options.physics.force.debris = world_definition(args.world).debris;
  if (args.pursuit != "on" && args.pursuit != "off")
    throw std::invalid_argument(fmt::format("--pursuit must be on or off, got '{}'", excerpt(args.pursuit)));
  options.pursuit = args.pursuit == "on";
  if (options.pursuit) options.physics.force.pursuit = world_definition(args.world).pursuit;
  return options;
}

namespace {

// In the order of DriftParameter, the thruster's four names in its place.
constexpr const char* kDriftNames[] = {"friction",      "thrust",        "mass",           "current",
                                       "thruster-east", "thruster-west", "thruster-north", "thruster-south",
                                       "restitution",   "debris-mass",   "debris-grip"};
constexpr int kThrusterName = 4;  // the first thruster's index in kDriftNames
constexpr int kDriftNameCount = sizeof kDriftNames / sizeof kDriftNames[0];

}  // namespace

bool drift_cleared(const WorldArgs& args) { return args.drift.size() == 1 && args.drift.front() == "none"; }

std::string drift_name(const Drift& d) {
  const int p = static_cast<int>(d.parameter), thruster = static_cast<int>(DriftParameter::kThruster);
  if (p == thruster) return kDriftNames[kThrusterName + d.thruster];
  return kDriftNames[p < thruster ? p : p + kActionCount - 1];
}

Drift parse_drift(const std::string& text, const std::string& name_in_messages) {
  const auto bad = [&] {
    return std::invalid_argument(
        fmt::format("{} '{}' must be PARAMETER=LOW:HIGH,every=N (PARAMETER friction, thrust, mass, current, "
                    "thruster-east/-west/-north/-south, restitution, debris-mass or debris-grip)",
                    name_in_messages, excerpt(text)));
  };
  const auto eq = text.find('='), colon = text.find(':'), comma = text.find(",every=");
  if (eq == std::string::npos || colon == std::string::npos || comma == std::string::npos || !(eq < colon) ||
      !(colon < comma))
    throw bad();
  Drift d;
  const std::string name = text.substr(0, eq);
  int index = -1;
  for (int i = 0; i < kDriftNameCount; ++i)
    if (name == kDriftNames[i]) index = i;
  if (index < 0) throw bad();
  const bool thruster = index >= kThrusterName && index < kThrusterName + kActionCount;
  d.parameter = thruster                ? DriftParameter::kThruster
                : index < kThrusterName ? static_cast<DriftParameter>(index)
                                        : static_cast<DriftParameter>(index - kActionCount + 1);
  d.thruster = thruster ? index - kThrusterName : 0;
  const auto low = parse_number(text.substr(eq + 1, colon - eq - 1));
  const auto high = parse_number(text.substr(colon + 1, comma - colon - 1));
  const auto every = parse_count(text.substr(comma + 7));
  if (!low || !high || !every || *every < 1 || *every > static_cast<long long>(kMaxIntervalEpisodes))
    throw bad();
  d.low = *low;
  d.high = *high;
  d.every_episodes = static_cast<int>(*every);
  // The world's own checks (check_options), here so that a scenario's message has its line.
  if (!std::isfinite(d.low) || !std::isfinite(d.high) || d.low > d.high)
    throw std::invalid_argument(
        fmt::format("{} '{}' needs finite LOW <= HIGH", name_in_messages, excerpt(text)));
  if ((d.parameter == DriftParameter::kMass || d.parameter == DriftParameter::kDebrisMass) && d.low <= 0)
    throw std::invalid_argument(
        fmt::format("{} '{}': a mass must stay above 0", name_in_messages, excerpt(text)));
  if (d.parameter == DriftParameter::kRestitution && d.high > 1)
    throw std::invalid_argument(
        fmt::format("{} '{}': a restitution must stay within [0, 1]", name_in_messages, excerpt(text)));
  if (d.parameter != DriftParameter::kCurrent && d.low < 0)
    throw std::invalid_argument(
        fmt::format("{} '{}': {} must stay at or above 0", name_in_messages, excerpt(text), name));
  return d;
}

nlohmann::ordered_json physics_json(const PhysicsSettings& p, const std::vector<Drift>& drift) {
  nlohmann::ordered_json j = {{"dynamics", dynamics_name(p.dynamics)},
                              {"ticks_per_action", p.ticks_per_action},
                              {"action_seconds", p.action_seconds},
                              {"mass_kg", p.agent_mass}};
  if (p.dynamics == Dynamics::kForce) {
    const ForceSettings& f = p.force;
    j["thrust_n"] = f.thrust;
    j["friction_per_s"] = f.friction;
    j["restitution"] = f.restitution;
    j["direction_noise_rad"] = f.direction_noise;
    j["magnitude_noise"] = f.magnitude_noise;
    j["still_speed_m_per_s"] = f.still_speed;
    j["velocity_state"] = f.velocity_state;
    j["current_m_per_s_per_m"] = f.current_per_depth;
    if (!f.debris.empty()) {  // recorded only when on, so that outputs without debris stay as they were
      nlohmann::ordered_json debris = nlohmann::ordered_json::array();
      for (const Debris& d : f.debris)
        debris.push_back({{"row", d.row},
                          {"col", d.col},
                          {"radius_m", d.radius},
                          {"mass_kg", d.mass},
                          {"friction_per_s", d.friction}});
      j["debris"] = debris;
    }
    if (f.pursuit.zone > 0)  // likewise
      j["pursuit"] = {{"kind", kind_info(f.pursuit.kind).name},
                      {"zone_m", f.pursuit.zone},
                      {"speed_m_per_s", f.pursuit.speed}};
    nlohmann::ordered_json drifts = nlohmann::ordered_json::array();
    for (const Drift& d : drift)
      drifts.push_back({{"parameter", drift_name(d)},
                        {"low", d.low},
                        {"high", d.high},
                        {"every_episodes", d.every_episodes},
                        {"rule", "drawn uniform in [low, high] from the world's seeded generator"}});
    j["drift"] = drifts;
  }
  return j;
}

}  // namespace rpb
