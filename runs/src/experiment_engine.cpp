// The experiment engine (rpb/runs/experiment_engine.h): plans run into folders of unit files,
// resumable under a lock, sharded and merged, and the physical-drift comparison (docs/experiments.md).
#include "rpb/runs/experiment_engine.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>
#include <tuple>

#include "rpb/learning/experiment_records.h"
#include "rpb/learning/parallel.h"
#include "rpb/runs/limits.h"
#include "rpb/runs/output.h"
#include "rpb/runs/run_config.h"
#include "rpb/runs/scenario.h"
#include "rpb/worlds/input.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/registry.h"

namespace rpb {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A unit file read back: its folder, its path (which names it in errors), its text and its record.
struct FoundUnit {
  std::string folder, path, text;
  UnitRecord record;
};

// The unit files under `dir` (files named run-*, outside hidden folders) by their path relative
// to it, each read (a broken one refused) and checked against `plan` (plan_mismatch): throws one
// line naming the first file that is not a unit of `plan` in its place.
std::map<std::string, FoundUnit> read_units(const std::string& dir, const ExperimentPlan& plan) {
  std::map<std::string, FoundUnit> units;
  fs::path base(dir);
  if (!base.has_filename() && base.has_parent_path()) base = base.parent_path();  // "DIR/"
  for (auto it = fs::recursive_directory_iterator(base); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (name.starts_with('.')) {
      it.disable_recursion_pending();  // helpers of rpb's writers, or not rpb's
      continue;
    }
    if (!name.starts_with("run-") || !it->is_regular_file()) continue;
    const std::string path = it->path().string(),
                      relative = it->path().lexically_relative(base).generic_string();
    std::string text = read_input_file(path, kMaxExperimentFileBytes, "unit file");
    UnitRecord record = decode_unit(text, path);
    if (const std::string why = plan_mismatch(record, plan, relative); !why.empty())
      throw std::runtime_error(fmt::format("'{}': {}", quote_path(path), why));
    units.emplace(relative, FoundUnit{dir, path, std::move(text), std::move(record)});
  }
  return units;
}

// The finished record of run `run` of a cell (a twin's from its twin's file), or nullopt when
// there is none; throws one line naming the file when it holds another unit (unit_mismatch).
using FinishedUnit = std::function<std::optional<UnitRecord>(const Cell& cell, int run)>;

// The unit file of run `run` of `cell` (its twin's), relative to the experiment folder.
std::string source_path(const Cell& cell, int run) {
  Cell source = cell;
  std::tie(source.experiment, source.condition) = cell.source();
  return unit_path(source, run);
}

// `record`, read from `path`, if it is run `run` of `cell`; throws otherwise.
UnitRecord checked(UnitRecord record, const std::string& path, const ExperimentPlan& plan, const Cell& cell,
                   int run) {
  if (const std::string why = unit_mismatch(record, plan, cell, run); !why.empty())
    throw std::runtime_error(fmt::format("'{}': {}", quote_path(path), why));
  return record;
}

// The finished units of the folder `dir`, read when asked for.
FinishedUnit units_in(const fs::path& dir, const ExperimentPlan& plan) {
  return [dir, plan](const Cell& cell, int run) -> std::optional<UnitRecord> {
    const std::string path = (dir / source_path(cell, run)).string();
    std::optional<UnitRecord> u = read_unit(path);
    if (!u) return std::nullopt;
    return checked(std::move(*u), path, plan, cell, run);
  };
}

// The finished units among `units` (read_units), which must outlive the result.
FinishedUnit units_of(const std::map<std::string, FoundUnit>& units, const ExperimentPlan& plan) {
  return [&units, plan](const Cell& cell, int run) -> std::optional<UnitRecord> {
    const auto it = units.find(source_path(cell, run));
    if (it == units.end()) return std::nullopt;
    return checked(it->second.record, it->second.path, plan, cell, run);
  };
}

// The sweeps among the finished units, for the tuned comparisons.
SweepMean sweeps_in(const FinishedUnit& finished) {
  return [finished](const Cell& cell, const std::string& measure) -> std::optional<double> {
    double sum = 0;
    for (int r = 0; r < cell.runs; ++r) {
      const auto u = finished(cell, r);
      if (!u) return std::nullopt;
      sum += measure == "mean_loss" ? u->mean_loss() : u->sum_median();
    }
    return sum / cell.runs;
  };
}

// The summaries of `cells` from the finished units; nullopt if any unit is missing.
std::optional<Aggregates> aggregates_of(const FinishedUnit& finished, const ExperimentPlan& plan,
                                        const std::vector<Cell>& cells) {
  std::vector<std::vector<UnitRecord>> records(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (!cells[c].runs_itself()) continue;
    for (int r = 0; r < cells[c].runs; ++r) {
      auto u = finished(cells[c], r);
      if (!u) return std::nullopt;
      records[c].push_back(std::move(*u));
    }
  }
  return aggregate(plan, cells, records);
}

// Writes results.json, runs.csv and prefs.csv into `dir`.
void write_aggregates(const fs::path& dir, const Aggregates& a) {
  write_file_atomically((dir / "runs.csv").string(), a.runs_csv);
  write_file_atomically((dir / "prefs.csv").string(), a.prefs_csv);
  write_file_atomically((dir / "results.json").string(), a.results_json);
}

std::pair<int, int> parse_shard(const std::string& s) {
  if (s.empty()) return {1, 1};
  const auto slash = s.find('/');
  int k = 0, n = 0;
  try {
    std::size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("");
    k = std::stoi(s.substr(0, slash), &a);
    n = std::stoi(s.substr(slash + 1), &b);
    if (a != slash || b != s.size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument(fmt::format("--shard '{}' must be K/N with 1 <= K <= N", excerpt(s)));
  }
  if (n < 1 || k < 1 || k > n)
    throw std::invalid_argument(fmt::format("--shard '{}' must be K/N with 1 <= K <= N", excerpt(s)));
  return {k, n};
}

// One run of one cell.
struct Unit {
  std::size_t cell;
  int run;
};

// The units of `cells` in shard `shard_k` of `shard_n` that are not finished; throws when a
// finished one's file holds another unit.
std::vector<Unit> pending_units(const std::vector<Cell>& cells, const FinishedUnit& finished, int shard_k,
                                int shard_n) {
  std::vector<Unit> todo;
  std::size_t index = 0;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (!cells[c].runs_itself()) continue;
    for (int r = 0; r < cells[c].runs; ++r, ++index) {
      if (static_cast<int>(index % static_cast<std::size_t>(shard_n)) != shard_k - 1) continue;
      if (!finished(cells[c], r)) todo.push_back({c, r});
    }
  }
  return todo;
}

// The files a unit leaves beside its record when it is the first run of its cell
// (docs/experiments.md, "Saved coverage sets"): the learned coverage set and the run's first layout.
constexpr int kSavedRuns = 1;
bool is_saved_policy_file(const std::string& name) {
  return name.starts_with("policy-") && (name.ends_with(".rpbcs") || name.ends_with(".map"));
}

// Writes the coverage set run `run` of `cell` learned, and the layout of its first episode (where
// a comparison draws a random layout per run, the one its set was learned in), beside the unit's
// record: `policy-NNN.rpbcs` and `policy-NNN.map`. Written before the record, so that a finished
// unit has its files.
void write_saved_policy(const fs::path& dir, const Cell& cell, int run, const RunConfig& config,
                        std::uint64_t seed, const RunResult& result) {
  if (run >= kSavedRuns) return;
  const fs::path base = (dir / unit_path(cell, run)).parent_path() / fmt::format("policy-{:03}", run);
  fs::create_directories(base.parent_path());
  auto world = make_world(config.world);
  world->reset(derive_seed(seed, kWorldStream));  // the run's first reset (protocol.cpp)
  write_file_atomically(base.string() + ".map", format_map(world->layout()));
  write_file_atomically(base.string() + ".rpbcs", encode_coverage_set(result.coverage));
}

// The saved coverage sets and layouts under `dir` (is_saved_policy_file, outside hidden
// folders), by their path relative to it.
std::map<std::string, std::string> saved_policies(const std::string& dir) {
  std::map<std::string, std::string> files;
  const fs::path base(dir);
  for (auto it = fs::recursive_directory_iterator(base); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (name.starts_with('.')) {
      it.disable_recursion_pending();
      continue;
    }
    if (!is_saved_policy_file(name) || !it->is_regular_file()) continue;
    files.emplace(it->path().lexically_relative(base).generic_string(),
                  read_input_file(it->path().string(), kMaxCoverageFileBytes, "saved coverage set"));
  }
  return files;
}

// Runs the units of `cells` (one phase) that `pending_units` lists.
void run_units(const ExperimentPlan& plan, const std::vector<Cell>& cells, const fs::path& dir, int jobs,
               int shard_k, int shard_n, const ExperimentProgress& progress) {
  const std::vector<Unit> todo = pending_units(cells, units_in(dir, plan), shard_k, shard_n);
  std::atomic<int> done{0};
  const auto start = std::chrono::steady_clock::now();
  std::mutex print;
  parallel_for(static_cast<int>(todo.size()), jobs, [&](int i) {
    const Unit& unit = todo[static_cast<std::size_t>(i)];
    const Cell& cell = cells[unit.cell];
    const std::uint64_t seed = unit_seed(plan, cell, unit.run);
    const RunConfig config = unit_config(cell, seed);
    const RunResult r = run_once(config, seed);
    const fs::path path = dir / unit_path(cell, unit.run);
    fs::create_directories(path.parent_path());
    write_saved_policy(dir, cell, unit.run, config, seed, r);
    write_file_atomically(path.string(), encode_unit(unit_record(plan, cell, unit.run, config, r)));
    const int d = done.fetch_add(1) + 1;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!progress) return;
    std::lock_guard lock(print);
    progress(fmt::format("rpb experiment: {}/{} runs ({} {} {} #{}), {:.0f} s, about {:.0f} s left", d,
                         todo.size(), cell.experiment, cell.world, cell.condition, unit.run, s,
                         s / d * static_cast<double>(todo.size() - static_cast<std::size_t>(d))));
  });
}

