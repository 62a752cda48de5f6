#include "run_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "cli_options.h"
#include "rpb/learning/configuration.h"
#include "rpb/learning/preferences.h"
#include "rpb/learning/protocol.h"
#include "rpb/runs/output.h"
#include "rpb/runs/run_config.h"
#include "rpb/worlds/input.h"
#include "scenario_options.h"

namespace rpb::app {
namespace {

nlohmann::ordered_json to_json(const Vector& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
nlohmann::ordered_json to_json(const Stat& s) { return {{"mean", s.mean}, {"sd", s.sd}}; }

std::string episodes_csv(const std::vector<RunResult>& runs, const RunConfig& config, const WorldSpec& spec) {
  std::string csv = "run,pref_index,episode,steps,terminated,scalarized";
  for (const auto& o : spec.objectives) csv += ",w_" + o;
  for (const auto& o : spec.objectives) csv += "," + o;
  // The value each drift drew for the episode (docs/physics.md, "Physical drift"); none without drift.
  for (const Drift& d : config.world.drift) csv += ",drift_" + drift_name(d);
  csv += "\n";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const auto& episodes = runs[r].episodes;
    for (std::size_t e = 0; e < episodes.size(); ++e) {
      const EpisodeRecord& ep = episodes[e];
      csv += fmt::format("{},{},{},{},{},{}", r, ep.preference, e, ep.steps, ep.terminated ? 1 : 0,
                         ep.scalarized);
      const Vector& w = config.preferences[static_cast<std::size_t>(ep.preference)];
      for (Eigen::Index k = 0; k < w.size(); ++k) csv += fmt::format(",{}", w[k]);
      for (Eigen::Index k = 0; k < ep.returns.size(); ++k) csv += fmt::format(",{}", ep.returns[k]);
      for (const double v : ep.drift) csv += fmt::format(",{}", v);
      csv += "\n";
    }
  }
  return csv;
}

nlohmann::ordered_json summary_json(const RunArgs& a, const RunConfig& c, const WorldSpec& spec,
                                    const std::vector<RunResult>& runs,
                                    const std::vector<std::string>& policy_files) {
  const Summary s = summarize(runs);
  nlohmann::ordered_json j;
  j["rpb_version"] = RPB_VERSION;
  j["world"] = {
      {"name", spec.name},          {"version", spec.version},      {"objectives", spec.objectives},
      {"states", spec.state_count}, {"actions", spec.action_count}, {"step_limit", spec.step_limit}};
  nlohmann::ordered_json config = {
      {"world", a.world.world},
      {"backend", a.world.backend},
      {"map", a.world.map.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(a.world.map)},
      {"nonstationary", a.world.nonstationary},
      {"relocate_every", c.world.relocation.every_episodes},
      {"relocate_fraction", a.world.nonstationary ? c.world.relocation.fraction : 0.0},
      {"random_layout", a.world.random_layout},
      {"fixed_start", a.world.fixed_start},
      {"ticks_per_action", c.world.physics.ticks_per_action},
      {"physics", physics_json(c.world.physics, c.world.drift)},
      {"scenario", a.world.scenario_record},
      {"state", state_encoding_name(c.world.state)},
      {"preset", a.config},
      {"algorithm", a.algo},
      {"runs", a.runs},
      {"episodes_per_preference", c.episodes_per_preference},
      {"window", effective_window(c)},
      {"eval_episodes", c.eval_episodes},
      {"prefs", a.prefs},
      {"sql",
       {{"alpha", c.sql.alpha},
        {"gamma", c.sql.gamma},
        {"epsilon", c.sql.epsilon},
        {"initial_values", initial_values_name(c.sql.init)}}}};
  if (c.algorithm == Algorithm::kRpb)
    config["rpb"] = {{"phi", c.rpb.phi},
                     {"distance", distance_name(c.rpb.distance)},
                     {"robustness", robustness_name(c.rpb.robustness)}};
  if (c.algorithm == Algorithm::kRfpb)
    config["rfpb"] = {{"regions", c.rfpb.regions},
                      {"membership", c.rfpb.membership},
                      {"robustness", robustness_name(c.rfpb.robustness)}};
  if (c.algorithm == Algorithm::kOls || c.algorithm == Algorithm::kTlo) {
    const ConvergenceConfig& k = c.offline.convergence;
    config["offline"] = {{"execution", c.offline.learn_in_execution ? "learn" : "fixed"},
                         {"convergence",
                          {{"min_episodes", k.min_episodes},
                           {"block", k.block},
                           {"eval_episodes", k.eval_episodes},
                           {"patience", k.patience},
                           {"tolerance", k.tolerance},
                           {"max_episodes", k.max_episodes}}}};
    if (c.algorithm == Algorithm::kOls)
      config["offline"]["ols"] = {{"epsilon", c.offline.ols_epsilon},
                                  {"max_iterations", c.offline.ols_max_iterations},
                                  {"weight_floor", c.offline.ols_weight_floor}};
    else
      config["offline"]["tlo"] = {{"thresholds", c.offline.tlo_thresholds}, {"priority", spec.objectives}};
  }
  j["config"] = config;
  nlohmann::ordered_json seeds = nlohmann::ordered_json::array();
  for (const RunResult& r : runs) seeds.push_back(r.seed);
  j["seeds"] = {{"base", a.seed}, {"rule", "run i uses derive_seed(base, i)"}, {"runs", seeds}};
  const bool greedy = !s.greedy_end.empty();
  nlohmann::ordered_json prefs = nlohmann::ordered_json::array();
  for (std::size_t p = 0; p < c.preferences.size(); ++p) {
    prefs.push_back({{"index", p},
                     {"w", to_json(c.preferences[p])},
                     {"gamma_c", to_json(s.gamma_c[p])},
                     {"gamma_l", to_json(s.gamma_l[p])}});
    if (greedy) {
      prefs.back()["greedy_end"] = to_json(s.greedy_end[p]);
      prefs.back()["greedy_start"] = to_json(s.greedy_start[p]);
    }
  }
  j["preferences"] = prefs;
  nlohmann::ordered_json changes = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < s.loss.size(); ++k) {
    changes.push_back({{"from", k}, {"to", k + 1}, {"loss", to_json(s.loss[k])}});
    if (greedy) changes.back()["greedy_loss"] = to_json(s.greedy_loss[k]);
    changes.back()["bootstrapped"] = s.bootstrapped[k].mean;  // fraction of runs
  }
  j["changes"] = changes;
  j["mean_loss"] = to_json(s.mean_loss);
  if (greedy) j["mean_greedy_loss"] = to_json(s.mean_greedy_loss);
  j["bootstraps"] = to_json(s.bootstraps);
  if (s.quality) {
    nlohmann::ordered_json quality = {
        {"against", "exact CCS of each run's final layout (grid model)"},
        {"gamma", c.sql.gamma},
        {"hypervolume_reference", to_json(c.hypervolume_reference.value_or(spec.return_min))},
        {"utility_weights", 101}};
    for (std::size_t k = 0; k < quality_names().size(); ++k)
      quality[quality_names()[k]] = to_json((*s.quality)[k]);
    j["coverage_quality"] = quality;
  }
  j["coverage_sets"] = policy_files;
  return j;
}

// Refuses an --out that is a file, holds a run without --force, or holds anything rpb run does
// not write (which replacing it would delete).
void check_run_folder(const std::string& out, bool force) {
  namespace fs = std::filesystem;
  const std::string name = quote_path(out);
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw std::runtime_error(fmt::format("--out '{}' is a file, not a folder", name));
  if (const std::string problem = output_folder_problem(out); !problem.empty())
    throw std::runtime_error(problem);
  if (!fs::exists(out, ec)) return;
  if (fs::exists(fs::path(out) / "summary.json", ec) && !force)
    throw std::runtime_error(
        fmt::format("'{}' already holds a run (summary.json); pass --force to replace it", name));
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string n = entry.path().filename().string();
    const bool ours = n == "episodes.csv" || n == "summary.json" || n == "timing.json" || n == "policies";
    if (!ours)
      throw std::runtime_error(fmt::format(
          "'{}' holds '{}', which rpb run does not write; choose a new or empty folder", name, excerpt(n)));
  }
}

