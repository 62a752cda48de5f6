#include "rpb/runs/run_config.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "rpb/learning/configuration.h"
#include "rpb/learning/preferences.h"
#include "rpb/runs/limits.h"
#include "rpb/worlds/input.h"

namespace rpb {

namespace {

// The command line's ranges (rpb/runs/limits.h) with its messages, for callers that are not the
// command line. A setting at its "not given" value (phi 0, window 0, gamma -1, jobs 0) is the
// default the option's help names, not a value to check.
void check_run_numbers(const RunArgs& a) {
  check_count("--runs", a.runs, 1, kMaxRuns);
  check_count("--episodes-per-pref", a.episodes_per_pref, 1, kMaxEpisodesPerPreference);
  if (a.window != 0) check_count("--window", a.window, 1, kMaxEpisodesPerPreference);
  check_count("--eval-episodes", a.eval_episodes, 0, kMaxEvalEpisodes);
  if (a.jobs != 0) check_count("--jobs", a.jobs, 1, kMaxJobs);
  if (a.phi != 0 && !(a.phi > 0 && std::isfinite(a.phi)))
    throw std::invalid_argument(fmt::format("--phi: must be a number > 0, got '{}'", a.phi));
  if (a.gamma != -1) check_real("--gamma", a.gamma, kUnitIntervalRange);
  check_real("--alpha", a.sql.alpha, kFractionRange);
  check_real("--epsilon", a.sql.epsilon, kUnitIntervalRange);
  check_count("--tlo-thresholds", a.tlo_thresholds, 1, kMaxTloThresholds);
  check_count("--rfpb-regions", a.rfpb_regions, 2, kMaxRfpbRegions);
  check_real("--rfpb-membership", a.rfpb_membership, kFractionRange);
  check_real("--ols-weight-floor", a.ols_weight_floor, kUnitIntervalRange);
  check_count("--max-offline-episodes", a.max_offline_episodes, 1, kMaxOfflineEpisodes);
}

}  // namespace

CheckedRun checked_run_config(const RunArgs& a) {
  check_run_numbers(a);
  const auto preset = parse_preset(a.config);
  if (!preset)
    throw std::invalid_argument(
        fmt::format("unknown configuration '{}' (expected paper or tuned)", excerpt(a.config)));
  RunConfig config{.world = world_options(
                       a.world, *preset == Preset::kPaper ? StateEncoding::kPaper : StateEncoding::kMarkov),
                   .episodes_per_preference = a.episodes_per_pref,
                   .window = a.window,
                   .eval_episodes = a.eval_episodes,
                   .quality = !a.no_quality};
  const StateEncoding state = config.world.state;
  apply_preset(*preset, a.world.world, config);
  config.world.state = state;  // an explicit --state wins over the configuration
  config.sql.alpha = a.sql.alpha;
  config.sql.epsilon = a.sql.epsilon;
  config.sql.gamma = a.gamma >= 0 ? a.gamma : default_gamma(a.world.world);
  if (!a.init.empty()) {
    const auto init = parse_initial_values(a.init);
    if (!init)
      throw std::invalid_argument(fmt::format(
          "unknown initial values '{}' (expected optimistic, zero, random or random:LO,HI with LO < HI)",
          excerpt(a.init)));
    config.sql.init = *init;
  }
  if (a.execution != "fixed" && a.execution != "learn")
    throw std::invalid_argument(
        fmt::format("unknown execution mode '{}' (expected fixed or learn)", excerpt(a.execution)));
  config.offline.learn_in_execution = a.execution == "learn";
  config.offline.tlo_thresholds = a.tlo_thresholds;
  config.offline.convergence.max_episodes = a.max_offline_episodes;
  config.offline.ols_weight_floor = a.ols_weight_floor;
  config.rfpb.regions = a.rfpb_regions;
  config.rfpb.membership = a.rfpb_membership;
  const auto algorithm = parse_algorithm(a.algo);
  if (!algorithm)
    throw std::invalid_argument(fmt::format(
        "unknown algorithm '{}' (expected rpb, sql, sql-keep, ols, tlo or rfpb)", excerpt(a.algo)));
  config.algorithm = *algorithm;
  const auto distance = parse_distance(a.distance);
  if (!distance)
    throw std::invalid_argument(fmt::format(
        "unknown distance '{}' (expected euclidean, hamming, cosine or manhattan)", excerpt(a.distance)));
  const auto robust = parse_robustness(a.robustness);
  if (!robust)
    throw std::invalid_argument(
        fmt::format("unknown robustness metric '{}' (expected stability, iod, cv, entropy or regret)",
                    excerpt(a.robustness)));
  config.rpb.distance = *distance;
  config.rpb.robustness = *robust;
  if (a.phi > 0) config.rpb.phi = a.phi;
  config.rfpb.robustness = *robust;
  const auto probe = make_world(config.world);
  const WorldSpec spec = probe->spec();
  config.preferences = resolve_preferences(a.prefs, spec.name, static_cast<int>(spec.objectives.size()),
                                           derive_seed(a.seed, kRandomScheduleStream));
  if (const std::string problem = run_config_problem(config, spec); !problem.empty())
    throw std::invalid_argument(problem);

  const std::uint64_t total = static_cast<std::uint64_t>(a.runs) * config.preferences.size() *
                              static_cast<std::uint64_t>(config.episodes_per_preference);
  if (total > kMaxRunSetEpisodes)
    throw std::invalid_argument(fmt::format(
        "{} runs x {} preferences x {} episodes is {} episodes; a run set holds at most {}", a.runs,
        config.preferences.size(), config.episodes_per_preference, total, kMaxRunSetEpisodes));
  return {std::move(config), spec};
}

}  // namespace rpb