// The first difference between two plans, as plan_difference gives it, except that scenarios are
// compared by their contents: the path a scenario was given by is information (the same file
// named from another folder, or a copy elsewhere, is the same scenario).
std::string experiment_difference(const ExperimentPlan& recorded, const ExperimentPlan& wanted) {
  if (recorded.scenario.empty() || wanted.scenario.empty()) return plan_difference(recorded, wanted);
  if (const std::string d = scenario_difference(nlohmann::ordered_json::parse(recorded.scenario),
                                                nlohmann::ordered_json::parse(wanted.scenario));
      !d.empty())
    return "scenario " + d;
  ExperimentPlan same = recorded;
  same.scenario = wanted.scenario;
  return plan_difference(same, wanted);
}

// Refuses a folder whose plan.json is another plan's.
void check_plan(const fs::path& dir, const ExperimentPlan& plan) {
  const fs::path path = dir / "plan.json";
  if (!fs::exists(path)) return;
  if (const std::string d = experiment_difference(read_plan(path.string()), plan); !d.empty())
    throw std::runtime_error(
        fmt::format("'{}' holds another experiment ({}); use another folder", quote_path(dir.string()), d));
}

// Counts the planned units that are finished, of all planned.
std::pair<int, int> units_present(const FinishedUnit& finished, const std::vector<Cell>& cells) {
  int have = 0, all = 0;
  for (const Cell& c : cells) {
    if (!c.runs_itself()) continue;
    for (int r = 0; r < c.runs; ++r, ++all) have += finished(c, r).has_value();
  }
  return {have, all};
}