int execute(const RunArgs& a) {
  namespace fs = std::filesystem;
  const auto [config, spec] = checked_run_config(a);
  check_run_folder(a.out, a.force);  // before anything is created: a refusal leaves nothing behind
  OutputFolder folder(a.out);
  check_run_folder(a.out, a.force);  // again under the lock: another rpb may have finished there
  const fs::path dir(folder.staging());
  fs::create_directory(dir / "policies");

  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto start = std::chrono::steady_clock::now();
  auto last = start - std::chrono::seconds(10);
  const auto progress = [&](const Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::seconds(2) && p.runs_done < p.runs) return;
    last = now;
    const double seconds = std::chrono::duration<double>(now - start).count();
    const double rate = seconds > 0 ? static_cast<double>(p.episodes_done) / seconds : 0;
    const double left = rate > 0 ? static_cast<double>(p.episodes - p.episodes_done) / rate : 0;
    std::fprintf(stderr, "rpb run: %d/%d runs, %lld/%lld episodes, %.0f episodes/s, %.0f s left\n",
                 p.runs_done, p.runs, static_cast<long long>(p.episodes_done),
                 static_cast<long long>(p.episodes), rate, left);
  };
  const std::vector<RunResult> runs = run_set(config, a.runs, a.seed, jobs, progress);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<std::string> policy_files;
  std::int64_t steps = 0, episodes = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::string name = fmt::format("policies/run-{:03}.rpbcs", r);
    write_file_atomically((dir / name).string(), encode_coverage_set(runs[r].coverage));
    policy_files.push_back(name);
    for (const auto& ep : runs[r].episodes) steps += ep.steps, ++episodes;
  }
  write_file_atomically((dir / "episodes.csv").string(), episodes_csv(runs, config, spec));
  const nlohmann::ordered_json timing = {{"wall_seconds", wall},
                                         {"jobs", jobs},
                                         {"episodes", episodes},
                                         {"steps", steps},
                                         {"episodes_per_second", episodes / wall},
                                         {"steps_per_second", steps / wall}};
  write_file_atomically((dir / "timing.json").string(), timing.dump(2) + "\n");
  const nlohmann::ordered_json summary = summary_json(a, config, spec, runs, policy_files);
  write_file_atomically((dir / "summary.json").string(), summary.dump(2) + "\n");
  folder.commit();

  std::printf(
      "%s on %s (%s, %s configuration), %d run(s) x %zu preferences x %d episodes: mean loss %.4g (sd %.3g), "
      "%.1f s\n",
      a.algo.c_str(), spec.name.c_str(), a.world.backend.c_str(), a.config.c_str(), a.runs,
      config.preferences.size(), config.episodes_per_preference, summary["mean_loss"]["mean"].get<double>(),
      summary["mean_loss"]["sd"].get<double>(), wall);
  if (bootstrapping_changes(config.algorithm, learner_config(config), config.preferences) >= 0)
    std::printf("  bootstrapped at %.3g of %zu changes per run (mean)\n",
                summary["bootstraps"]["mean"].get<double>(), config.preferences.size() - 1);
  for (const auto& p : summary["preferences"]) {
    std::string greedy;
    if (p.contains("greedy_end"))
      greedy = fmt::format("  greedy {:.4g}", p["greedy_end"]["mean"].get<double>());
    std::printf("  P%d w=(%s)  Gamma_c %.4g%s\n", p["index"].get<int>() + 1,
                fmt::format("{}", fmt::join(p["w"].get<std::vector<double>>(), ", ")).c_str(),
                p["gamma_c"]["mean"].get<double>(), greedy.c_str());
  }
  std::printf("wrote %s/{episodes.csv,summary.json,timing.json,policies/}\n", a.out.c_str());
  return 0;
}

}  // namespace

