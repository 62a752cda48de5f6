// The World interface that learners talk to, in the Gymnasium / EnvPool shape, and the factory
// that builds the registered worlds (registry.h) on either backend.
//
// `reset(seed)` begins an episode and returns the discrete state; `step(action)` returns the next
// state, the reward vector (in the paper's objective order), and separate `terminated` and
// `truncated` flags. A reset with a seed restarts everything (generator, episode count, layout);
// a reset without one continues the run. `spec()` is constant for a world's lifetime;
// `snapshot()` describes the scene for the renderer, `snapshot_at(f)` the scene as it was at
// fraction f of the last action.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rpb/worlds/kinds.h"
#include "rpb/worlds/layout.h"

namespace rpb {

/// The most objectives a world may have; reward vectors never allocate.
inline constexpr int kMaxObjectives = 4;

/// The most discrete states a world may have (a custom map can ask for more): a tabular learner's
/// Q-table of this many states takes about 100 MB.
inline constexpr int kMaxStates = 1 << 20;

/// The most physics ticks an action may take on the Bullet backend.
inline constexpr int kMaxTicksPerAction = 1000;

/// A reward, return or weight vector: one entry per objective, stored inline.
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxObjectives, 1>;

/// Things that happen in an episode, as bits: of StepResult::events for an action, of
/// World::episode_events() for what happened before an episode began. For the HUD and logs;
/// learners never see them.
enum Event : std::uint32_t {
  kEventBump = 1u << 0,        ///< The move was blocked.
  kEventFire = 1u << 1,        ///< The action touched fire.
  kEventRescue = 1u << 2,      ///< A victim was rescued.
  kEventDeath = 1u << 3,       ///< A victim died.
  kEventTreasure = 1u << 4,    ///< A treasure was reached.
  kEventPickUp = 1u << 5,      ///< A resource was picked up.
  kEventAttack = 1u << 6,      ///< The agent was attacked.
  kEventDelivery = 1u << 7,    ///< Resources were brought home.
  kEventRelocation = 1u << 8,  ///< Objects moved to new places before the episode.
  kEventDrift = 1u << 9,       ///< The physical parameters changed before the episode.
};

/// What one action did.
struct StepResult {
  int state = 0;             ///< The discrete state after the action.
  Vector reward;             ///< Reward vector, one entry per objective.
  bool terminated = false;   ///< The episode reached a terminal state of the task.
  bool truncated = false;    ///< The episode hit the step limit without terminating.
  std::uint32_t events = 0;  ///< What happened (Event bits).
};

/// Constant facts about a world.
struct WorldSpec {
  std::string name;                     ///< The world's registered name.
  int version = 1;                      ///< Bumped by any change that can alter learning results.
  std::vector<std::string> objectives;  ///< Objective names, in reward order.
  int state_count = 0;                  ///< Discrete states are 0 .. state_count - 1.
  int action_count = kActionCount;      ///< Actions are 0 .. action_count - 1 (east, west, north, south).
  int step_limit = 0;                   ///< Episodes are truncated after this many actions.
  Vector return_min;                    ///< Lower bound of each objective's undiscounted episode return.
  Vector return_max;                    ///< Upper bound of each objective's undiscounted episode return.
  Vector reward_min;                    ///< Lower bound of each objective's reward on any single action.
  Vector reward_max;                    ///< Upper bound of each objective's reward on any single action.
};

/// One body of a scene snapshot; positions and sizes in metres, the body's centre at (x, y, z).
struct Body {
  BodyKind kind = BodyKind::kWall;
  BodyStatus status = BodyStatus::kPresent;
  double x = 0.0, y = 0.0, z = 0.0;
  double size_x = 1.0, size_y = 1.0, size_z = 1.0;
  double value = 0.0;   ///< Treasure value; 0 for other kinds.
  bool moving = false;  ///< Whether the body moves during an episode.
  /// Its orientation as a unit quaternion (w, x, y, z): a rolling debris ball's turn; the identity
  /// for every other body.
  std::array<double, 4> turn = {1.0, 0.0, 0.0, 0.0};
  int item = -1;  ///< The layout item it is (index into Layout::items); -1 for walls, solids, home, agent.
  /// The action count of the episode at which the body is lost unless reached first (a waiting
  /// victim's death: it dies on that action); -1 when none.
  std::int64_t deadline = -1;
  bool operator==(const Body&) const = default;
};

/// Everything a renderer needs to draw the current moment of an episode.
struct Snapshot {
  std::string world;
  int rows = 0;
  int cols = 0;
  std::int64_t episode = 0;  ///< Episodes begun since the last seeded reset (1 for the first).
  std::int64_t step = 0;     ///< Actions taken in this episode.
  std::vector<Body> bodies;
  std::vector<Floor> floor;  ///< The layout's floors (rows*cols), or empty: flat at z = 0.
};

/// A planning model's view of an episode's moment: the agent's cell and the planning state index.
struct PlanPosition {
  int cell = 0;   ///< The cell of the agent's pose (cell_at).
  int state = 0;  ///< The planning state index of the rules' episode state.
};

/// Called during an action with the fraction of the action elapsed, in (0, 1], and the agent's
/// centre then (metres): once per physics tick on the Bullet backend, once at the end on the grid.
using TickObserver = std::function<void(double fraction, Point agent)>;

struct PhysicsSettings;

/// The interface of every world.
class World {
 public:
  virtual ~World() = default;
  /// Constant description of the world.
  virtual const WorldSpec& spec() const = 0;
  /// Begins an episode; with a seed, restarts the run from that seed. Returns the state.
  virtual int reset(std::optional<std::uint64_t> seed = std::nullopt) = 0;
  /// Takes one action (0 .. action_count - 1) in a running episode.
  virtual StepResult step(int action) = 0;
  /// The same, reporting the agent's motion during the action (for rendering).
  virtual StepResult step_observed(int action, const TickObserver& observer) = 0;
  /// The current scene, for rendering.
  virtual Snapshot snapshot() const = 0;
  /// The scene at `fraction` in (0, 1] of the last action taken by step_observed: the agent where
  /// it was then (from its recorded path), moving hazards where they were, the objects' statuses
  /// as before the action until it completes (fraction 1: the current scene).
  virtual Snapshot snapshot_at(double fraction) const = 0;
  /// The layout in force now (it changes on relocation).
  virtual const Layout& layout() const = 0;
  /// What happened before the current episode began (Event bits: relocation, drift).
  virtual std::uint32_t episode_events() const = 0;
  /// Moves the agent to `cell` at rest, keeping the episode's other state (for tests and tools).
  virtual void teleport(int cell) = 0;
  /// Asks the processor to start loading what the next step() reads, so that a caller stepping
  /// many worlds in turn (WorldBatch) overlaps one world's memory latency with another's work.
  /// Changes nothing observable; the default does nothing.
  virtual void prefetch() const {}
  /// Where the exact planner (rpb/worlds/planning_model.h) would place the episode now: the cell
  /// of the agent's pose and the planning state index of the rules' episode state. For playing a
  /// planned policy in any dynamics (the model gap, docs/measurements.md).
  virtual PlanPosition plan_position() const = 0;
  /// The physical parameters in force in the current episode: the world's own, as drift
  /// (WorldOptions::drift) last drew them.
  virtual const PhysicsSettings& physics() const = 0;
};

/// Which motion model a world uses.
enum class Backend : std::uint8_t {
  kGrid,    ///< Exact reference model: the agent moves cell to cell in discrete time.
  kBullet,  ///< Physical model: a rigid body driven through a Bullet scene.
};

/// How an action moves the agent on the Bullet backend (docs/physics.md, "Dynamics: servo and force").
enum class Dynamics : std::uint8_t {
  kServo,  ///< Servoed to the neighbouring cell's centre within the action: the paper's MOMDPs.
  kForce,  ///< A bounded thrust for the action's duration; momentum, friction and bounces.
};

/// Parses "servo" or "force"; nullopt for anything else.
std::optional<Dynamics> parse_dynamics(std::string_view name);

/// The name of a dynamics.
std::string_view dynamics_name(Dynamics dynamics);

/// A rolling debris body of the force dynamics (docs/physics.md, "Rolling debris"): a Bullet ball
/// that lies at rest at the centre of its cell when each episode begins, that the agent pushes,
/// that rolls on the floor by its grip, slows by its drag, bounces off walls, obstacles and other
/// debris, and that blocks the space it lies in.
struct Debris {
  int row = 0;            ///< Its cell when an episode begins: row from the top.
  int col = 0;            ///< Column from the left.
  double radius = 0.45;   ///< Metres, in (0, 0.5).
  double mass = 2.0;      ///< Kilograms (> 0).
  double friction = 2.0;  ///< Its drag rate, 1/s: its velocity and its spin decay as e^{-friction t}.
  double grip = 0.8;      ///< Its Coulomb friction coefficient with the floor (>= 0): it rolls, not slides.
  double rolling_friction = 0.0;  ///< Its rolling resistance on the floor, metres (>= 0).
  double restitution = 0.5;       ///< Its rebound, in [0, 1] (times the other body's at a contact).
  bool operator==(const Debris&) const = default;
};

/// Items that pursue the agent inside their zone, in the force dynamics (docs/physics.md,
/// "Pursuing enemies"): each is a Bullet ball of the sensor radius; while the agent's centre is
/// within `zone` of the item's post (where its patrol or its cell puts it), a controller drives
/// it straight towards the agent's centre at `speed` (the agent's body stops it at its surface:
/// that contact is the attack); otherwise straight back towards its post at the same speed.
struct Pursuit {
  ItemKind kind = ItemKind::kEnemy;  ///< The kind of item that pursues.
  double zone = 0.0;                 ///< Metres from its post; 0: no pursuit.
  double speed = 0.0;                ///< m/s (> 0 where zone > 0).
  double mass = 1.0;                 ///< Kilograms (> 0): how hard it shoves the agent.
  bool operator==(const Pursuit&) const = default;
};

/// The force dynamics' parameters (docs/physics.md, "Force dynamics", gives each default's reason).
struct ForceSettings {
  double thrust = 16.0;  ///< Thrust of an action, newtons (16 N on 1 kg: 1 cell per action at full speed).
  double friction =
      4.0;  ///< The agent's drag rate, 1/s: drag force = -mass * friction * velocity (Bullet damping).
  double restitution = 0.5;      ///< Rebound off walls and obstacles: normal speed after / before, in [0, 1].
  double direction_noise = 0.1;  ///< Half-width of the uniform thrust-direction error, radians.
  double magnitude_noise = 0.1;  ///< Half-width of the uniform relative thrust-magnitude error, in [0, 1).
  double still_speed = 1.0;      ///< Below this speed the velocity class is "still", m/s.
  bool velocity_state = true;    ///< The state holds the velocity class (still, E, W, N, S) besides the cell.
  /// A floor current flowing east that grows with depth (the sea current of Deep Sea Treasure):
  /// its speed is this times the depth below the top row's centre, m/s per metre; 0: none.
  double current_per_depth = 0.0;
  /// Per action (east, west, north, south), the factor its thruster's thrust is multiplied by.
  std::array<double, 4> thruster = {1.0, 1.0, 1.0, 1.0};
  /// The rolling debris (none by default; WorldOptions::debris takes the world's own).
  std::vector<Debris> debris;
  /// Pursuing items (none by default; WorldOptions::pursuit takes the world's own).
  Pursuit pursuit;
  /// Bullet steps per tick: the internal step is action_seconds / (ticks_per_action *
  /// steps_per_tick), 1/32 s by default (docs/measurements.md, "Accuracy", gives its measured errors).
  int steps_per_tick = 2;
  double gravity =
      9.81;  ///< Downward acceleration, m/s^2: holds bodies on the floor, pulls them down slopes.
  bool continuous = false;  ///< Continuous collision detection for the agent.
};

/// Physical parameters of the Bullet backend (docs/physics.md explains each choice).
struct PhysicsSettings {
  int ticks_per_action = 4;              ///< Fixed physics ticks per action.
  double action_seconds = 0.25;          ///< Simulated duration of one action, seconds.
  double agent_radius = 0.3;             ///< Agent sphere radius, metres.
  double agent_mass = 1.0;               ///< Agent mass, kilograms.
  double sensor_radius = 0.35;           ///< Radius of hazard and object overlap volumes, metres.
  double max_speed_factor = 1.25;        ///< Speed cap of the servo controller, times 1 m / action_seconds.
  Dynamics dynamics = Dynamics::kServo;  ///< How an action moves the agent.
  ForceSettings force;                   ///< Used by the force dynamics.
};

/// The number of velocity classes of the force dynamics' state (still, east, west, north, south).
inline constexpr int kVelocityClasses = 5;

/// How the discrete state is encoded (docs/worlds.md, "State encodings").
enum class StateEncoding : std::uint8_t {
  kMarkov,  ///< The paper's tuple plus what makes the task Markov (waiting victims, carried resources).
  kPaper,   ///< Exactly the paper's tuple: SAR <X, Y, F, O, H>, RG <X, Y, G, Gem, E>, DST <X, Y>.
};

/// Parses "markov" or "paper"; nullopt for anything else.
std::optional<StateEncoding> parse_state_encoding(std::string_view name);

/// The name of a state encoding.
std::string_view state_encoding_name(StateEncoding encoding);

/// Non-stationary relocation of objects between episodes.
struct Relocation {
  int every_episodes = 0;  ///< Relocate after this many episodes; 0 disables relocation.
  double fraction = 0.25;  ///< Fraction of the objects that move (at least one).
};

/// A physical parameter that drift changes (docs/physics.md, "Physical drift").
enum class DriftParameter : std::uint8_t {
  kFriction,     ///< ForceSettings::friction, 1/s.
  kThrust,       ///< ForceSettings::thrust, newtons.
  kMass,         ///< PhysicsSettings::agent_mass, kilograms.
  kCurrent,      ///< ForceSettings::current_per_depth, m/s per metre.
  kThruster,     ///< ForceSettings::thruster[thruster]: one thruster weakening (a factor).
  kRestitution,  ///< ForceSettings::restitution: the agent's material, in [0, 1].
  kDebrisMass,   ///< Every rolling debris body's mass, kilograms.
  kDebrisGrip,   ///< Every rolling debris body's grip (Coulomb friction with the floor).
};

/// A physical parameter drifting on a schedule: every `every_episodes` episodes of a run, before
/// the episode begins, its value is drawn anew, uniform in [low, high], from the world's seeded
/// generator.
struct Drift {
  DriftParameter parameter = DriftParameter::kFriction;
  double low = 0.0;        ///< Lower end of the range, in the parameter's unit.
  double high = 0.0;       ///< Upper end of the range.
  int every_episodes = 0;  ///< Episodes between draws (> 0).
  int thruster = 0;        ///< kThruster: the action whose thruster drifts (0 east .. 3 south).
  bool operator==(const Drift&) const = default;
};

/// The value of `drift`'s parameter in `physics`, in the parameter's unit.
double drift_value(const PhysicsSettings& physics, const Drift& drift);

/// How to build a world.
struct WorldOptions {
  std::string name;  ///< A registered world's name (registry.h); empty: default_world().
  Backend backend = Backend::kBullet;
  std::optional<Layout> layout;                  ///< A custom layout; the canonical map when empty.
  bool random_layout = false;                    ///< Draw a fresh layout from each seeded reset.
  bool fixed_start = false;                      ///< Keep the map's start (sar draws one per run otherwise).
  StateEncoding state = StateEncoding::kMarkov;  ///< What the discrete state holds.
  Relocation relocation;                         ///< Non-stationary relocation; off by default.
  PhysicsSettings physics;                       ///< Used by the Bullet backend.
  std::vector<Drift> drift;                      ///< Physical drift (force dynamics); none by default.
  /// Roll the world's own debris (WorldDefinition::debris, registry.h) in the force dynamics; off
  /// by default. physics.force.debris holds them once the world is built.
  bool debris = false;
  /// Let the world's own pursuers (WorldDefinition::pursuit, registry.h) pursue the agent in the
  /// force dynamics; off by default. physics.force.pursuit holds them once the world is built.
  bool pursuit = false;
};

/// The names of the registered worlds, in the order `rpb worlds` lists them.
std::vector<std::string> world_names();

/// Parses a backend name ("grid" or "bullet"); nullopt for anything else.
std::optional<Backend> parse_backend(std::string_view name);

/// The name of a backend.
std::string_view backend_name(Backend backend);

/// Builds a world. Throws std::invalid_argument for an unknown name, a layout of another world,
/// a layout with more than kMaxStates states, or impossible options.
std::unique_ptr<World> make_world(const WorldOptions& options);

}  // namespace rpb
