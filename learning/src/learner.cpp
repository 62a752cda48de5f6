#include "rpb/learning/learner.h"

#include <fmt/format.h>

#include <limits>
#include <stdexcept>

#include "rpb/learning/offline.h"
#include "rpb/learning/rfpb.h"

namespace rpb {

std::optional<Algorithm> parse_algorithm(std::string_view name) {
  if (name == "rpb") return Algorithm::kRpb;
  if (name == "sql") return Algorithm::kSql;
  if (name == "sql-keep") return Algorithm::kSqlKeep;
  if (name == "ols") return Algorithm::kOls;
  if (name == "tlo") return Algorithm::kTlo;
  if (name == "rfpb") return Algorithm::kRfpb;
  return std::nullopt;
}

std::string_view algorithm_name(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::kRpb:
      return "rpb";
    case Algorithm::kSql:
      return "sql";
    case Algorithm::kSqlKeep:
      return "sql-keep";
    case Algorithm::kOls:
      return "ols";
    case Algorithm::kTlo:
      return "tlo";
    case Algorithm::kRfpb:
      return "rfpb";
  }
  return "?";
}

std::string rpb_config_problem(const RpbConfig& c, int objectives) {
  const double largest = max_distance(c.distance, objectives);
  if (!(c.phi > 0)) return fmt::format("phi must be positive, got {}", c.phi);
  if (c.phi > largest)
    return fmt::format("phi {} is beyond the largest {} distance two preferences can have ({:.4g})", c.phi,
                       distance_name(c.distance), largest);
  return {};
}

namespace {

// The stored policy whose region (distance <= phi) holds `w`, the nearest if several; -1 if none.
int region_of(const CoverageSet& set, const Vector& w, Distance kind, double phi) {
  int match = -1;
  double match_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < set.policies.size(); ++i) {
    const double d = distance(kind, set.policies[i].w, w);
    if (d <= phi && d < match_d) match_d = d, match = static_cast<int>(i);
  }
  return match;
}

}  // namespace

int store_or_replace(CoverageSet& set, SteppingStone candidate, Distance kind, double phi) {
  const int match = region_of(set, candidate.w, kind, phi);
  if (match < 0) {
    set.policies.push_back(std::move(candidate));
    return static_cast<int>(set.policies.size()) - 1;
  }
  if (candidate.beta > set.policies[static_cast<std::size_t>(match)].beta) {
    set.policies[static_cast<std::size_t>(match)] = std::move(candidate);
    return match;
  }
  return -1;
}

namespace {

// Scalarized SQ-L behind the Learner interface; `keep` decides what a new preference starts from.
class SqlLearner final : public Learner {
 public:
  SqlLearner(const WorldSpec& spec, const SqlConfig& config, bool keep, std::uint64_t init_seed)
      : spec_(spec), config_(config), keep_(keep), init_rng_(init_seed) {}

  bool begin_preference(const Vector& w, std::span<const double>) override {
    if (!keep_ || table_.q.empty()) table_ = initial_table(spec_, w, config_.init, init_rng_);
    w_ = w;
    return false;
  }
  Episode episode(World& world, int start, Rng& rng) override {
    return learn_episode(world, start, table_, w_, config_, rng);
  }
  int act(int state, Rng& rng) const override { return table_.greedy(state, rng); }
  CoverageSet finish(std::span<const double>) override {
    CoverageSet set{
        .world = spec_.name, .world_version = spec_.version, .algorithm = keep_ ? "sql-keep" : "sql"};
    set.policies.push_back({.table = table_, .w = w_, .beta = 0.0});
    return set;
  }

 private:
  WorldSpec spec_;
  SqlConfig config_;
  bool keep_;
  Rng init_rng_;
  QTable table_;
  Vector w_;
};

class RpbLearner final : public Learner {
 public:
  RpbLearner(const WorldSpec& spec, const SqlConfig& sql, const RpbConfig& rpb, std::uint64_t init_seed)
      : spec_(spec), sql_(sql), rpb_(rpb), init_rng_(init_seed) {
    set_ = {.world = spec.name, .world_version = spec.version, .algorithm = "rpb"};
  }

  bool begin_preference(const Vector& w, std::span<const double> recent) override {
    bool bootstrapped = false;
    if (table_.q.empty()) {
      table_ = initial_table(spec_, w, sql_.init, init_rng_);
    } else if (distance(rpb_.distance, w, w_) > rpb_.phi) {
      // A bootstrap hands over another policy: the nearest stored one may be the current policy
      // just stored (always so at the first significant change), which changes nothing.
      const int stored = store(recent);
      const int next = set_.nearest(w, rpb_.distance);
      table_ = set_.policies[static_cast<std::size_t>(next)].table;
      bootstrapped = next != stored;
    }
    w_ = w;
    return bootstrapped;
  }
  Episode episode(World& world, int start, Rng& rng) override {
    layout_ = &world.layout();
    return learn_episode(world, start, table_, w_, sql_, rng);
  }
  int act(int state, Rng& rng) const override { return table_.greedy(state, rng); }
  CoverageSet finish(std::span<const double> recent) override {
    store(recent);
    return set_;
  }