std::function<int()> add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd =
      app.add_subcommand("run", "Run the paper's protocol: a preference schedule, learning in a world");
  add_world_options(*cmd, args->world);
  add_scenario_option(*cmd, args->world);
  cmd->add_option(
         "--config", args->config,
         "paper (random initial values, the paper's state encodings) or tuned (optimistic, Markov states)")
      ->capture_default_str();
  cmd->add_option("--init", args->init,
                  "Initial values: optimistic, zero, random or random:LO,HI (default: the configuration's)");
  cmd->add_option("--algo", args->algo,
                  "Algorithm: rpb, sql (re-initialise at each change), sql-keep, ols, tlo or rfpb")
      ->capture_default_str();
  cmd->add_option("--runs", args->runs, "Independent runs")
      ->check(count_in(1, kMaxRuns))
      ->capture_default_str();
  cmd->add_option("--episodes-per-pref", args->episodes_per_pref, "Episodes per preference")
      ->check(count_in(1, kMaxEpisodesPerPreference))
      ->capture_default_str();
  cmd->add_option(
         "--prefs", args->prefs,
         "Schedule: world (the world's default: the paper's Table for its tasks), paper, random:N or a file")
      ->check(kPath)
      ->capture_default_str();
  cmd->add_option("--phi", args->phi,
                  "RPB threshold (default: the paper's for the world, `rpb worlds` lists it)")
      ->check(kPositiveReal);
  cmd->add_option("--distance", args->distance, "RPB distance: euclidean, hamming, cosine or manhattan")
      ->capture_default_str();
  cmd->add_option("--robustness", args->robustness, "RPB robustness: stability, iod, cv, entropy or regret")
      ->capture_default_str();
  cmd->add_option("--window", args->window,
                  "Episodes averaged for Gamma_c and Gamma_l (default: 50, or fewer episodes per preference)")
      ->check(count_in(1, kMaxEpisodesPerPreference));
  cmd->add_option("--eval-episodes", args->eval_episodes,
                  "Greedy evaluation episodes at the start and end of each preference (0: none)")
      ->check(count_in(0, kMaxEvalEpisodes))
      ->capture_default_str();
  cmd->add_option("--alpha", args->sql.alpha, "SQ-L learning rate")->check(kFraction)->capture_default_str();
  cmd->add_option("--gamma", args->gamma, "Discount (default: the world's, `rpb worlds` lists it)")
      ->check(kUnitInterval);
  cmd->add_option("--epsilon", args->sql.epsilon, "SQ-L exploration rate")
      ->check(kUnitInterval)
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Base seed of the run set")->check(kCount)->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "Threads (default: all cores)")->check(count_in(1, kMaxJobs));
  cmd->add_option("--out", args->out, "Output folder")->required()->check(kPath);
  cmd->add_flag("--force", args->force, "Replace a run already in the output folder");
  cmd->add_option("--execution", args->execution,
                  "OLS and TLO after the offline phase: fixed (greedy) or learn (SQ-L)")
      ->capture_default_str();
  cmd->add_option("--tlo-thresholds", args->tlo_thresholds, "Thresholds of TLO's offline phase")
      ->check(count_in(1, kMaxTloThresholds))
      ->capture_default_str();
  cmd->add_option("--rfpb-regions", args->rfpb_regions, "Fuzzy regions per objective weight of RFPB")
      ->check(count_in(2, kMaxRfpbRegions))
      ->capture_default_str();
  cmd->add_option("--rfpb-membership", args->rfpb_membership,
                  "RFPB: a preference belongs to regions where its membership is at least this")
      ->check(kFraction)
      ->capture_default_str();
  cmd->add_option("--ols-weight-floor", args->ols_weight_floor,
                  "OLS: SQ-L learns at weights moved inside the simplex, each at least this")
      ->check(kUnitInterval)
      ->capture_default_str();
  cmd->add_option("--max-offline-episodes", args->max_offline_episodes,
                  "Episode cap of each offline training (OLS, TLO)")
      ->check(count_in(1, kMaxOfflineEpisodes))
      ->capture_default_str();
  cmd->add_flag("--no-quality", args->no_quality, "Skip the coverage-set quality measures");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    use_scenario(*cmd, args->world, &args->seed);
    return execute(*args);
  };
}

}  // namespace rpb::app
