#include "rpb/runs/run_config.h"

#include <fmt/format.h>

#include <cstdint>
#include <stdexcept>

#include "rpb/learning/configuration.h"
#include "rpb/learning/preferences.h"
#include "rpb/runs/limits.h"
#include "rpb/worlds/input.h"

namespace rpb {

CheckedRun checked_run_config(const RunArgs& a) {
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
