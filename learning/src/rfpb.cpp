#include "rpb/learning/rfpb.h"

#include <cmath>
#include <functional>
#include <optional>

namespace rpb {

std::vector<Vector> fuzzy_centres(int objectives, int regions) {
  // Every weight vector with entries in {0, 1/(K-1), ..., 1} that sums to 1.
  std::vector<Vector> centres;
  const int steps = regions - 1;
  std::vector<int> parts(static_cast<std::size_t>(objectives), 0);
  std::function<void(int, int)> fill = [&](int k, int left) {
    if (k == objectives - 1) {
      parts[static_cast<std::size_t>(k)] = left;
      Vector c(objectives);
      for (int m = 0; m < objectives; ++m)
        c[m] = static_cast<double>(parts[static_cast<std::size_t>(m)]) / steps;
      centres.push_back(c);
      return;
    }
    for (int p = left; p >= 0; --p) {
      parts[static_cast<std::size_t>(k)] = p;
      fill(k + 1, left - p);
    }
  };
  fill(0, steps);
  return centres;
}

std::vector<double> fuzzy_memberships(const Vector& w, const std::vector<Vector>& centres, int regions) {
  // With two objectives the L1 distance between neighbouring centres is 2 / (K - 1): hats of that
  // half-width are the triangular partition of unity described in the header.
  const double width = 2.0 / (regions - 1);
  std::vector<double> mu;
  double sum = 0;
  for (const Vector& c : centres) {
    const double m = std::max(0.0, 1.0 - (w - c).cwiseAbs().sum() / width);
    mu.push_back(m);
    sum += m;
  }
  for (double& m : mu) m = sum > 0 ? m / sum : 0.0;
  return mu;
}

bool rfpb_significant(const RfpbConfig& config, const Vector& from, const Vector& to) {
  const auto centres = fuzzy_centres(static_cast<int>(from.size()), config.regions);
  const std::vector<double> a = fuzzy_memberships(from, centres, config.regions);
  const std::vector<double> b = fuzzy_memberships(to, centres, config.regions);
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k] >= config.membership && b[k] >= config.membership) return false;
  return true;
}

int rfpb_home_region(const Vector& w, const std::vector<Vector>& centres, int regions) {
  const std::vector<double> mu = fuzzy_memberships(w, centres, regions);
  std::size_t k = 0;
  for (std::size_t i = 1; i < mu.size(); ++i)
    if (mu[i] > mu[k]) k = i;
  return static_cast<int>(k);
}

namespace {

// The most changes from `k` on at which RFPB can hand over another policy, over both outcomes of
// every robustness comparison; `occupied`: which regions hold a policy. Depth-first, `budget`
// steps at most (beyond it the remaining significant changes are counted: an upper bound).
int handovers_from(const RfpbConfig& config, const std::vector<Vector>& centres,
                   const std::vector<Vector>& schedule, std::size_t k, const std::vector<bool>& occupied,
                   int& budget) {
  if (k >= schedule.size()) return 0;
  if (!rfpb_significant(config, schedule[k - 1], schedule[k]))
    return handovers_from(config, centres, schedule, k + 1, occupied, budget);
  if (--budget < 0) {
    int rest = 0;
    for (std::size_t j = k; j < schedule.size(); ++j)
      rest += rfpb_significant(config, schedule[j - 1], schedule[j]);
    return rest;
  }
  const int home = rfpb_home_region(schedule[k - 1], centres, config.regions);
  const std::vector<double> mu = fuzzy_memberships(schedule[k], centres, config.regions);
  int best = 0;
  for (const bool replaces : {true, false}) {
    if (!occupied[static_cast<std::size_t>(home)] && !replaces) continue;  // an empty region always takes it
    std::vector<bool> next = occupied;
    next[static_cast<std::size_t>(home)] = true;
    const int stored = replaces ? home : -1;
    bool another = false;
    for (std::size_t r = 0; r < mu.size(); ++r)
      another = another || (next[r] && mu[r] > 0 && static_cast<int>(r) != stored);
    best = std::max(
        best, static_cast<int>(another) + handovers_from(config, centres, schedule, k + 1, next, budget));
  }
  return best;
}

}  // namespace

int rfpb_handovers(const RfpbConfig& config, const std::vector<Vector>& schedule) {
  if (schedule.size() < 2) return 0;
  const auto centres = fuzzy_centres(static_cast<int>(schedule[0].size()), config.regions);
  int budget = 1 << 16;
  return handovers_from(config, centres, schedule, 1, std::vector<bool>(centres.size(), false), budget);
}

