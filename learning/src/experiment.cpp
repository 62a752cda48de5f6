#include "rpb/learning/experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "json_fields.h"
#include "plan_fields.h"
#include "rpb/learning/distance.h"
#include "rpb/learning/preferences.h"
#include "rpb/worlds/checksum.h"
#include "rpb/worlds/registry.h"

namespace rpb {
namespace {

using Json = nlohmann::ordered_json;
namespace jf = json_fields;

// A name field of an experiment file, and a list of them.
std::string name_field(const jf::Json& j, std::string_view key) {
  return jf::name(j, key, kMaxExperimentNameBytes);
}
std::vector<std::string> names_field(const jf::Json& j, std::string_view key) {
  constexpr std::size_t kMaxNames = 64;
  return jf::names(j, key, kMaxNames, kMaxExperimentNameBytes);
}

// The initial values the `init` experiment compares, with the labels its conditions carry.
struct InitChoice {
  const char* label = nullptr;
  InitialValues init;
};
const InitChoice kInitChoices[] = {{"optimistic", {.kind = InitKind::kOptimistic}},
                                   {"zero", {.kind = InitKind::kZero}},
                                   {"random", kPaperInit},
                                   {"random-bounds", {.kind = InitKind::kRandom, .bounds = true}}};

const Algorithm kComparisonAlgorithms[] = {Algorithm::kRpb, Algorithm::kRfpb, Algorithm::kOls,
                                           Algorithm::kTlo, Algorithm::kSql};
const Robustness kMetrics[] = {Robustness::kStability, Robustness::kIod, Robustness::kCv,
                               Robustness::kEntropy, Robustness::kRegret};
const Distance kDistances[] = {Distance::kEuclidean, Distance::kHamming, Distance::kCosine,
                               Distance::kManhattan};

// The paper's threshold grid, 0.05 .. 0.50 in Euclidean units.
constexpr int kPhiSteps = 10;
double phi_step(int k) { return k * 5 / 100.0; }  // 0.05 k, without the rounding of 0.05 * k

double largest_change(Distance d, const std::vector<Vector>& schedule) {
  double largest = 0;
  for (std::size_t k = 1; k < schedule.size(); ++k)
    largest = std::max(largest, distance(d, schedule[k], schedule[k - 1]));
  return largest;
}

// A distance's own phi grid: the paper's Euclidean grid scaled by the ratio of the schedule's
// largest change under that distance to its largest Euclidean change (Manhattan: exactly sqrt 2
// for two objectives).
std::vector<double> phi_grid(Distance d, const std::vector<Vector>& schedule) {
  const double euclidean = largest_change(Distance::kEuclidean, schedule);
  const double ratio = euclidean > 0 ? largest_change(d, schedule) / euclidean : 1.0;
  std::vector<double> grid;
  for (int k = 1; k <= kPhiSteps; ++k) grid.push_back(ratio == 1.0 ? phi_step(k) : phi_step(k) * ratio);
  return grid;
}

// Why a cell's RPB or RFPB would never bootstrap on its schedule, or empty.
std::string degenerate(const Cell& cell) {
  if (cell.random_schedule > 0) return {};
  const int changes =
      bootstrapping_changes(cell.config.algorithm, learner_config(cell.config), cell.config.preferences);
  if (changes != 0) return {};
  return cell.config.algorithm == Algorithm::kRpb
             ? fmt::format(
                   "no change of the schedule hands over another policy under a {} distance above phi {:.4g}",
                   distance_name(cell.config.rpb.distance), cell.config.rpb.phi)
             : "no change of the schedule leaves its fuzzy region for one holding another policy";
}

// Whether RPB with `a` and with `b` (thresholds and distances) decides alike on `schedule`: RPB
// reads its distance only between preferences of the schedule, comparing it with phi (a change's
// significance, a stored policy's region) and, from one preference, with the distances to others
// (the nearest stored policy), so equal outcomes of every such comparison give equal runs.
bool same_decisions(const RpbConfig& a, const RpbConfig& b, const std::vector<Vector>& schedule) {
  const std::size_t n = schedule.size();
  auto order = [](double u, double v) { return u < v ? -1 : (u > v ? 1 : 0); };
  for (std::size_t x = 0; x < n; ++x) {
    std::vector<double> da, db;
    for (std::size_t y = 0; y < n; ++y) {
      da.push_back(distance(a.distance, schedule[x], schedule[y]));
      db.push_back(distance(b.distance, schedule[x], schedule[y]));
      if ((da.back() > a.phi) != (db.back() > b.phi) || (da.back() <= a.phi) != (db.back() <= b.phi))
        return false;
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (order(da[i], da[j]) != order(db[i], db[j])) return false;
  }
  return true;
}

// The experiments whose runs share seeds: the sweeps, and each other experiment on its own.
std::string seed_family(const std::string& experiment) {
  return is_sweep(experiment) ? "sweeps" : experiment;
}

// Marks each RPB cell whose runs equal an earlier cell's in the same world and seed family (same
// seeds, same decisions): such a cell is not run again.
void mark_twins(std::vector<Cell>& cells) {
  for (std::size_t j = 0; j < cells.size(); ++j) {
    Cell& b = cells[j];
    if (b.config.algorithm != Algorithm::kRpb || b.random_schedule > 0 || !b.skipped.empty()) continue;
    for (std::size_t i = 0; i < j; ++i) {
      const Cell& a = cells[i];
      if (!a.runs_itself() || a.config.algorithm != Algorithm::kRpb || a.random_schedule > 0 ||
          a.runs != b.runs || a.world != b.world || seed_family(a.experiment) != seed_family(b.experiment))
        continue;
      RunConfig same = a.config;  // a's config with b's distance and threshold: all else must agree
      same.rpb.distance = b.config.rpb.distance;
      same.rpb.phi = b.config.rpb.phi;
      const bool rest_equal =
          same.rpb.robustness == b.config.rpb.robustness && same.sql == b.config.sql &&
          same.world.state == b.config.world.state && same.preferences == b.config.preferences &&
          same.world.random_layout == b.config.world.random_layout &&
          same.world.relocation.every_episodes == b.config.world.relocation.every_episodes &&
          same.quality == b.config.quality;
      if (rest_equal && same_decisions(a.config.rpb, b.config.rpb, b.config.preferences)) {
        b.same_as = a.experiment + "/" + a.condition;
        break;
      }
    }
  }
}

RunConfig base_config(const ExperimentPlan& plan, const Scale& scale, const std::string& world) {
  RunConfig base{.world = {.name = world, .backend = plan.backend},
                 .preferences = default_schedule(world),
                 .episodes_per_preference = scale.episodes,
                 .window = scale.window,
                 .eval_episodes = scale.eval_episodes};
  base.world.physics.ticks_per_action = plan.ticks_per_action;
  apply_preset(plan.preset, world, base);
  base.sql.gamma = default_gamma(world);
  base.offline.convergence = scale.convergence;
  base.offline.ols_max_iterations = scale.ols_iterations;
  base.offline.tlo_thresholds = scale.tlo_thresholds;
  return base;
}

// The cells of one experiment in one world.
std::vector<Cell> experiment_cells(const ExperimentPlan& plan, const std::string& experiment,
                                   const std::string& world, const SweepMean& sweeps) {
  const Scale scale = *scale_named(plan.scale);
  const RunConfig base = base_config(plan, scale, world);
  std::vector<Cell> cells;
  // A sweep's condition or a comparison's control under which RPB never hands over a policy is a
  // data point, run and labelled; an RPB or RFPB standing as a comparison's own is skipped.
  auto add = [&](std::string condition, RunConfig c, int runs, int random_schedule = 0,
                 bool control = false) {
    Cell cell{experiment, world, std::move(condition), std::move(c), runs, random_schedule};
    std::string why = degenerate(cell);
    if (is_sweep(experiment) || control) {
      cell.config.control = !why.empty();
      cell.never_hands_over = std::move(why);
    } else {
      cell.skipped = std::move(why);
    }
    cells.push_back(std::move(cell));
  };
  auto comparison = [&](RunConfig c, Algorithm a, bool moving) {
    c.algorithm = a;
    c.world.random_layout = true;  // "30 runs each with a different initial distribution of objects"
    if (moving) c.world.relocation = {.every_episodes = 100, .fraction = 0.25};
    return c;
  };
  if (experiment == "phi") {
    for (int k = 1; k <= kPhiSteps; ++k) {
      RunConfig c = base;
      c.rpb.phi = phi_step(k);
      c.quality = false;
      add(fmt::format("phi-{:.2f}", c.rpb.phi), c, scale.sweep_runs);
    }
  } else if (experiment == "robustness") {
    for (Robustness r : kMetrics) {
      RunConfig c = base;
      c.rpb.robustness = r;
      c.quality = false;
      add(std::string(robustness_name(r)), c, scale.sweep_runs);
    }
  } else if (experiment == "distance") {
    for (Distance d : kDistances) {
      for (double phi : phi_grid(d, base.preferences)) {
        RunConfig c = base;
        c.rpb.distance = d;
        c.rpb.phi = phi;
        c.quality = false;
        add(fmt::format("{}-phi-{:.4g}", distance_name(d), phi), c, scale.sweep_runs);
      }
    }
  } else if (experiment == "stationary" || experiment == "nonstationary") {
    const RpbChoice choice = comparison_rpb(plan, world, sweeps);
    for (Algorithm a : kComparisonAlgorithms) {
      RunConfig c = comparison(base, a, experiment == "nonstationary");
      if (a == Algorithm::kRpb) c.rpb = choice.rpb;
      add(std::string(algorithm_name(a)), c, scale.comparison_runs);
    }
    // The controls of bootstrapping (docs/RESULTS.md): SQ-L keeping its policy across changes, and
    // the comparison's RPB with phi the largest distance two preferences can have, above every
    // change of the schedule, so that it never hands over a policy.
    const bool moving = experiment == "nonstationary";
    add(std::string(algorithm_name(Algorithm::kSqlKeep)), comparison(base, Algorithm::kSqlKeep, moving),
        scale.comparison_runs);
    RunConfig never = comparison(base, Algorithm::kRpb, moving);
    never.rpb = choice.rpb;
    never.rpb.phi = max_distance(never.rpb.distance, static_cast<int>(never.preferences.front().size()));
    add("rpb-never", never, scale.comparison_runs, 0, true);
  } else if (experiment == "baselines") {
    // The paper's side claim: under uniformly sampled preferences, SQ-L re-initialised randomly at
    // each change and SQ-L that keeps the last policy do not differ significantly.
    for (Algorithm a : {Algorithm::kSql, Algorithm::kSqlKeep})
      add(std::string(algorithm_name(a)), comparison(base, a, false), scale.comparison_runs,
          static_cast<int>(base.preferences.size()));
  } else if (experiment == "init") {
    const RpbChoice choice = comparison_rpb(plan, world, sweeps);
    for (const char* setting : {"stationary", "nonstationary"})
      for (Algorithm a : {Algorithm::kRpb, Algorithm::kRfpb, Algorithm::kSql, Algorithm::kSqlKeep,
                          Algorithm::kOls, Algorithm::kTlo})
        for (const InitChoice& init : kInitChoices) {
          RunConfig c = comparison(base, a, std::string_view(setting) == "nonstationary");
          if (a == Algorithm::kRpb) c.rpb = choice.rpb;
          c.sql.init = init.init;
          add(fmt::format("{}-{}-{}", setting, algorithm_name(a), init.label), c, scale.comparison_runs);
        }
  }
  return cells;
}

}  // namespace

const std::vector<std::string>& experiment_names() {
  static const std::vector<std::string> names = {"phi",           "robustness", "distance", "stationary",
                                                 "nonstationary", "baselines",  "init"};
  return names;
}

std::vector<std::string> programme() {
  std::vector<std::string> all = experiment_names();
  all.erase(std::remove(all.begin(), all.end(), "init"), all.end());
  return all;
}

bool is_sweep(std::string_view e) { return e == "phi" || e == "robustness" || e == "distance"; }

std::optional<Scale> scale_named(std::string_view name) {
  if (name == "paper") return Scale{};
  if (name == "quick")
    return Scale{.name = "quick",
                 .sweep_runs = 2,
                 .comparison_runs = 2,
                 .episodes = 40,
                 .window = 10,
                 .eval_episodes = 3,
                 .convergence = {.min_episodes = 100, .block = 50, .eval_episodes = 3, .max_episodes = 300},
                 .ols_iterations = 8,
                 .tlo_thresholds = 3};
  return std::nullopt;
}

namespace plan_fields {

Json settings(const ExperimentPlan& p) {
  return {{"backend", backend_name(p.backend)},
          {"scale", p.scale},
          {"config", preset_name(p.preset)},
          {"seed", p.seed},
          {"ticks_per_action", p.ticks_per_action}};
}

void read_settings(const jf::Json& j, ExperimentPlan& p) {
  p.scale = name_field(j, "scale");
  p.seed = jf::unsigned_integer(j, "seed");
  p.ticks_per_action = static_cast<int>(jf::integer(j, "ticks_per_action", 1, kMaxTicksPerAction));
  const std::string backend = name_field(j, "backend"), preset = name_field(j, "config");
  if (!parse_backend(backend)) throw jf::FieldError(fmt::format("unknown backend '{}'", excerpt(backend)));
  if (!parse_preset(preset)) throw jf::FieldError(fmt::format("unknown configuration '{}'", excerpt(preset)));
  if (!scale_named(p.scale)) throw jf::FieldError(fmt::format("unknown scale '{}'", excerpt(p.scale)));
  p.backend = *parse_backend(backend);
  p.preset = *parse_preset(preset);
}

}  // namespace plan_fields

namespace {

Json plan_json(const ExperimentPlan& p) {
  Json j = {{"experiments", p.experiments}, {"worlds", p.worlds}};
  j.update(plan_fields::settings(p));
  if (!p.scenario.empty()) j["scenario"] = Json::parse(p.scenario);
  return j;
}

// A field's value as plan_difference quotes it: text as it is, a list joined by commas.
std::string field_text(const Json& value) {
  if (value.is_string()) return excerpt(value.get<std::string>());
  if (!value.is_array()) return value.dump();
  std::vector<std::string> items;
  for (const Json& item : value) items.push_back(item.is_string() ? item.get<std::string>() : item.dump());
  return excerpt(fmt::format("{}", fmt::join(items, ",")));
}

}  // namespace

std::string encode_plan(const ExperimentPlan& p) { return plan_json(p).dump(2) + "\n"; }

ExperimentPlan decode_plan(std::string_view text, std::string_view source) {
  try {
    const jf::Json j = jf::parse(text);
    ExperimentPlan p{.experiments = names_field(j, "experiments"), .worlds = names_field(j, "worlds")};
    plan_fields::read_settings(j, p);
    if (j.contains("scenario")) {
      const jf::Json& sc = j.at("scenario");
      if (!sc.is_object() || !sc.contains("path") || !sc.at("path").is_string() || !sc.contains("contents"))
        throw jf::FieldError("'scenario' must be an object with a path and contents");
      p.scenario = Json::parse(text).at("scenario").dump();  // in the file's key order, as written
    }
    for (const std::string& e : p.experiments)
      if (std::find(experiment_names().begin(), experiment_names().end(), e) == experiment_names().end())
        throw jf::FieldError(fmt::format("unknown experiment '{}'", excerpt(e)));
    for (const std::string& w : p.worlds)
      if (!find_world(w)) throw jf::FieldError(fmt::format("unknown world '{}'", excerpt(w)));
    return p;
  } catch (const jf::FieldError& e) {
    throw ExperimentFileError(fmt::format("{}: not a valid plan: {}", quote_path(source), e.what()));
  }
}

ExperimentPlan plan_settings(const ExperimentPlan& plan) {
  ExperimentPlan settings = plan;
  settings.experiments.clear();
  settings.worlds.clear();
  settings.scenario.clear();  // plan.json records it, unit records do not
  return settings;
}

std::string plan_difference(const ExperimentPlan& recorded, const ExperimentPlan& wanted) {
  const Json theirs = plan_json(recorded), ours = plan_json(wanted);
  for (const auto& [key, value] : ours.items())
    if (!theirs.contains(key) || theirs.at(key) != value)
      return fmt::format("{} {}, not {}", key, theirs.contains(key) ? field_text(theirs.at(key)) : "none",
                         field_text(value));
  for (const auto& [key, value] : theirs.items())
    if (!ours.contains(key)) return fmt::format("{} {}, not none", key, field_text(value));
  return {};
}

ExperimentPlan read_plan(const std::string& path) {
  try {
    return decode_plan(read_input_file(path, kMaxExperimentFileBytes, "plan file"), path);
  } catch (const ExperimentFileError&) {
    throw;
  } catch (const InputError& e) {
    throw ExperimentFileError(e.what());
  }
}

RpbChoice comparison_rpb(const ExperimentPlan& plan, const std::string& world, const SweepMean& sweeps) {
  RunConfig paper;
  apply_preset(Preset::kPaper, world, paper);
  if (plan.preset == Preset::kPaper) return {paper.rpb, "paper"};
  RpbChoice fallback{paper.rpb, "paper (sweeps not found)"};
  if (!sweeps) return fallback;
  RpbChoice best{.rpb = paper.rpb, .source = "this plan's sweeps"};
  ExperimentPlan sweep_plan = plan;
  sweep_plan.experiments = {"phi", "robustness", "distance"};
  sweep_plan.worlds = {world};
  const std::vector<Cell> sweep_cells = make_cells(sweep_plan, {});
  std::optional<double> best_metric;
  for (const Cell& c : sweep_cells) {
    if (c.experiment != "robustness") continue;
    if (c.config.rpb.robustness == Robustness::kRegret || !c.skipped.empty() || !c.never_hands_over.empty())
      continue;  // regret needs the optimum
    const auto score = sweeps(c, "sum_median");
    if (!score) return fallback;
    if (!best_metric || *score > *best_metric)
      best_metric = score, best.rpb.robustness = c.config.rpb.robustness;
  }
  std::optional<double> best_loss;
  for (const Cell& c : sweep_cells) {
    if (c.experiment != "distance" || !c.skipped.empty() || !c.never_hands_over.empty()) continue;
    const auto loss = sweeps(c, "mean_loss");
    if (!loss) return fallback;
    if (!best_loss || *loss < *best_loss) {
      best_loss = loss;
      best.rpb.distance = c.config.rpb.distance;
      best.rpb.phi = c.config.rpb.phi;
    }
  }
  return best;
}

std::vector<Cell> make_cells(const ExperimentPlan& plan, const SweepMean& sweeps) {
  std::vector<Cell> cells;
  for (const std::string& experiment : plan.experiments)
    for (const std::string& world : plan.worlds)
      for (Cell& c : experiment_cells(plan, experiment, world, sweeps)) cells.push_back(std::move(c));
  mark_twins(cells);
  return cells;
}

std::pair<std::string, std::string> Cell::source() const {
  if (same_as.empty()) return {experiment, condition};
  const auto slash = same_as.find('/');
  return {same_as.substr(0, slash), same_as.substr(slash + 1)};
}

std::uint64_t unit_seed(const ExperimentPlan& plan, const Cell& cell, int run) {
  const std::uint64_t h = fnv1a(seed_family(cell.experiment) + "/" + cell.world);
  return derive_seed(derive_seed(plan.seed, h), static_cast<std::uint64_t>(run));
}

RunConfig unit_config(const Cell& cell, std::uint64_t seed) {
  RunConfig c = cell.config;
  if (cell.random_schedule > 0)
    c.preferences = random_preferences(cell.random_schedule, static_cast<int>(c.preferences.front().size()),
                                       derive_seed(seed, kScheduleStream));
  return c;
}

std::string unit_path(const Cell& cell, int run) {
  return fmt::format("{}/{}/{}/run-{:03}.json", cell.experiment, cell.world, cell.condition, run);
}

}  // namespace rpb