// The physical-drift comparison (docs/experiments.md, "physical"): every comparison algorithm on
// the force dynamics with drifting physics, the runs of a world paired by seed across algorithms.
// Not sharded nor resumable: one folder, written whole.
const std::vector<std::string>& physical_drift() {
  static const std::vector<std::string> drift = {"friction=2:6,every=100", "thrust=10:22,every=100",
                                                 "thruster-east=0.5:1,every=200"};
  return drift;
}
const std::vector<std::string>& physical_algorithms() {
  static const std::vector<std::string> algorithms = {"rpb", "sql", "sql-keep", "ols", "tlo", "rfpb"};
  return algorithms;
}

// A folder experiment physical may replace: none, an empty one, or an earlier physical
// comparison's (results.json saying so, runs.csv, nothing else). Anything else is the user's.
void check_physical_folder(const std::string& out) {
  if (const std::string problem = output_folder_problem(out); !problem.empty())
    throw std::runtime_error(problem);
  const fs::path dir(out);
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    bool ours = name == "runs.csv" && e.is_regular_file(ec);
    if (name == "results.json" && e.is_regular_file(ec))
      if (const auto text = read_text(e.path())) {
        const auto json = nlohmann::ordered_json::parse(*text, nullptr, false);
        ours = json.is_object() && json.value("experiment", "") == "physical";
      }
    if (!ours)
      throw std::runtime_error(
          fmt::format("'{}' holds '{}', which is not an experiment physical's; it replaces only its own "
                      "folders: use another",
                      quote_path(out), quote_path(name)));
  }
}