namespace {

class RfpbLearner final : public Learner {
 public:
  RfpbLearner(const WorldSpec& spec, const LearnerConfig& config, std::uint64_t init_seed)
      : spec_(spec),
        config_(config),
        centres_(fuzzy_centres(static_cast<int>(spec.objectives.size()), config.rfpb.regions)),
        stored_(centres_.size()),
        init_rng_(init_seed) {}

  bool begin_preference(const Vector& w, std::span<const double> recent) override {
    bool bootstrapped = false;
    if (table_.q.empty()) {
      table_ = initial_table(spec_, w, config_.sql.init, init_rng_);
    } else if (rfpb_significant(config_.rfpb, w_, w)) {
      bootstrapped = blend(w, store(recent));
    }
    w_ = w;
    return bootstrapped;
  }

  Episode episode(World& world, int start, Rng& rng) override {
    layout_ = &world.layout();
    return learn_episode(world, start, table_, w_, config_.sql, rng);
  }

  int act(int state, Rng& rng) const override { return table_.greedy(state, rng); }

  CoverageSet finish(std::span<const double> recent) override {
    store(recent);
    CoverageSet set{.world = spec_.name, .world_version = spec_.version, .algorithm = "rfpb"};
    for (const auto& s : stored_)
      if (s) set.policies.push_back(*s);
    return set;
  }

 private:
  // Offers the current policy to its region; returns the region it was stored in, or -1.
  int store(std::span<const double> recent) {
    const int k = rfpb_home_region(w_, centres_, config_.rfpb.regions);
    const double beta = policy_robustness(config_.rfpb.robustness, recent, w_, spec_, config_.rpb, layout_);
    auto& slot = stored_[static_cast<std::size_t>(k)];
    if (slot && beta <= slot->beta) return -1;
    slot = SteppingStone{.table = table_, .w = w_, .beta = beta};
    return k;
  }

  // The membership-weighted blend of the stored per-objective values, re-scalarised for `w`;
  // the current policy kept when no region with membership holds a policy. Returns whether the
  // blend holds another policy than the current one (`just_stored`: the region the current policy
  // was stored in, or -1): a blend of that region alone is the current policy again.
  bool blend(const Vector& w, int just_stored) {
    const std::vector<double> mu = fuzzy_memberships(w, centres_, config_.rfpb.regions);
    double total = 0;
    bool another = false;
    for (std::size_t k = 0; k < mu.size(); ++k) {
      if (!stored_[k] || mu[k] <= 0) continue;
      total += mu[k];
      another = another || static_cast<int>(k) != just_stored;
    }
    if (total == 0) return false;
    QTable out = table_;
    const auto m = static_cast<std::size_t>(out.objectives);
    std::fill(out.qv.begin(), out.qv.end(), 0.0);
    std::fill(out.visited.begin(), out.visited.end(), 0);
    out.init_vector = Vector::Zero(out.objectives);
    for (std::size_t k = 0; k < mu.size(); ++k) {
      if (!stored_[k] || mu[k] == 0) continue;
      const QTable& t = stored_[k]->table;
      const double share = mu[k] / total;
      for (std::size_t e = 0; e < out.qv.size(); ++e) out.qv[e] += share * t.qv[e];
      for (std::size_t s = 0; s < out.visited.size(); ++s) out.visited[s] |= t.visited[s];
      out.init_vector += share * t.init_vector;
    }
    for (std::size_t e = 0; e < out.q.size(); ++e) {
      double q = 0;
      for (std::size_t k = 0; k < m; ++k) q += w[static_cast<Eigen::Index>(k)] * out.qv[e * m + k];
      out.q[e] = q;
    }
    out.init_scalar = w.dot(out.init_vector);
    table_ = std::move(out);
    return another;
  }

  WorldSpec spec_;
  LearnerConfig config_;
  std::vector<Vector> centres_;
  std::vector<std::optional<SteppingStone>> stored_;
  Rng init_rng_;
  QTable table_;
  Vector w_;
  const Layout* layout_ = nullptr;
};

}  // namespace

std::unique_ptr<Learner> make_rfpb_learner(const WorldSpec& spec, const LearnerConfig& config,
                                           std::uint64_t init_seed) {
  if (config.rfpb.regions < 2) throw std::invalid_argument("RFPB needs at least two fuzzy regions");
  if (!(config.rfpb.membership > 0 && config.rfpb.membership <= 1))
    throw std::invalid_argument("RFPB's region membership threshold must be in (0, 1]");
  check_regret_oracle(config.rfpb.robustness, config.rpb);
  return std::make_unique<RfpbLearner>(spec, config, init_seed);
}

}  // namespace rpb
