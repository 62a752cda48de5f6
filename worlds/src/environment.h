// The World implementation: one template that joins a world's rules (a model and an episode
// state, rules.h) with a motion backend (internal to the worlds module). Everything that is
// neither rules nor motion lives here once: seeding, episode and step counting, truncation,
// relocation, random layouts and starts, and snapshots.
#pragma once

#include <cassert>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "motion.h"
#include "rpb/worlds/registry.h"
#include "rpb/worlds/relocation.h"
#include "rpb/worlds/world.h"

namespace rpb {

template <class Rules, class Motion>
class Environment final : public World {
 public:
  Environment(const WorldDefinition& definition, const WorldOptions& options, Layout base, bool random_start)
      : motion_(options.physics),
        options_(options),
        look_(definition.look),
        relocation_(definition.relocation),
        base_(std::move(base)),
        layout_(base_),
        model_(Rules::model(layout_, options.state)),
        spec_(make_spec(definition)),
        random_start_(random_start) {
    motion_.load(layout_);
    physics_ = options_.physics;
  }
  // Motions and models point into the layouts held here.
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  const WorldSpec& spec() const override { return spec_; }
  const Layout& layout() const override { return layout_; }
  std::uint32_t episode_events() const override { return episode_events_; }

  int reset(std::optional<std::uint64_t> seed) override {
    episode_events_ = 0;
    if (seed) {
      rng_.seed(*seed);
      chance_rng_.seed(derive_seed(*seed, kChanceStream));
      motion_.seed(derive_seed(*seed, kMotionNoiseStream));
      episode_ = 0;
      Layout fresh = options_.random_layout ? random_layout(base_, relocation_, rng_) : base_;
      if (random_start_) fresh.start = random_start(fresh, rng_);
      set_layout(std::move(fresh));
    } else if (options_.relocation.every_episodes > 0 && episode_ > 0 &&
               episode_ % options_.relocation.every_episodes == 0) {
      Layout moved = layout_;
      relocate(moved, relocation_, options_.relocation.fraction, rng_);
      if (moved != layout_) episode_events_ |= kEventRelocation;
      set_layout(std::move(moved));
    }
    if (seed) {
      physics_ = options_.physics;
      if (!options_.drift.empty()) motion_.set_physics(physics_);
    } else if (drift(episode_)) {
      episode_events_ |= kEventDrift;
    }
    ++episode_;
    step_ = 0;
    running_ = true;
    motion_.place(layout_.start, 0);
    state_ = Rules::begin(model_, rng_);
    before_ = state_;
    samples_.clear();
    return with_velocity(Rules::start_state(model_, state_, layout_.start));
  }

  StepResult step(int action) override { return advance(action, nullptr); }

  // The members a step reads come first, within the lines WorldBatch prefetches before it calls
  // this; this asks for the rest and for the motion's tables.
  void prefetch() const override {
    __builtin_prefetch(&model_);
    __builtin_prefetch(&spec_.step_limit);
    motion_.prefetch();
  }

  StepResult step_observed(int action, const TickObserver& observer) override {
    return advance(action, &observer);
  }

  void teleport(int cell) override { motion_.place(cell, step_); }

  const PhysicsSettings& physics() const override { return physics_; }

  PlanPosition plan_position() const override {
    return {.cell = cell_at(layout_, motion_.agent_position()), .state = Rules::plan_index(model_, state_)};
  }

  Snapshot snapshot() const override {
    return scene(static_cast<double>(step_), motion_.agent_position(), state_);
  }

  Snapshot snapshot_at(double fraction) const override {
    if (step_ == 0 || samples_.empty() || fraction >= 1.0) return snapshot();
    return scene(static_cast<double>(step_ - 1) + fraction, agent_at(fraction), before_, debris_at(fraction),
                 pursuers_at(fraction));
  }

 private:
  WorldSpec make_spec(const WorldDefinition& d) const {
    WorldSpec s = Rules::spec(model_, layout_);
    s.name = d.name;
    s.version = d.version;
    s.objectives = d.objectives;
    s.state_count *= Motion::velocity_classes(options_.physics);  // static: no motion_ needed
    return s;
  }

  // The rules' state with the motion's velocity class (docs/physics.md, "Force dynamics"); the
  // rules' state itself where the motion has no velocity classes.
  int with_velocity(int state) const {
    return state * Motion::velocity_classes(options_.physics) + motion_.velocity_class();
  }