// Refuses the request's numbers outside the command line's ranges (rpb/runs/limits.h), with its
// messages, before anything is written, and a scenario that apply_experiment_scenario did not read.
void check_request_numbers(const ExperimentRequest& a) {
  // 0 jobs, runs or episodes: the default (all cores, the scale's).
  check_count("--ticks-per-action", a.ticks_per_action, 1, kMaxTicksPerAction);
  if (a.jobs != 0) check_count("--jobs", a.jobs, 1, kMaxJobs);
  if (a.runs != 0) check_count("--runs", a.runs, 1, kMaxRuns);
  if (a.episodes != 0) check_count("--episodes-per-pref", a.episodes, 1, kMaxEpisodesPerPreference);
  if (!a.scenario.empty() && a.scenario_json.empty())
    throw std::invalid_argument("the request names a scenario that apply_experiment_scenario has not read");
}

std::string run_physical(const ExperimentRequest& a, const ExperimentProgress& progress) {
  check_request_numbers(a);
  if (!a.shard.empty() || a.phase != "both" || !a.sweeps.empty())
    throw std::invalid_argument("experiment physical takes no --shard, --phase or --sweeps");
  // Force dynamics is a Bullet-backend mode (docs/experiments.md, "physical").
  if (a.backend != "bullet")
    throw std::invalid_argument(fmt::format(
        "experiment physical runs the force dynamics of the bullet backend; backend '{}' does not apply",
        excerpt(a.backend)));
  const std::optional<Scale> scale = scale_named(a.scale);
  if (!scale)
    throw std::invalid_argument(
        fmt::format("unknown scale '{}' (expected paper or quick)", excerpt(a.scale)));
  // The loss is measured over the scale's window of episodes at each preference's end, so a
  // preference needs at least that many (docs/experiments.md, "physical").
  if (a.episodes > 0 && a.episodes < scale->window)
    throw std::invalid_argument(fmt::format(
        "experiment physical needs --episodes-per-pref of at least {} at scale {} (its window of {} "
        "episodes), got {}",
        scale->window, scale->name, scale->window, a.episodes));
  const std::vector<std::string> worlds =
      a.world == "all" ? paper_worlds() : std::vector<std::string>{a.world};
  for (const auto& w : worlds) world_definition(w);
  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  check_physical_folder(a.out);
  OutputFolder folder(a.out);
  nlohmann::ordered_json results = {
      {"experiment", "physical"},
      {"rpb_version", RPB_VERSION},
      {"scale", scale->name},
      {"config", a.config},
      {"seed", a.seed},
      {"algorithms", physical_algorithms()},
      {"scenario", a.scenario_json.empty() ? nlohmann::ordered_json(nullptr)
                                           : nlohmann::ordered_json::parse(a.scenario_json)},
      {"worlds", nlohmann::ordered_json::object()}};
  std::string csv =
      "world,algorithm,run,seed,mean_loss,mean_greedy_loss,mean_gamma_c,mean_gamma_l,bootstraps\n";
  for (std::size_t wi = 0; wi < worlds.size(); ++wi) {
    for (const std::string& algo : physical_algorithms()) {
      RunArgs r;
      r.world.world = worlds[wi];
      r.world.dynamics = "force";
      r.world.drift = physical_drift();
      r.world.random_layout = true;
      r.world.ticks_per_action = a.ticks_per_action;
      r.algo = algo;
      r.config = a.config;
      r.prefs = "paper";
      r.runs = a.runs > 0 ? a.runs : scale->comparison_runs;
      r.episodes_per_pref = a.episodes > 0 ? a.episodes : scale->episodes;
      r.window = scale->window;
      r.eval_episodes = scale->eval_episodes;
      r.tlo_thresholds = scale->tlo_thresholds;
      r.max_offline_episodes = scale->convergence.max_episodes;
      r.no_quality = true;
      const CheckedRun checked = checked_run_config(r);
      if (progress)
        progress(fmt::format("rpb experiment physical: {} {}, {} runs", worlds[wi], algo, r.runs));
      const std::uint64_t base = derive_seed(a.seed, wi);  // paired: every algorithm meets the same seeds
      const std::vector<RunResult> runs = run_set(checked.config, r.runs, base, jobs);
      const Summary s = summarize(runs);
      results["worlds"][worlds[wi]][algo] = {{"mean_loss", s.mean_loss.mean},
                                             {"mean_loss_sd", s.mean_loss.sd},
                                             {"mean_greedy_loss", s.mean_greedy_loss.mean},
                                             {"mean_greedy_loss_sd", s.mean_greedy_loss.sd}};
      if (algo == physical_algorithms().front())
        results["worlds"][worlds[wi]]["physics"] =
            physics_json(checked.config.world.physics, checked.config.world.drift);
      // Per run: the mean loss and greedy loss over the changes, the mean Γ_c and Γ_l over the
      // preferences, and how many of the changes the learner bootstrapped at.
      auto mean = [](const std::vector<double>& v) {
        double sum = 0;
        for (const double x : v) sum += x;
        return sum / static_cast<double>(std::max<std::size_t>(1, v.size()));
      };
      for (std::size_t i = 0; i < runs.size(); ++i) {
        const RunResult& run = runs[i];
        int bootstraps = 0;
        for (const int b : run.bootstrapped) bootstraps += b;
        csv += fmt::format("{},{},{},{},{},{},{},{},{}\n", worlds[wi], algo, i, run.seed, mean(run.loss),
                           mean(run.greedy_loss), mean(run.gamma_c), mean(run.gamma_l), bootstraps);
      }
    }
  }
  const std::filesystem::path dir(folder.staging());
  write_file_atomically((dir / "runs.csv").string(), csv);
  write_file_atomically((dir / "results.json").string(), results.dump(2) + "\n");
  folder.commit();
  return fmt::format("wrote {}/{{results.json,runs.csv}}", a.out);
}

