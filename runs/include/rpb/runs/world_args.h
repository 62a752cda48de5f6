// The options that choose and configure a world, as the command line and the Python package take
// them (names unparsed), and the one function that turns them into WorldOptions with one-line
// messages.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rpb/worlds/registry.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// Options every world-running subcommand shares.
struct WorldArgs {
  std::string world = default_world();
  std::string backend = "bullet";
  std::string map;
  /// The map's contents where they came with a scenario (read with it, or stored in a record):
  /// parsed instead of reading `map`, which then only names them. Empty: read `map`.
  std::optional<std::string> map_text;
  bool nonstationary = false;
  int relocate_every = 100;
  double relocate_fraction = 0.25;
  bool random_layout = false;
  bool fixed_start = false;
  std::string state;  ///< "markov", "paper", or empty: the subcommand's default.
  int ticks_per_action = PhysicsSettings{}.ticks_per_action;
  double action_seconds = PhysicsSettings{}.action_seconds;
  double mass = PhysicsSettings{}.agent_mass;
  std::string dynamics = "servo";  ///< "servo" or "force".
  double thrust = ForceSettings{}.thrust;
  double friction = ForceSettings{}.friction;
  double restitution = ForceSettings{}.restitution;
  double direction_noise = ForceSettings{}.direction_noise;
  double magnitude_noise = ForceSettings{}.magnitude_noise;
  double still_speed = ForceSettings{}.still_speed;
  double current = ForceSettings{}.current_per_depth;  ///< m/s per metre of depth.
  std::vector<std::string> drift;                      ///< "PARAMETER=LOW:HIGH,every=N" each (parse_drift).
  std::string velocity_state = "on";  ///< "on" or "off": the force dynamics' state holds the velocity class.
  std::string debris = "off";         ///< "on" or "off": the force dynamics rolls the world's debris.
  std::string pursuit = "off";  ///< "on" or "off": the world's enemies pursue the agent (force dynamics).
  std::string scenario;         ///< The scenario file the values came from (empty: none).
  nlohmann::ordered_json scenario_record;  ///< What outputs record of it (null: none).
};

/// The WorldOptions the arguments ask for (an empty --state is `fallback`); throws
/// std::invalid_argument or MapError.
WorldOptions world_options(const WorldArgs& args, StateEncoding fallback = StateEncoding::kMarkov);

/// Parses a drift "PARAMETER=LOW:HIGH,every=N", PARAMETER one of friction, thrust, mass, current,
/// thruster-east, thruster-west, thruster-north, thruster-south, LOW <= HIGH finite (a mass above
/// 0, any other but the current at or above 0); throws std::invalid_argument whose message names
/// the value as `name_in_messages` ("--drift", or a scenario's "'drift' entry").
Drift parse_drift(const std::string& text, const std::string& name_in_messages = "--drift");

/// Whether the drift is `--drift none` alone: no drift, over a scenario's.
bool drift_cleared(const WorldArgs& args);

/// A drift's parameter as --drift names it ("friction", "thruster-east", ...).
std::string drift_name(const Drift& drift);

/// The physical settings a world ran with, as outputs record them: the dynamics, and the force
/// dynamics' parameters (with units in their names) where it is the force dynamics.
nlohmann::ordered_json physics_json(const PhysicsSettings& physics, const std::vector<Drift>& drift = {});

}  // namespace rpb