  StepResult advance(int action, const TickObserver* observer) {
    assert(running_ && "step() called before reset() or after the episode ended");
    assert(action >= 0 && action < kActionCount && "action out of range");
    Move move;
    if (observer) {
      samples_.assign(1, {0.0, motion_.agent_position()});
      const auto debris = motion_.debris();
      debris_samples_.assign(1, {debris.begin(), debris.end()});
      const auto chasers = motion_.pursuers();
      pursuer_samples_.assign(1, {chasers.begin(), chasers.end()});
      const TickObserver record = [&](double f, Point p) {
        samples_.push_back({f, p});
        const auto now = motion_.debris();
        debris_samples_.emplace_back(now.begin(), now.end());
        const auto chasing = motion_.pursuers();
        pursuer_samples_.emplace_back(chasing.begin(), chasing.end());
        (*observer)(f, p);
      };
      move = motion_.move(action, step_, &record);
    } else {
      samples_.clear();
      move = motion_.move(action, step_, nullptr);
    }
    ++step_;
    before_ = state_;
    WorldChance chance(chance_rng_);
    const Outcome out = Rules::step(model_, state_, move, step_, chance);
    if (out.teleport >= 0) motion_.place(out.teleport, step_);
    assert(out.reward.allFinite() && "reward is not finite");
    StepResult result{.state = with_velocity(out.state),
                      .reward = out.reward,
                      .terminated = out.terminated,
                      .truncated = !out.terminated && step_ >= spec_.step_limit,
                      .events = out.events};
    running_ = !result.terminated && !result.truncated;
    return result;
  }

  // Where `fraction` of the last observed action falls among its samples: the first sample i at
  // or after it (from 1) and the fraction t of the way from sample i - 1 to i; nullopt after the
  // last sample (or with none).
  std::optional<std::pair<std::size_t, double>> sample_at(double fraction) const {
    for (std::size_t i = 1; i < samples_.size(); ++i) {
      const double f0 = samples_[i - 1].first, f1 = samples_[i].first;
      if (fraction <= f1) return std::pair{i, f1 > f0 ? (fraction - f0) / (f1 - f0) : 1.0};
    }
    return std::nullopt;
  }

  static Point lerp(Point a, Point b, double t) { return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t}; }

  // The agent's centre at `fraction` of the last observed action.
  Point agent_at(double fraction) const {
    const auto at = sample_at(fraction);
    if (!at) return samples_.back().second;
    return lerp(samples_[at->first - 1].second, samples_[at->first].second, at->second);
  }

  // The debris at `fraction` of the last observed action, interpolated as the agent is.
  std::vector<DebrisPose> debris_at(double fraction) const {
    return poses_at(
        debris_samples_, motion_.debris(), fraction, [](auto& p) -> auto& { return p.at; });
  }

  // The pursuers at `fraction` of the last observed action, interpolated as the agent is.
  std::vector<Point> pursuers_at(double fraction) const {
    return poses_at(
        pursuer_samples_, motion_.pursuers(), fraction, [](auto& p) -> auto& { return p; });
  }

  // Poses recorded at the agent's samples (their points given by `point`), at `fraction` of the
  // last observed action; `now` where no sample covers it.
  template <class Pose, class PointOf>
  std::vector<Pose> poses_at(const std::vector<std::vector<Pose>>& samples, std::span<const Pose> now,
                             double fraction, PointOf point) const {
    const auto at = sample_at(fraction);
    if (!at || at->first >= samples.size()) return {now.begin(), now.end()};
    std::vector<Pose> out = samples[at->first];
    const std::vector<Pose>& before = samples[at->first - 1];
    for (std::size_t d = 0; d < out.size() && d < before.size(); ++d)
      point(out[d]) = lerp(point(before[d]), point(out[d]), at->second);
    return out;
  }