// Adds `more` (read_units of one folder) to `units`; throws when a unit differs between them.
void add_units(std::map<std::string, FoundUnit>& units, std::map<std::string, FoundUnit>&& more) {
  for (auto& [relative, unit] : more) {
    const auto [it, added] = units.try_emplace(relative, std::move(unit));
    if (!added && it->second.text != unit.text)
      throw std::runtime_error(fmt::format("'{}' differs between '{}' and '{}'", quote_path(relative),
                                           quote_path(it->second.folder), quote_path(unit.folder)));
  }
}

}  // namespace

// The scenario keys an experiment takes: the rest (dynamics, physics, layouts, drift) its plan
// fixes (docs/experiments.md, "Scenarios").
const std::vector<std::string>& experiment_scenario_keys() {
  static const std::vector<std::string> keys = {"world", "backend", "physics.ticks_per_action", "seed"};
  return keys;
}

void apply_experiment_scenario(const OptionGiven& given, ExperimentRequest& a) {
  if (a.scenario.empty()) return;
  // Parsed, not read with its map: an experiment's scenario names none (the key is refused).
  const Scenario s =
      parse_scenario(read_input_file(a.scenario, kMaxScenarioBytes, "scenario file"), a.scenario);
  refuse_keys_except(s, experiment_scenario_keys(), "an experiment");
  if (s.contents.contains("world") && !given("--world")) a.world = s.world.world;
  if (s.contents.contains("backend") && !given("--backend")) a.backend = s.world.backend;
  if (s.contents.contains("physics") && !given("--ticks-per-action"))
    a.ticks_per_action = s.world.ticks_per_action;
  if (s.seed && !given("--seed")) a.seed = *s.seed;
  a.scenario_json = scenario_record(s).dump();
}