 private:
  // Returns the index the current policy was stored at, or -1.
  int store(std::span<const double> recent) {
    const double beta = policy_robustness(rpb_.robustness, recent, w_, spec_, rpb_, layout_);
    return store_or_replace(set_, {.table = table_, .w = w_, .beta = beta}, rpb_.distance, rpb_.phi);
  }

  const Layout* layout_ = nullptr;  // the layout of the world the last episode ran in

  WorldSpec spec_;
  SqlConfig sql_;
  RpbConfig rpb_;
  Rng init_rng_;
  QTable table_;
  Vector w_;
  CoverageSet set_;
};

}  // namespace

std::unique_ptr<Learner> make_learner(Algorithm algorithm, const WorldSpec& spec, const LearnerConfig& config,
                                      std::uint64_t init_seed) {
  if (const std::string problem = sql_config_problem(config.sql); !problem.empty())
    throw std::invalid_argument(problem);
  switch (algorithm) {
    case Algorithm::kSql:
      return std::make_unique<SqlLearner>(spec, config.sql, false, init_seed);
    case Algorithm::kSqlKeep:
      return std::make_unique<SqlLearner>(spec, config.sql, true, init_seed);
    case Algorithm::kRpb: {
      const std::string problem = rpb_config_problem(config.rpb, static_cast<int>(spec.objectives.size()));
      if (!problem.empty()) throw std::invalid_argument(problem);
      check_regret_oracle(config.rpb.robustness, config.rpb);
      return std::make_unique<RpbLearner>(spec, config.sql, config.rpb, init_seed);
    }
    case Algorithm::kOls:
      return make_ols_learner(spec, config, init_seed);
    case Algorithm::kTlo:
      return make_tlo_learner(spec, config, init_seed);
    case Algorithm::kRfpb:
      return make_rfpb_learner(spec, config, init_seed);
  }
  throw std::invalid_argument("unknown algorithm");
}

namespace {

// The most changes of `schedule` at which RPB can hand over another policy, over both outcomes of
// every robustness comparison (which the schedule alone does not decide): a depth-first walk of
// RPB's store-or-replace geometry (the stored preferences), `budget` steps at most; beyond it the
// remaining significant changes are counted as they are (an upper bound).
int rpb_handovers(const RpbConfig& rpb, const std::vector<Vector>& schedule, std::size_t k, CoverageSet& set,
                  int& budget) {
  if (k >= schedule.size()) return 0;
  if (distance(rpb.distance, schedule[k], schedule[k - 1]) <= rpb.phi)
    return rpb_handovers(rpb, schedule, k + 1, set, budget);
  if (--budget < 0) {
    int rest = 0;
    for (std::size_t j = k; j < schedule.size(); ++j)
      rest += distance(rpb.distance, schedule[j], schedule[j - 1]) > rpb.phi;
    return rest;
  }
  // The current policy is stored in a new region, or else compared with the region's policy:
  // replaced (it takes the new preference) or kept, as the robustness decides.
  const Vector& left = schedule[k - 1];
  const int match = region_of(set, left, rpb.distance, rpb.phi);
  int best = 0;
  for (const bool replaces : {true, false}) {
    if (match < 0 && !replaces) continue;
    CoverageSet branch = set;
    int stored = -1;
    if (match < 0) {
      branch.policies.push_back({.w = left});
      stored = static_cast<int>(branch.policies.size()) - 1;
    } else if (replaces) {
      branch.policies[static_cast<std::size_t>(match)].w = left;
      stored = match;
    }
    const int here = branch.nearest(schedule[k], rpb.distance) != stored;
    best = std::max(best, here + rpb_handovers(rpb, schedule, k + 1, branch, budget));
  }
  return best;
}

}  // namespace

int bootstrapping_changes(Algorithm algorithm, const LearnerConfig& config,
                          const std::vector<Vector>& schedule) {
  if (algorithm == Algorithm::kRfpb) return rfpb_handovers(config.rfpb, schedule);
  if (algorithm != Algorithm::kRpb || schedule.size() < 2) return algorithm == Algorithm::kRpb ? 0 : -1;
  CoverageSet set;
  int budget = 1 << 16;
  return rpb_handovers(config.rpb, schedule, 1, set, budget);
}

}  // namespace rpb