  // The scene with hazards at `time` (actions since the episode began), the agent at `agent`,
  // the debris at `debris` (where they are now when empty), and the objects' statuses as `state`
  // has them.
  Snapshot scene(double time, Point agent, const typename Rules::State& state,
                 const std::vector<DebrisPose>& debris_then = {},
                 const std::vector<Point>& pursuers_then = {}) const {
    const auto pursuers_now = motion_.pursuers();
    const std::span<const Point> chasers =
        pursuers_then.empty() ? pursuers_now : std::span<const Point>(pursuers_then);
    Snapshot snap{.world = spec_.name,
                  .rows = layout_.rows,
                  .cols = layout_.cols,
                  .episode = episode_,
                  .step = step_,
                  .floor = layout_.floor};
    std::vector<Body> items;
    for (std::size_t i = 0; i < layout_.items.size(); ++i) {
      const Item& item = layout_.items[i];
      const int slot = motion_.pursuer_slot(i);
      const Point p = slot >= 0 && static_cast<std::size_t>(slot) < chasers.size()
                          ? chasers[static_cast<std::size_t>(slot)]
                      : item.moves() ? item_position_at(layout_, item, time)
                                     : cell_center(layout_, item.cell);
      items.push_back(Body{.kind = kind_info(item.kind).body,
                           .x = p.x,
                           .y = p.y,
                           .z = 0.5,
                           .value = item.value,
                           .moving = item.moves() || slot >= 0,
                           .item = static_cast<int>(i)});
    }
    Rules::describe(model_, state, items);
    const double w = layout_.cols, h = layout_.rows;
    snap.bodies.push_back({.kind = BodyKind::kWall, .x = (w - 1) / 2, .y = h, .z = 0.5, .size_x = w + 2});
    snap.bodies.push_back({.kind = BodyKind::kWall, .x = (w - 1) / 2, .y = -1, .z = 0.5, .size_x = w + 2});
    snap.bodies.push_back({.kind = BodyKind::kWall, .x = w, .y = (h - 1) / 2, .z = 0.5, .size_y = h});
    snap.bodies.push_back({.kind = BodyKind::kWall, .x = -1, .y = (h - 1) / 2, .z = 0.5, .size_y = h});
    for (int c = 0; c < layout_.cell_count(); ++c) {
      if (!layout_.is_solid(c)) continue;
      const Point p = cell_center(layout_, c);
      snap.bodies.push_back({.kind = look_.solids, .x = p.x, .y = p.y, .z = 0.5});
    }
    if (look_.home_pad) {
      const Point p = cell_center(layout_, layout_.start);
      snap.bodies.push_back({.kind = BodyKind::kHome, .x = p.x, .y = p.y, .z = 0.0, .size_z = 0.05});
    }
    snap.bodies.insert(snap.bodies.end(), items.begin(), items.end());
    for (const DebrisPose& p :
         debris_then.empty() ? motion_.debris() : std::span<const DebrisPose>(debris_then))
      snap.bodies.push_back({.kind = BodyKind::kDebris,
                             .x = p.at.x,
                             .y = p.at.y,
                             .z = p.radius,
                             .size_x = 2 * p.radius,
                             .size_y = 2 * p.radius,
                             .size_z = 2 * p.radius,
                             .moving = true,
                             .turn = {p.turn.w, p.turn.x, p.turn.y, p.turn.z}});
    const double d = 2 * options_.physics.agent_radius;
    snap.bodies.push_back({.kind = BodyKind::kAgent,
                           .x = agent.x,
                           .y = agent.y,
                           .z = d / 2,
                           .size_x = d,
                           .size_y = d,
                           .size_z = d});
    return snap;
  }

  // Draws the drifting parameters whose time has come after `episodes` episodes; true when any did.
  bool drift(std::int64_t episodes) {
    bool drew = false;
    for (const Drift& d : options_.drift) {
      if (episodes == 0 || episodes % d.every_episodes != 0) continue;
      const double v = d.low + (d.high - d.low) * rng_.uniform();
      ForceSettings& f = physics_.force;
      switch (d.parameter) {
        case DriftParameter::kFriction:
          f.friction = v;
          break;
        case DriftParameter::kThrust:
          f.thrust = v;
          break;
        case DriftParameter::kMass:
          physics_.agent_mass = v;
          break;
        case DriftParameter::kCurrent:
          f.current_per_depth = v;
          break;
        case DriftParameter::kThruster:
          f.thruster[static_cast<std::size_t>(d.thruster)] = v;
          break;
        case DriftParameter::kRestitution:
          f.restitution = v;
          break;
        case DriftParameter::kDebrisMass:
          for (Debris& body : f.debris) body.mass = v;
          break;
        case DriftParameter::kDebrisGrip:
          for (Debris& body : f.debris) body.grip = v;
          break;
      }
      drew = true;
    }
    if (drew) motion_.set_physics(physics_);
    return drew;
  }

  void set_layout(Layout layout) {
    if (layout == layout_) return;
    layout_ = std::move(layout);
    model_ = Rules::model(layout_, options_.state);
    motion_.load(layout_);
  }

  // What every step reads, first (prefetch() above).
  Motion motion_;
  std::int64_t step_ = 0;
  bool running_ = false;
  typename Rules::State state_{};
  typename Rules::State before_{};                       // the state before the last action
  std::vector<std::pair<double, Point>> samples_;        // the agent's path during the last observed action
  std::vector<std::vector<DebrisPose>> debris_samples_;  // the debris at each of samples_
  std::vector<std::vector<Point>> pursuer_samples_;      // the pursuers at each of samples_
  WorldOptions options_;
  WorldLook look_;
  RelocationPolicy relocation_;
  Layout base_;
  Layout layout_;
  typename Rules::Model model_;
  WorldSpec spec_;
  bool random_start_;
  // Common random numbers (docs/algorithms.md, "Seeds"): rng_ draws what is drawn per episode
  // (layouts, starts, relocations, the episode's own draws such as death times, drifts), the same
  // for every policy of a seed; chance_rng_ draws a step's chance (an attack), whose number of
  // draws depends on where the policy goes, so that it never shifts rng_'s sequence.
  Rng rng_;
  Rng chance_rng_;
  std::int64_t episode_ = 0;
  std::uint32_t episode_events_ = 0;
  PhysicsSettings physics_;  // the physics in force now (drift changes it)
  // The stream of the motion's noise under a seeded reset's seed (derive_seed, rng.h).
  static constexpr std::uint64_t kMotionNoiseStream = 0x6d6f74696f6eULL;
  // The stream of a step's chance draws under a seeded reset's seed.
  static constexpr std::uint64_t kChanceStream = 0x6368616e6365ULL;
};

}  // namespace rpb
