#include "rpb/learning/protocol.h"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <stdexcept>

#include "rpb/learning/offline.h"
#include "rpb/learning/parallel.h"
#include "rpb/learning/pareto.h"
#include "rpb/learning/planning.h"
#include "rpb/learning/preferences.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/rng.h"

namespace rpb {

int effective_window(const RunConfig& c) {
  return c.window > 0 ? c.window : std::min(kDefaultWindow, c.episodes_per_preference);
}

LearnerConfig learner_config(const RunConfig& c) {
  LearnerConfig lc{.sql = c.sql, .rpb = c.rpb, .offline = c.offline, .rfpb = c.rfpb};
  if (!lc.rpb.optimal_return) {
    // The window's returns are undiscounted, so the optimum they are compared with is too.
    lc.rpb.optimal_return = [](const Vector& w, const Layout& layout) {
      return plan(layout, w, 1.0).scalarized;
    };
  }
  return lc;
}

std::string run_config_problem(const RunConfig& c, const WorldSpec& spec) {
  const int objectives = static_cast<int>(spec.objectives.size());
  if (c.preferences.empty()) return "the preference schedule is empty";
  for (std::size_t i = 0; i < c.preferences.size(); ++i)
    if (const std::string p = preference_problem(c.preferences[i], objectives); !p.empty())
      return fmt::format("preference {} {}", i + 1, p);
  if (c.episodes_per_preference < 1) return "episodes per preference must be at least 1";
  if (c.window < 0 || c.window > c.episodes_per_preference)
    return fmt::format("the window must be 1 to {} episodes (the episodes per preference)",
                       c.episodes_per_preference);
  if (c.eval_episodes < 0) return "greedy evaluation episodes must not be negative";
  if (std::string p = sql_config_problem(c.sql); !p.empty()) return p;
  if (c.algorithm == Algorithm::kRpb)
    if (std::string p = rpb_config_problem(c.rpb, objectives); !p.empty()) return p;
  if (c.preferences.size() > 1 && !c.control &&
      bootstrapping_changes(c.algorithm, learner_config(c), c.preferences) == 0) {
    if (c.algorithm == Algorithm::kRpb) {
      double largest = 0;
      for (std::size_t k = 1; k < c.preferences.size(); ++k)
        largest = std::max(largest, distance(c.rpb.distance, c.preferences[k], c.preferences[k - 1]));
      if (largest <= c.rpb.phi)
        return fmt::format(
            "RPB would never bootstrap: no change of the schedule has a {} distance above phi {} "
            "(the largest is {:.4g}); choose a smaller phi",
            distance_name(c.rpb.distance), c.rpb.phi, largest);
      return fmt::format(
          "RPB would never bootstrap: every change with a {} distance above phi {} hands back the "
          "policy just stored (it would be SQ-L keeping its policy); choose a smaller phi",
          distance_name(c.rpb.distance), c.rpb.phi);
    }
    return fmt::format(
        "RFPB would never bootstrap: no change of the schedule leaves its region for one holding "
        "another policy (membership threshold {}); choose a larger threshold or more regions",
        c.rfpb.membership);
  }
  if (c.quality_episodes < 1) return "quality evaluation needs at least one episode";
  if (c.hypervolume_reference && c.hypervolume_reference->size() != objectives)
    return "the hypervolume reference point needs one value per objective";
  // The quality measures and the regret metric plan over the layout (random layouts and
  // relocations keep its size and objects, so the base layout tells the work).
  const bool regret = (c.algorithm == Algorithm::kRpb && c.rpb.robustness == Robustness::kRegret) ||
                      (c.algorithm == Algorithm::kRfpb && c.rfpb.robustness == Robustness::kRegret);
  if (regret || (c.quality && learns_coverage_set(c.algorithm)))
    if (const std::string p =
            planning_problem(c.world.layout ? *c.world.layout : canonical_layout(c.world.name));
        !p.empty())
      return fmt::format("{} (the {} plans over it)", p, regret ? "regret metric" : "coverage-set quality");
  return {};
}

bool learns_coverage_set(Algorithm a) {
  return a == Algorithm::kRpb || a == Algorithm::kRfpb || a == Algorithm::kOls || a == Algorithm::kTlo;
}

const std::vector<std::string>& quality_names() {
  static const std::vector<std::string> names = {
      "hypervolume",      "true_hypervolume", "expected_utility", "true_expected_utility",
      "max_utility_loss", "cardinality",      "true_cardinality"};
  return names;
}

std::vector<double> quality_values(const Quality& q) {
  return {q.hypervolume,
          q.true_hypervolume,
          q.expected_utility,
          q.true_expected_utility,
          q.max_utility_loss,
          static_cast<double>(q.cardinality),
          static_cast<double>(q.true_cardinality)};
}

Quality quality_from_values(const std::vector<double>& v) {
  if (v.size() != quality_names().size())
    throw std::invalid_argument("a quality record needs one value per measure");
  return {.hypervolume = v[0],
          .true_hypervolume = v[1],
          .expected_utility = v[2],
          .true_expected_utility = v[3],
          .max_utility_loss = v[4],
          .cardinality = static_cast<int>(v[5]),
          .true_cardinality = static_cast<int>(v[6])};
}

namespace {

// Evaluated value vectors closer than this (relative) count as one point of a coverage set.
constexpr double kSameValueTolerance = 1e-9;
// Within a greedy evaluation the world copy is seeded with the evaluation's seed and the policy's
// tie-breaking with this substream of it.
constexpr std::uint64_t kEvalPolicySubstream = 1;

double mean_of(const std::vector<EpisodeRecord>& episodes, std::size_t from, std::size_t count) {
  double sum = 0;
  for (std::size_t i = from; i < from + count; ++i) sum += episodes[i].scalarized;
  return sum / static_cast<double>(count);
}

// The scalarized returns of the last `window` episodes before `end`.
std::vector<double> tail_returns(const std::vector<EpisodeRecord>& episodes, std::size_t end, int window) {
  std::vector<double> out;
  for (std::size_t i = end - static_cast<std::size_t>(window); i < end; ++i)
    out.push_back(episodes[i].scalarized);
  return out;
}

// The value vectors of a coverage set's policies, each evaluated greedily in `world`.
std::vector<Vector> evaluate_set(World& world, const CoverageSet& set, const RunConfig& c, Rng& rng) {
  std::vector<Vector> values;
  for (const SteppingStone& p : set.policies)
    values.push_back(evaluate_policy(
        world, [&](int s, Rng& r) { return stone_action(p, s, r); }, c.sql.gamma, c.quality_episodes, rng));
  return values;
}

Quality measure_quality(World& world, const CoverageSet& set, const RunConfig& c, Rng& rng) {
  const WorldSpec& spec = world.spec();
  const int objectives = static_cast<int>(spec.objectives.size());
  std::vector<Vector> truth;
  for (const CcsPoint& p : exact_ccs(world.layout(), c.sql.gamma)) truth.push_back(p.value);
  std::vector<Vector> learned;
  for (const Vector& v : evaluate_set(world, set, c, rng)) {  // distinct value vectors only
    bool seen = false;
    for (const Vector& u : learned)
      seen = seen || (u - v).cwiseAbs().maxCoeff() <= kSameValueTolerance * (1 + v.cwiseAbs().maxCoeff());
    if (!seen) learned.push_back(v);
  }
  const Vector reference = c.hypervolume_reference.value_or(spec.return_min);
  const std::vector<Vector> weights = evaluation_weights(objectives, 101);
  return Quality{.hypervolume = hypervolume(learned, reference),
                 .true_hypervolume = hypervolume(truth, reference),
                 .expected_utility = expected_utility(learned, weights),
                 .true_expected_utility = expected_utility(truth, weights),
                 .max_utility_loss = max_utility_loss(learned, truth, weights),
                 .cardinality = static_cast<int>(learned.size()),
                 .true_cardinality = static_cast<int>(truth.size())};
}

// The mean scalarized return under `w` of `episodes` greedy episodes of `learner`'s current
// policy, in a copy of `world` frozen at its current layout (the learning world is untouched).
double greedy_value(const World& world, const RunConfig& c, const Learner& learner, const Vector& w,
                    std::uint64_t seed) {
  WorldOptions frozen = c.world;
  frozen.layout = world.layout();
  frozen.random_layout = false;
  frozen.fixed_start = true;  // the layout holds the run's start
  frozen.relocation = {};
  auto copy = make_world(frozen);
  copy->reset(seed);
  Rng rng(derive_seed(seed, kEvalPolicySubstream));
  const Vector v = evaluate_policy(
      *copy, [&](int s, Rng& r) { return learner.act(s, r); }, 1.0, c.eval_episodes, rng);
  return w.dot(v);
}

// A run; `episodes_done`, when set, counts its episodes as its blocks end, and `stop`, when set
// and raised, ends it at the end of a block with RunSetStopped.
RunResult run_with_progress(const RunConfig& c, std::uint64_t seed, std::atomic<std::int64_t>* episodes_done,
                            const std::atomic<bool>* stop) {
  auto world = make_world(c.world);
  const WorldSpec& spec = world->spec();
  if (const std::string problem = run_config_problem(c, spec); !problem.empty())
    throw std::invalid_argument(problem);
  auto learner = make_learner(c.algorithm, spec, learner_config(c), derive_seed(seed, kInitStream));
  Rng rng(derive_seed(seed, kLearnerStream));
  if (learner->has_offline_phase()) {
    // The offline phase trains in a stationary copy of the run's world: same seed, same layout.
    WorldOptions stationary = c.world;
    stationary.relocation.every_episodes = 0;
    auto offline = make_world(stationary);
    offline->reset(derive_seed(seed, kWorldStream));
    Rng offline_rng(derive_seed(seed, kOfflineStream));
    learner->prepare(*offline, offline_rng);
  }
  RunResult result{.seed = seed};
  const auto per = static_cast<std::size_t>(c.episodes_per_preference);
  const int window = effective_window(c);
  const std::uint64_t eval_seed = derive_seed(seed, kEvalStream);
  result.episodes.reserve(per * c.preferences.size());
  bool first = true;
  for (std::size_t p = 0; p < c.preferences.size(); ++p) {
    const Vector& w = c.preferences[p];
    const bool boot = learner->begin_preference(
        w, p == 0 ? std::vector<double>{} : tail_returns(result.episodes, result.episodes.size(), window));
    if (p > 0) result.bootstrapped.push_back(boot ? 1 : 0);
    for (std::size_t e = 0; e < per; ++e) {
      const int start = first ? world->reset(derive_seed(seed, kWorldStream)) : world->reset();
      first = false;
      if (e == 0 && c.eval_episodes > 0)  // the policy the change handed over, before it learns
        result.greedy_start.push_back(greedy_value(*world, c, *learner, w, derive_seed(eval_seed, 2 * p)));
      const Episode ep = learner->episode(*world, start, rng);
      result.episodes.push_back({.preference = static_cast<int>(p),
                                 .steps = ep.steps,
                                 .terminated = ep.terminated,
                                 .scalarized = ep.scalarized,
                                 .returns = ep.returns});
      for (const Drift& d : c.world.drift)
        result.episodes.back().drift.push_back(drift_value(world->physics(), d));
    }
    if (c.eval_episodes > 0) {
      result.greedy_end.push_back(greedy_value(*world, c, *learner, w, derive_seed(eval_seed, 2 * p + 1)));
      if (p > 0) result.greedy_loss.push_back(result.greedy_end[p - 1] - result.greedy_start[p]);
    }
    if (episodes_done) episodes_done->fetch_add(static_cast<std::int64_t>(per), std::memory_order_relaxed);
    if (stop && stop->load()) throw RunSetStopped("the run set was stopped");
    const std::size_t begin = p * per;
    const auto win = static_cast<std::size_t>(window);
    result.gamma_c.push_back(mean_of(result.episodes, begin + per - win, win));
    result.gamma_l.push_back(mean_of(result.episodes, begin, win));
    if (p > 0) result.loss.push_back(result.gamma_c[p - 1] - result.gamma_l[p]);
  }
  result.coverage = learner->finish(tail_returns(result.episodes, result.episodes.size(), window));
  result.coverage.state = c.world.state;
  if (c.quality && learns_coverage_set(c.algorithm)) {
    Rng quality_rng(derive_seed(seed, kQualityStream));
    result.quality = measure_quality(*world, result.coverage, c, quality_rng);
  }
  return result;
}

}  // namespace

RunResult run_once(const RunConfig& config, std::uint64_t seed) {
  return run_with_progress(config, seed, nullptr, nullptr);
}

std::vector<RunResult> run_set(const RunConfig& config, int runs, std::uint64_t base_seed, int jobs,
                               const std::function<void(const Progress&)>& on_progress,
                               const std::atomic<bool>* stop) {
  if (runs < 1) throw std::invalid_argument("the number of runs must be at least 1");
  if (jobs < 1) throw std::invalid_argument("the number of jobs must be at least 1");
  {  // Validate once, up front, so that a bad config fails before any thread starts.
    const auto world = make_world(config.world);
    if (const std::string problem = run_config_problem(config, world->spec()); !problem.empty())
      throw std::invalid_argument(problem);
  }
  std::vector<RunResult> results(static_cast<std::size_t>(runs));
  std::atomic<int> done{0};
  std::atomic<std::int64_t> episodes_done{0};
  const Progress total{.runs = runs,
                       .episodes = static_cast<std::int64_t>(runs) * config.episodes_per_preference *
                                   static_cast<std::int64_t>(config.preferences.size())};
  auto report = [&] {
    Progress p = total;
    p.runs_done = done.load();
    p.episodes_done = episodes_done.load();
    on_progress(p);
  };
  parallel_for(
      runs, jobs,
      [&](int i) {
        if (stop && stop->load()) throw RunSetStopped("the run set was stopped");
        results[static_cast<std::size_t>(i)] = run_with_progress(
            config, derive_seed(base_seed, static_cast<std::uint64_t>(i)), &episodes_done, stop);
        done.fetch_add(1);
      },
      on_progress ? std::function<void()>(report) : std::function<void()>());
  return results;
}

Stat stat(const std::vector<double>& values) {
  Stat s;
  if (values.empty()) return s;
  for (double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  if (values.size() < 2) return s;
  double ss = 0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / static_cast<double>(values.size() - 1));
  return s;
}

Summary summarize(const std::vector<RunResult>& runs) {
  Summary s;
  if (runs.empty()) return s;
  auto column = [&](auto member, std::size_t k) {
    std::vector<double> values;
    values.reserve(runs.size());
    for (const RunResult& r : runs) values.push_back(static_cast<double>((r.*member)[k]));
    return stat(values);
  };
  auto columns = [&](auto member) {
    std::vector<Stat> out;
    for (std::size_t k = 0; k < (runs.front().*member).size(); ++k) out.push_back(column(member, k));
    return out;
  };
  auto run_means = [&](auto member) {
    std::vector<double> means;
    for (const RunResult& r : runs) {
      double sum = 0;
      for (double l : r.*member) sum += l;
      means.push_back((r.*member).empty() ? 0.0 : sum / static_cast<double>((r.*member).size()));
    }
    return stat(means);
  };
  s.gamma_c = columns(&RunResult::gamma_c);
  s.gamma_l = columns(&RunResult::gamma_l);
  s.loss = columns(&RunResult::loss);
  s.mean_loss = run_means(&RunResult::loss);
  s.greedy_end = columns(&RunResult::greedy_end);
  s.greedy_start = columns(&RunResult::greedy_start);
  s.greedy_loss = columns(&RunResult::greedy_loss);
  s.mean_greedy_loss = run_means(&RunResult::greedy_loss);
  s.bootstrapped = columns(&RunResult::bootstrapped);
  std::vector<double> counts;
  for (const RunResult& r : runs) {
    int n = 0;
    for (int b : r.bootstrapped) n += b;
    counts.push_back(n);
  }
  s.bootstraps = stat(counts);
  if (runs.front().quality) {
    std::vector<std::vector<double>> quality_columns(quality_names().size());
    for (const RunResult& r : runs) {
      const std::vector<double> values = quality_values(*r.quality);
      for (std::size_t k = 0; k < quality_columns.size(); ++k) quality_columns[k].push_back(values[k]);
    }
    s.quality.emplace();
    for (const auto& q : quality_columns) s.quality->push_back(stat(q));
  }
  return s;
}

}  // namespace rpb
