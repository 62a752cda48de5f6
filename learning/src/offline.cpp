#include "rpb/learning/offline.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "rpb/learning/ols.h"
#include "rpb/learning/tlo.h"

namespace rpb {

int stone_action(const SteppingStone& stone, int state, Rng& rng) {
  return stone.threshold.size() > 0 ? tlo_choice(stone.table, state, stone.threshold, rng)
                                    : stone.table.greedy(state, rng);
}

Vector evaluate_policy(World& world, const std::function<int(int, Rng&)>& act, double gamma, int episodes,
                       Rng& rng) {
  const auto m = static_cast<Eigen::Index>(world.spec().objectives.size());
  Vector total = Vector::Zero(m);
  for (int e = 0; e < episodes; ++e) {
    int s = world.reset();
    double discount = 1.0;
    for (;;) {
      const StepResult r = world.step(act(s, rng));
      total += discount * r.reward;
      discount *= gamma;
      s = r.state;
      if (r.terminated || r.truncated) break;
    }
  }
  return total / static_cast<double>(episodes);
}

Vector train_until_converged(const ConvergenceConfig& c, const std::function<void()>& learn,
                             const std::function<Vector()>& evaluate,
                             const std::function<double(const Vector&)>& score) {
  Vector value;
  double last = std::numeric_limits<double>::quiet_NaN();
  int stable = 0;
  for (int episodes = 0; episodes < c.max_episodes;) {
    for (int i = 0; i < c.block && episodes < c.max_episodes; ++i, ++episodes) learn();
    value = evaluate();
    const double s = score(value);
    stable = std::abs(s - last) <= c.tolerance * (1.0 + std::abs(s)) ? stable + 1 : 0;
    last = s;
    if (stable >= c.patience && episodes >= c.min_episodes) break;
  }
  return value;
}

Vector interior_weight(const Vector& w, double floor) {
  return (1.0 - floor * static_cast<double>(w.size())) * w + Vector::Constant(w.size(), floor);
}

namespace {

// What OLS and TLO share: a stored set, the execution phase, and the coverage set they return.
class OfflineLearner : public Learner {
 public:
  OfflineLearner(const WorldSpec& spec, const LearnerConfig& config, std::string name,
                 std::uint64_t init_seed)
      : spec_(spec), config_(config), init_rng_(init_seed) {
    set_ = {.world = spec.name, .world_version = spec.version, .algorithm = std::move(name)};
  }

  bool has_offline_phase() const override { return true; }

  bool begin_preference(const Vector& w, std::span<const double>) override {
    w_ = w;
    chosen_ = set_.select(w);
    if (chosen_ < 0) throw std::logic_error("the offline phase stored no policy");
    table_ = set_.policies[static_cast<std::size_t>(chosen_)].table;
    if (config_.offline.learn_in_execution) {
      // Continue as SQ-L under w from the stored value vectors.
      for (std::size_t e = 0; e < table_.q.size(); ++e) {
        double q = 0;
        for (int k = 0; k < table_.objectives; ++k)
          q +=
              w[k] * table_.qv[e * static_cast<std::size_t>(table_.objectives) + static_cast<std::size_t>(k)];
        table_.q[e] = q;
      }
      table_.init_scalar = w.dot(table_.init_vector);
    }
    return false;
  }

  Episode episode(World& world, int start, Rng& rng) override {
    if (config_.offline.learn_in_execution) return learn_episode(world, start, table_, w_, config_.sql, rng);
    Episode ep = act_greedily(world, start, set_.policies[static_cast<std::size_t>(chosen_)], rng);
    ep.scalarized = w_.dot(ep.returns);
    return ep;
  }

  int act(int state, Rng& rng) const override {
    if (config_.offline.learn_in_execution) return table_.greedy(state, rng);
    return stone_action(set_.policies[static_cast<std::size_t>(chosen_)], state, rng);
  }

  CoverageSet finish(std::span<const double>) override { return set_; }

 protected:
  // One episode of the stored policy's own greedy behaviour.
  virtual Episode act_greedily(World& world, int start, const SteppingStone& stone, Rng& rng) const = 0;

  WorldSpec spec_;
  LearnerConfig config_;
  Rng init_rng_;
  CoverageSet set_;
  Vector w_;
  QTable table_;
  int chosen_ = -1;
};

class OlsLearner final : public OfflineLearner {
 public:
  OlsLearner(const WorldSpec& spec, const LearnerConfig& config, std::uint64_t init_seed)
      : OfflineLearner(spec, config, "ols", init_seed) {}

