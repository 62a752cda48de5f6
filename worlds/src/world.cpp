#include "rpb/worlds/world.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rpb/worlds/input.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/registry.h"
#include "rpb/worlds/rules.h"

namespace rpb {

std::uint64_t items_of_kind(const Layout& layout, ItemKind kind) {
  std::uint64_t mask = 0;
  for (std::size_t i = 0; i < layout.items.size(); ++i)
    if (layout.items[i].kind == kind) mask |= std::uint64_t{1} << i;
  return mask;
}

Move grid_move(const Layout& layout, int cell, int action, std::int64_t step) {
  const int n = neighbour(layout, cell, action);
  const int to = (n < 0 || layout.is_solid(n)) ? cell : n;
  std::uint64_t touched = 0;
  for (std::size_t i = 0; i < layout.items.size(); ++i)
    if (item_cell_at(layout.items[i], step + 1) == to) touched |= std::uint64_t{1} << i;
  return {.from = cell, .cell = to, .touched = touched};
}

std::optional<Backend> parse_backend(std::string_view name) {
  if (name == "grid") return Backend::kGrid;
  if (name == "bullet") return Backend::kBullet;
  return std::nullopt;
}

std::string_view backend_name(Backend backend) { return backend == Backend::kGrid ? "grid" : "bullet"; }

std::optional<Dynamics> parse_dynamics(std::string_view name) {
  if (name == "servo") return Dynamics::kServo;
  if (name == "force") return Dynamics::kForce;
  return std::nullopt;
}

std::string_view dynamics_name(Dynamics dynamics) { return dynamics == Dynamics::kForce ? "force" : "servo"; }

double drift_value(const PhysicsSettings& physics, const Drift& drift) {
  switch (drift.parameter) {
    case DriftParameter::kFriction:
      return physics.force.friction;
    case DriftParameter::kThrust:
      return physics.force.thrust;
    case DriftParameter::kMass:
      return physics.agent_mass;
    case DriftParameter::kCurrent:
      return physics.force.current_per_depth;
    case DriftParameter::kThruster:
      return physics.force.thruster[static_cast<std::size_t>(drift.thruster)];
    case DriftParameter::kRestitution:
      return physics.force.restitution;
    case DriftParameter::kDebrisMass:
      return physics.force.debris.empty() ? 0.0 : physics.force.debris.front().mass;
    case DriftParameter::kDebrisGrip:
      return physics.force.debris.empty() ? 0.0 : physics.force.debris.front().grip;
  }
  return 0.0;
}

std::optional<StateEncoding> parse_state_encoding(std::string_view name) {
  if (name == "markov") return StateEncoding::kMarkov;
  if (name == "paper") return StateEncoding::kPaper;
  return std::nullopt;
}

std::string_view state_encoding_name(StateEncoding encoding) {
  return encoding == StateEncoding::kPaper ? "paper" : "markov";
}

namespace {

constexpr double kMaxDirectionNoise = 1.5707963267948966;  // pi / 2: a thrust never points backwards

void check_options(const WorldOptions& o) {
  const PhysicsSettings& p = o.physics;
  if (o.relocation.every_episodes < 0)
    throw std::invalid_argument("relocation interval must not be negative");
  if (!(o.relocation.fraction > 0.0 && o.relocation.fraction <= 1.0))
    throw std::invalid_argument("relocation fraction must be in (0, 1]");
  if (p.ticks_per_action < 1 || p.ticks_per_action > kMaxTicksPerAction)
    throw std::invalid_argument(fmt::format("ticks per action must be 1 to {}", kMaxTicksPerAction));
  if (!(p.action_seconds > 0.0) || !(p.agent_mass > 0.0) || !(p.max_speed_factor >= 1.0))
    throw std::invalid_argument("action duration and agent mass must be positive, speed factor >= 1");
  if (!(p.agent_radius > 0.0 && p.agent_radius < 0.5) || !(p.sensor_radius > 0.0) ||
      !(p.agent_radius + p.sensor_radius < 1.0))
    throw std::invalid_argument("agent radius must be in (0, 0.5) m and agent + sensor radius below 1 m");
  for (const Drift& d : o.drift) {
    if (p.dynamics != Dynamics::kForce)
      throw std::invalid_argument("physical drift needs the force dynamics");
    if (d.every_episodes < 1) throw std::invalid_argument("a drift's interval must be at least one episode");
    if (!std::isfinite(d.low) || !std::isfinite(d.high) || d.low > d.high)
      throw std::invalid_argument("a drift's range must be finite, low <= high");
    const bool positive = d.parameter == DriftParameter::kMass;
    if (d.parameter != DriftParameter::kCurrent && (d.low < 0 || (positive && d.low <= 0)))
      throw std::invalid_argument(
          "a drift of mass must stay above 0, of friction, thrust or a thruster at or above 0");
    if (d.parameter == DriftParameter::kThruster && (d.thruster < 0 || d.thruster >= kActionCount))
      throw std::invalid_argument("a drifting thruster is 0 (east) to 3 (south)");
    if ((d.parameter == DriftParameter::kDebrisMass && d.low <= 0) ||
        (d.parameter == DriftParameter::kRestitution && d.high > 1))
      throw std::invalid_argument("a drift of debris mass must stay above 0, of restitution within [0, 1]");
    const bool debris =
        d.parameter == DriftParameter::kDebrisMass || d.parameter == DriftParameter::kDebrisGrip;
    if (debris && !o.debris && p.force.debris.empty())
      throw std::invalid_argument("a drift of the debris needs rolling debris (--debris on)");
  }
  if ((o.debris || !p.force.debris.empty()) &&
      (p.dynamics != Dynamics::kForce || o.backend == Backend::kGrid))
    throw std::invalid_argument("rolling debris needs the force dynamics (--dynamics force)");
  for (const Debris& d : p.force.debris)
    if (!(d.radius > 0 && d.radius < 0.5) || !(d.mass > 0 && std::isfinite(d.mass)) ||
        !(d.friction >= 0 && std::isfinite(d.friction)) || !(d.grip >= 0 && std::isfinite(d.grip)) ||
        !(d.rolling_friction >= 0 && std::isfinite(d.rolling_friction)) ||
        !(d.restitution >= 0 && d.restitution <= 1))
      throw std::invalid_argument(
          "a debris body needs a radius in (0, 0.5) m, a finite mass > 0, friction, grip and rolling "
          "friction >= 0 and a restitution in [0, 1]");
  const Pursuit& chase = p.force.pursuit;
  if ((o.pursuit || chase.zone != 0) && (p.dynamics != Dynamics::kForce || o.backend == Backend::kGrid))
    throw std::invalid_argument("pursuing enemies need the force dynamics (--dynamics force)");
  if (chase.zone != 0 && !(chase.zone > 0 && std::isfinite(chase.zone) && chase.speed > 0 &&
                           std::isfinite(chase.speed) && chase.mass > 0 && std::isfinite(chase.mass)))
    throw std::invalid_argument(
        "a pursuit needs a finite zone >= 0 m, a finite speed > 0 m/s and a mass > 0 kg");
  if (p.dynamics != Dynamics::kForce) return;
  if (o.backend == Backend::kGrid) throw std::invalid_argument("force dynamics needs the bullet backend");
  const ForceSettings& f = p.force;
  auto finite_at_least = [](double v, double low) { return std::isfinite(v) && v >= low; };
  if (!finite_at_least(f.thrust, 0) || !finite_at_least(f.friction, 0) || !finite_at_least(f.still_speed, 0))
    throw std::invalid_argument("thrust, friction and still speed must be finite and not negative");
  if (!std::isfinite(f.current_per_depth)) throw std::invalid_argument("the current must be finite");
  if (f.steps_per_tick < 1 || p.ticks_per_action * f.steps_per_tick > kMaxTicksPerAction)
    throw std::invalid_argument(fmt::format(
        "steps per tick must be at least 1 and ticks times steps at most {}", kMaxTicksPerAction));
  if (!finite_at_least(f.gravity, 0)) throw std::invalid_argument("gravity must be finite and not negative");
  for (const double t : f.thruster)
    if (!finite_at_least(t, 0))
      throw std::invalid_argument("thruster factors must be finite and not negative");
  if (!(f.restitution >= 0 && f.restitution <= 1))
    throw std::invalid_argument("restitution must be in [0, 1]");
  if (!(f.direction_noise >= 0 && f.direction_noise <= kMaxDirectionNoise) ||
      !(f.magnitude_noise >= 0 && f.magnitude_noise < 1))
    throw std::invalid_argument("direction noise must be in [0, pi/2] rad and magnitude noise in [0, 1)");
}

}  // namespace

std::unique_ptr<World> make_world(const WorldOptions& options) {
  const std::string& name = options.name.empty() ? default_world() : options.name;
  const WorldDefinition& definition = world_definition(name);
  check_options(options);
  Layout layout = options.layout ? *options.layout : canonical_layout(name);
  if (layout.world != name)
    throw std::invalid_argument(fmt::format("the map is for world '{}', not '{}'", layout.world, name));
  if (const std::string problem = layout_problem(layout); !problem.empty())
    throw std::invalid_argument(fmt::format("invalid layout: {}", problem));
  WorldOptions built = options;
  if (options.debris) {
    if (definition.debris.empty())
      throw std::invalid_argument(fmt::format("world '{}' has no rolling debris", name));
    built.physics.force.debris = definition.debris;
  }
  if (options.pursuit) {
    if (!(definition.pursuit.zone > 0))
      throw std::invalid_argument(fmt::format("world '{}' has no pursuing enemies", name));
    built.physics.force.pursuit = definition.pursuit;
  }
  for (const Debris& d : built.physics.force.debris)
    if (d.row < 0 || d.row >= layout.rows || d.col < 0 || d.col >= layout.cols)
      throw std::invalid_argument(fmt::format("debris at row {}, column {} lies outside the {} x {} map",
                                              d.row, d.col, layout.rows, layout.cols));
  auto world = definition.make(built, std::move(layout));
  if (const int states = world->spec().state_count; states > kMaxStates)
    throw std::invalid_argument(
        fmt::format("the layout has {} states; a world has at most {}", states, kMaxStates));
  return world;
}

}  // namespace rpb