std::string run_experiment(const ExperimentRequest& a, const ExperimentProgress& progress) {
  if (a.name == "physical") return run_physical(a, progress);
  if (a.name != "physical" && (a.runs > 0 || a.episodes > 0))
    throw std::invalid_argument("--runs and --episodes-per-pref are for experiment physical only");
  ExperimentPlan plan{
      .scale = a.scale, .seed = a.seed, .ticks_per_action = a.ticks_per_action, .scenario = a.scenario_json};
  const auto& names = experiment_names();
  if (a.name == "all")
    plan.experiments = programme();
  else if (std::find(names.begin(), names.end(), a.name) != names.end())
    plan.experiments = {a.name};
  else
    throw std::invalid_argument(
        fmt::format("unknown experiment '{}' (expected {} or all)", excerpt(a.name), fmt::join(names, ", ")));
  if (a.world == "all")
    plan.worlds = paper_worlds();
  else if (find_world(a.world))
    plan.worlds = {a.world};
  else
    throw std::invalid_argument(
        fmt::format("unknown world '{}' (expected {} or all)", excerpt(a.world), world_list(", ")));
  const auto backend = parse_backend(a.backend);
  if (!backend)
    throw std::invalid_argument(
        fmt::format("unknown backend '{}' (expected bullet or grid)", excerpt(a.backend)));
  plan.backend = *backend;
  const auto preset = parse_preset(a.config);
  if (!preset)
    throw std::invalid_argument(
        fmt::format("unknown configuration '{}' (expected paper or tuned)", excerpt(a.config)));
  plan.preset = *preset;
  if (!scale_named(a.scale))
    throw std::invalid_argument(
        fmt::format("unknown scale '{}' (expected paper or quick)", excerpt(a.scale)));
  check_request_numbers(a);
  const auto [k, n] = parse_shard(a.shard);
  if (a.phase != "both" && a.phase != "sweeps" && a.phase != "comparisons")
    throw std::invalid_argument(
        fmt::format("unknown phase '{}' (expected sweeps, comparisons or both)", excerpt(a.phase)));
  const fs::path dir(a.out);
  const fs::path sweeps = a.sweeps.empty() ? dir : fs::path(a.sweeps);
  const bool tuned_comparisons = plan.preset == Preset::kTuned && a.phase != "sweeps" &&
                                 std::any_of(plan.experiments.begin(), plan.experiments.end(),
                                             [](const std::string& e) { return !is_sweep(e); });
  if (n > 1 && tuned_comparisons && a.sweeps.empty() && plan.experiments.size() > 2)
    throw std::invalid_argument(
        "a sharded run of the tuned comparisons needs the merged sweeps: run --phase sweeps in every shard, "
        "merge them, then --phase comparisons --sweeps MERGED_DIR");
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw std::runtime_error(fmt::format("--out '{}' is a file, not a folder", quote_path(a.out)));
  if (const std::string problem = output_folder_problem(a.out); !problem.empty())
    throw std::runtime_error(problem);
  std::vector<std::string> phases;
  for (const std::string& e : plan.experiments)
    if (!(a.phase == "sweeps" && !is_sweep(e)) && !(a.phase == "comparisons" && is_sweep(e)))
      phases.push_back(e);
  // The cells of one phase, the tuned comparisons configured from the sweeps finished so far.
  const auto cells_of = [&](const std::string& experiment) {
    ExperimentPlan phase = plan;
    phase.experiments = {experiment};
    return make_cells(phase, sweeps_in(units_in(sweeps, plan)));
  };
  create_parent_folders(a.out);
  const FolderLock lock(a.out);
  // Under the lock, before anything is written: every unit file there must be a unit of this plan
  // in its place, and every finished unit of the phases to run the record of its cell.
  if (fs::exists(dir)) {
    check_plan(dir, plan);
    read_units(a.out, plan);
    for (const std::string& experiment : phases)
      pending_units(cells_of(experiment), units_in(dir, plan), k, n);
    remove_temporaries(a.out);  // what killed runs left
  }
  fs::create_directories(dir);
  write_file_atomically((dir / "plan.json").string(), encode_plan(plan));
  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Sweeps first: the tuned comparisons configure RPB from their results.
  nlohmann::ordered_json timing = nlohmann::ordered_json::object();
  for (const std::string& experiment : phases) {
    const auto t0 = std::chrono::steady_clock::now();
    run_units(plan, cells_of(experiment), dir, jobs, k, n, progress);
    timing[experiment] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (n == 1) {  // a resumed experiment keeps the times of the phases it did not rerun
    nlohmann::ordered_json all = nlohmann::ordered_json::object();
    if (const auto text = read_text(dir / "timing.json"))
      all = nlohmann::ordered_json::parse(*text, nullptr, false);
    if (!all.is_object()) all = nlohmann::ordered_json::object();
    for (auto& [key, value] : timing.items()) all[key] = value;
    all["jobs"] = jobs;
    write_file_atomically((dir / "timing.json").string(), all.dump(2) + "\n");
  }
  if (n == 1 && a.phase == "both") {
    const auto aggregates =
        aggregates_of(units_in(dir, plan), plan, make_cells(plan, sweeps_in(units_in(sweeps, plan))));
    if (!aggregates) throw std::runtime_error("some runs are missing; run again to finish them");
    write_aggregates(dir, *aggregates);
    return fmt::format("wrote {}/{{results.json,runs.csv,prefs.csv}}", a.out);
  }
  return fmt::format("{}: shard {}/{}, phase {} done; combine the shards with rpb merge", a.out, k, n,
                     a.phase);
}

std::string merge_experiments(const std::string& out, const std::vector<std::string>& sources) {
  if (sources.empty()) throw std::invalid_argument("rpb merge needs at least one shard folder");
  // Every shard is read and checked before anything is written: its plan, each of its units, and
  // their agreement with the other shards'.
  std::optional<ExperimentPlan> plan;
  for (const std::string& s : sources) {
    const fs::path path = fs::path(s) / "plan.json";
    if (!fs::exists(path))
      throw std::runtime_error(fmt::format("'{}' is not an experiment folder (no plan.json)", quote_path(s)));
    const ExperimentPlan p = read_plan(path.string());
    if (plan)
      if (const std::string d = experiment_difference(p, *plan); !d.empty())
        throw std::runtime_error(fmt::format("'{}' is a shard of another experiment ({})", quote_path(s), d));
    if (!plan) plan = p;
  }
  std::map<std::string, FoundUnit> units;
  for (const std::string& s : sources) add_units(units, read_units(s, *plan));
  // The saved coverage sets travel with their units; two shards must agree on one.
  std::map<std::string, std::pair<std::string, std::string>> policies;  // relative -> (folder, bytes)
  for (const std::string& s : sources)
    for (auto& [relative, bytes] : saved_policies(s)) {
      const auto [it, added] = policies.try_emplace(relative, s, std::move(bytes));
      if (!added && it->second.second != bytes)
        throw std::runtime_error(fmt::format("'{}' differs between '{}' and '{}'", quote_path(relative),
                                             quote_path(it->second.first), quote_path(s)));
    }
  // The merged folder is built whole beside its place, holding what an existing one holds, and
  // swapped in once complete: a failure or a kill leaves the folder as it was.
  OutputFolder folder(out);
  const bool existed = fs::exists(out);
  if (existed) {
    check_plan(out, *plan);
    add_units(units, read_units(out, *plan));
    for (auto& [relative, bytes] : saved_policies(out)) {
      const auto it = policies.find(relative);
      if (it != policies.end() && it->second.second != bytes)
        throw std::runtime_error(fmt::format("'{}' differs between '{}' and '{}'", quote_path(relative),
                                             quote_path(it->second.first), quote_path(out)));
    }
  }
  const FinishedUnit finished = units_of(units, *plan);
  const auto cells = make_cells(*plan, sweeps_in(finished));
  const auto [have, all] = units_present(finished, cells);
  const auto aggregates = have == all ? aggregates_of(finished, *plan, cells) : std::nullopt;
  const fs::path dir(folder.staging());
  if (existed) {
    fs::copy(out, dir, fs::copy_options::recursive | fs::copy_options::create_hard_links);
    remove_temporaries(dir.string());
  }
  write_file_atomically((dir / "plan.json").string(), encode_plan(*plan));
  for (const auto& [relative, unit] : units) {
    const fs::path target = dir / relative;
    if (fs::exists(target)) continue;  // the existing folder's
    fs::create_directories(target.parent_path());
    write_file_atomically(target.string(), unit.text);
  }
  for (const auto& [relative, source] : policies) {
    const fs::path target = dir / relative;
    if (fs::exists(target)) continue;  // the existing folder's
    fs::create_directories(target.parent_path());
    write_file_atomically(target.string(), source.second);
  }
  if (aggregates) write_aggregates(dir, *aggregates);
  folder.commit();
  if (!aggregates)
    return fmt::format(
        "merged {} folder(s) into {}: {} of {} runs present; the summaries are written once all are",
        sources.size(), out, have, all);
  return fmt::format("merged {} folder(s) into {}/{{results.json,runs.csv,prefs.csv}}", sources.size(), out);
}

}  // namespace rpb