  void prepare(World& world, Rng& rng) override {
    const SqlConfig& sql = config_.sql;
    const auto solve = [&](const Vector& corner) {
      // SQ-L learns at a weight inside the simplex, so that no objective is ignored outright.
      const Vector w = interior_weight(corner, config_.offline.ols_weight_floor);
      QTable table = initial_table(spec_, w, sql.init, init_rng_);
      const Vector value = train_until_converged(
          config_.offline.convergence, [&] { learn_episode(world, world.reset(), table, w, sql, rng); },
          [&] {
            return evaluate_policy(
                world, [&](int s, Rng& r) { return table.greedy(s, r); }, sql.gamma,
                config_.offline.convergence.eval_episodes, rng);
          },
          [&](const Vector& v) { return w.dot(v); });
      return std::pair<Vector, QTable>{value, std::move(table)};
    };
    const int objectives = static_cast<int>(spec_.objectives.size());
    for (auto& point : ols<QTable>(
             objectives, solve,
             {.epsilon = config_.offline.ols_epsilon, .max_iterations = config_.offline.ols_max_iterations}))
      set_.policies.push_back({.table = std::move(point.policy), .w = point.weight, .value = point.value});
  }

 protected:
  Episode act_greedily(World& world, int start, const SteppingStone& stone, Rng& rng) const override {
    return greedy_episode(world, start, stone.table, stone.w, rng);
  }
};

class TloLearner final : public OfflineLearner {
 public:
  TloLearner(const WorldSpec& spec, const LearnerConfig& config, std::uint64_t init_seed)
      : OfflineLearner(spec, config, "tlo", init_seed) {}

  void prepare(World& world, Rng& rng) override {
    const int m = static_cast<int>(spec_.objectives.size());
    const auto train = [&](double threshold) {
      Vector c = Vector::Constant(m - 1, std::numeric_limits<double>::infinity());
      c[0] = threshold;
      QTable table = initial_table(spec_, Vector::Constant(m, 1.0 / m), config_.sql.init, init_rng_);
      const Vector value = train_until_converged(
          config_.offline.convergence,
          [&] { tlo_learn_episode(world, world.reset(), table, c, config_.sql, rng); },
          [&] {
            return evaluate_policy(
                world, [&](int s, Rng& r) { return tlo_choice(table, s, c, r); }, config_.sql.gamma,
                config_.offline.convergence.eval_episodes, rng);
          },
          [](const Vector& v) { return v.sum(); });
      return SteppingStone{
          .table = std::move(table), .w = Vector::Constant(m, 1.0 / m), .value = value, .threshold = c};
    };
    const double inf = std::numeric_limits<double>::infinity();
    const double high = train(inf).value[0];  // objective 0 first
    const double low = train(-inf).value[0];  // the last objective first
    const int count = config_.offline.tlo_thresholds;
    for (int k = 0; k < count; ++k) {
      const double t = count > 1 ? low + (high - low) * k / (count - 1) : high;
      set_.policies.push_back(train(t));
    }
  }

 protected:
  Episode act_greedily(World& world, int start, const SteppingStone& stone, Rng& rng) const override {
    return tlo_greedy_episode(world, start, stone.table, stone.threshold, rng);
  }
};

}  // namespace

std::unique_ptr<Learner> make_ols_learner(const WorldSpec& spec, const LearnerConfig& config,
                                          std::uint64_t init_seed) {
  const double floor = config.offline.ols_weight_floor;
  if (!(floor >= 0 && floor * static_cast<double>(spec.objectives.size()) < 1))
    throw std::invalid_argument(
        fmt::format("OLS's weight floor must be in [0, 1/{}), got {}", spec.objectives.size(), floor));
  return std::make_unique<OlsLearner>(spec, config, init_seed);
}

std::unique_ptr<Learner> make_tlo_learner(const WorldSpec& spec, const LearnerConfig& config,
                                          std::uint64_t init_seed) {
  if (config.offline.tlo_thresholds < 1) throw std::invalid_argument("TLO needs at least one threshold");
  return std::make_unique<TloLearner>(spec, config, init_seed);
}

}  // namespace rpb
