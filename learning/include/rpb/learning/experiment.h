// The design of `rpb experiment` (docs/experiments.md): the paper's five experiments, the SQ-L
// baselines claim, and the sensitivity to initial values, as cells of runs.
//
// A plan names experiments, worlds, a backend, a scale, a configuration (Preset) and a base seed.
// It expands into cells (an experiment's condition in a world, R runs each); a unit is one run of
// one cell. Run r of every condition of an experiment in a world has the same seed (unit_seed),
// and the three sweeps (phi, robustness, distance) share theirs, so conditions are paired: they
// meet the same layouts and starts. A sweep's condition under which RPB would never hand over a
// policy is run and labelled (Cell::never_hands_over), a data point; so are the comparisons'
// controls, SQ-L keeping its policy and RPB with phi above every change. An RPB or RFPB that
// would stand as a comparison's own and never bootstrap is kept in the design but skipped, with
// the reason; a condition that gives exactly the runs of an
// earlier one of the plan (the same RPB decisions on the same seeds) is not run again
// (Cell::same_as).
// Under Preset::kPaper the comparisons use the paper's RPB settings; under kTuned they use the
// best of this plan's own sweeps: phi and distance chosen jointly from the distance experiment
// (each distance swept over phi values on its own scale) by the lowest mean loss, the metric from
// the robustness experiment by the highest sum of medians (regret aside).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rpb/learning/configuration.h"
#include "rpb/learning/protocol.h"
#include "rpb/worlds/input.h"

namespace rpb {

/// Every experiment, in the order `all` runs them (sweeps first; `init` is not part of `all`).
const std::vector<std::string>& experiment_names();

/// The experiments `all` runs: the paper's five and the SQ-L baselines.
std::vector<std::string> programme();

/// Whether an experiment is one of the sweeps that configure the tuned comparisons.
bool is_sweep(std::string_view experiment);

/// The sizes of a scale: `paper` (the paper's runs and episodes) or `quick` (a smoke test).
struct Scale {
  std::string name = "paper";
  int sweep_runs = 15;
  int comparison_runs = 30;
  int episodes = 800;
  int window = 50;
  int eval_episodes = 10;
  ConvergenceConfig convergence;
  int ols_iterations = 30;
  int tlo_thresholds = 6;
};

/// The scale called `name`, or nullopt.
std::optional<Scale> scale_named(std::string_view name);

/// The design an experiment folder holds (its plan.json).
struct ExperimentPlan {
  std::vector<std::string> experiments;
  std::vector<std::string> worlds;
  Backend backend = Backend::kBullet;
  std::string scale = "paper";
  Preset preset = Preset::kPaper;
  std::uint64_t seed = 0;
  int ticks_per_action = PhysicsSettings{}.ticks_per_action;
  /// The scenario the plan was read from, as compact JSON {"path": ..., "contents": ...}; empty:
  /// none. plan.json records it; unit records do not (it sets nothing beyond the fields above).
  std::string scenario;
  bool operator==(const ExperimentPlan&) const = default;
};

/// An experiment file (plan or unit) that cannot be read: one line naming the file and the field.
class ExperimentFileError : public InputError {
 public:
  using InputError::InputError;
};

/// The most bytes an experiment file (plan or unit) may hold.
inline constexpr std::size_t kMaxExperimentFileBytes = std::size_t{1} << 20;

/// The most bytes of a name in an experiment file (an experiment, world, condition, algorithm).
inline constexpr std::size_t kMaxExperimentNameBytes = 64;

/// The JSON text of a plan.
std::string encode_plan(const ExperimentPlan& plan);

/// Parses a plan's JSON text; `source` names it in errors. Throws ExperimentFileError.
ExperimentPlan decode_plan(std::string_view text, std::string_view source);

/// Reads a plan file (bounded). Throws ExperimentFileError.
ExperimentPlan read_plan(const std::string& path);

/// The settings of a plan that shape each of its units: the plan without its experiments,
/// worlds and scenario. Every unit record holds them (UnitRecord::plan), so that a unit is never taken for
/// one of another plan.
ExperimentPlan plan_settings(const ExperimentPlan& plan);

/// The first field of plan.json in which `recorded` differs from `wanted`, as "seed 7, not 3"
/// (the recorded value first), or empty when they are equal.
std::string plan_difference(const ExperimentPlan& recorded, const ExperimentPlan& wanted);

/// One condition of an experiment in a world.
struct Cell {
  std::string experiment, world, condition;
  RunConfig config;
  int runs = 0;
  int random_schedule = 0;  ///< > 0: each run draws this many preferences uniformly from its seed.
  std::string skipped;      ///< Why the condition is not run (it would never bootstrap), or empty.
  /// Why this RPB condition never hands over a policy on its schedule, where it runs as a labelled
  /// data point (a sweep's condition or a comparison's control), or empty.
  std::string never_hands_over;
  /// The earlier cell of the plan, in the same world and seed family, whose runs this one's equal
  /// exactly (RPB settings that make the same decisions on the schedule), as "EXPERIMENT/CONDITION",
  /// or empty. Such a cell is not run; its records are its twin's.
  std::string same_as;
  bool runs_itself() const { return skipped.empty() && same_as.empty(); }
  /// The experiment and condition whose unit files hold this cell's runs (its twin's, or its own).
  std::pair<std::string, std::string> source() const;
};

/// The mean over a sweep cell's runs of a unit measure ("mean_loss" or "sum_median"), or nullopt
/// when some run is missing; how the tuned comparisons read the sweeps.
using SweepMean = std::function<std::optional<double>(const Cell& cell, const std::string& measure)>;

/// The RPB settings a comparison uses, and where they came from.
struct RpbChoice {
  RpbConfig rpb;
  std::string source;
};

/// The RPB settings of the comparisons in `world`: the paper's (Preset::kPaper, or sweeps
/// missing) or the best of the sweeps.
RpbChoice comparison_rpb(const ExperimentPlan& plan, const std::string& world, const SweepMean& sweeps);

/// The cells of a plan, in the design's order; `sweeps` is only read for tuned comparisons.
std::vector<Cell> make_cells(const ExperimentPlan& plan, const SweepMean& sweeps);

/// The seed of run `run` of `cell`: the same for every condition of the cell's experiment (of any
/// of the three sweeps) and world.
std::uint64_t unit_seed(const ExperimentPlan& plan, const Cell& cell, int run);

/// The run config of one unit (a cell's config with its own schedule where it draws one).
RunConfig unit_config(const Cell& cell, std::uint64_t seed);

/// A unit's file, relative to the experiment folder: EXPERIMENT/WORLD/CONDITION/run-NNN.json.
std::string unit_path(const Cell& cell, int run);

}  // namespace rpb
