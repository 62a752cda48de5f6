// What turns a world's rules into a registry entry (internal to the worlds module): the World on
// either backend (environment.h) and the planning model, both built from the same Rules type.
//
// A Rules type provides (sar.h shows one): Model and State; model(layout, encoding);
// spec(model, layout) (state count, step limit, return bounds); begin(model, rng);
// start_state(model, state, cell); step(model, state, move, step, chance) for any chance source;
// describe(model, state, items); and the planner's view of the state: plan_states(model),
// plan_index(model, state), plan_state(model, index), plan_start(model), and plan_branching(model),
// the mean number of outcomes of an action (for the planning budget).
#pragma once

#include <array>
#include <memory>
#include <utility>

#include "environment.h"
#include "rpb/worlds/planning_model.h"
#include "rpb/worlds/registry.h"

namespace rpb {

/// The planner's chance source: it answers the transition's random events along one branch of
/// the tree of their outcomes at a time ("not happening" first), multiplying the probability of
/// the branch, and `next_branch` moves depth-first to the next, so that running the transition
/// once per branch enumerates every outcome.
class EnumeratingChance {
 public:
  bool draw(double p) { return decide(p); }
  bool settled(double p, bool) { return decide(p); }
  /// The probability of the branch just followed.
  double probability() const { return probability_; }
  /// Moves to the next branch; false when every branch has been followed.
  bool next_branch() {
    count_ = depth_;
    while (count_ > 0) {
      Event& e = events_[count_ - 1];
      if (!e.happens && e.p > 0) {
        e.happens = true;
        depth_ = 0;
        probability_ = 1;
        return true;
      }
      --count_;
    }
    return false;
  }

 private:
  struct Event {
    double p;
    bool happens;
  };
  static constexpr std::size_t kMaxEvents = 64;

  bool decide(double p) {
    if (depth_ < count_) {  // replaying the branch's prefix
      const Event& e = events_[depth_++];
      probability_ *= e.happens ? e.p : 1 - e.p;
      return e.happens;
    }
    const bool happens = p >= 1.0;  // a certain event happens; any other is first followed as not happening
    events_[count_++] = {p, happens};
    ++depth_;
    probability_ *= happens ? p : 1 - p;
    return happens;
  }

  std::array<Event, kMaxEvents> events_{};
  std::size_t count_ = 0;  // events on the current branch
  std::size_t depth_ = 0;  // events answered in the current run
  double probability_ = 1;
};

/// A Rules type as the planner sees it, on one layout.
template <class Rules>
class RulesPlanningModel final : public PlanningModel {
 public:
  RulesPlanningModel(Layout layout, int horizon, int objectives)
      : layout_(std::move(layout)),
        model_(Rules::model(layout_, StateEncoding::kMarkov)),
        horizon_(horizon),
        objectives_(objectives) {}
  int states() const override { return Rules::plan_states(model_); }
  int start_state() const override { return Rules::plan_start(model_); }
  const Layout& layout() const override { return layout_; }
  int horizon() const override { return horizon_; }
  int objectives() const override { return objectives_; }
  double work() const override {
    double free = 0;
    for (int c = 0; c < layout_.cell_count(); ++c) free += !layout_.is_solid(c);
    return free * Rules::plan_states(model_) * horizon_ * kActionCount * Rules::plan_branching(model_);
  }
  void outcomes(int cell, int state, int action, int t, std::vector<PlannedOutcome>& out) const override {
    const Move move = grid_move(layout_, cell, action, t);
    EnumeratingChance chance;
    do {
      typename Rules::State s = Rules::plan_state(model_, state);
      const Outcome o = Rules::step(model_, s, move, t + 1, chance);
      if (chance.probability() > 0)
        out.push_back({.p = chance.probability(),
                       .reward = o.reward,
                       .cell = o.teleport >= 0 ? o.teleport : move.cell,
                       .state = Rules::plan_index(model_, s),
                       .terminal = o.terminated});
    } while (chance.next_branch());
  }

 private:
  Layout layout_;
  typename Rules::Model model_;
  int horizon_;
  int objectives_;
};

/// A registry entry for `Rules`: `definition`'s data with the world and planning-model builders.
template <class Rules>
WorldDefinition define_world(WorldDefinition definition) {
  definition.make = [](const WorldOptions& options, Layout layout) -> std::unique_ptr<World> {
    const WorldDefinition& d = world_definition(layout.world);
    const bool draw_start = d.random_start && !options.fixed_start;
    if (options.backend == Backend::kGrid)
      return std::make_unique<Environment<Rules, GridMotion>>(d, options, std::move(layout), draw_start);
    if (options.physics.dynamics == Dynamics::kForce)
      return std::make_unique<Environment<Rules, ForceMotion>>(d, options, std::move(layout), draw_start);
    return std::make_unique<Environment<Rules, BulletMotion>>(d, options, std::move(layout), draw_start);
  };
  definition.planning = [](const Layout& layout) -> std::unique_ptr<PlanningModel> {
    const auto model = Rules::model(layout, StateEncoding::kMarkov);
    const WorldSpec spec = Rules::spec(model, layout);
    return std::make_unique<RulesPlanningModel<Rules>>(
        layout, spec.step_limit, static_cast<int>(world_definition(layout.world).objectives.size()));
  };
  return definition;
}

}  // namespace rpb
