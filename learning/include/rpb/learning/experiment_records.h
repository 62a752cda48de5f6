// What an experiment writes (docs/experiments.md): one record per unit, and the summaries of a
// whole plan computed from the records alone, so that merged shards give the same bytes as one
// process.
//
// A unit record holds everything the figures and statistics need, per preference: the online
// scoring (Gamma_c, Gamma_l, the loss after each change, the median return) and the greedy
// scoring (the evaluation at the start and end of each block, the greedy loss), whether each
// change bootstrapped, and, for algorithms that learn a coverage set, its quality.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rpb/learning/experiment.h"

namespace rpb {

/// One unit's result.
struct UnitRecord {
  std::string experiment, world, condition;
  int run = 0;
  std::uint64_t seed = 0;
  ExperimentPlan plan;                           ///< The settings of the plan it ran under (plan_settings).
  std::string algorithm;                         ///< Algorithm name.
  std::string init;                              ///< Initial values (initial_values_name).
  std::string state;                             ///< State encoding name.
  double rpb_phi = 0;                            ///< RPB's threshold (RPB only).
  std::string rpb_distance;                      ///< RPB's distance (RPB only; empty otherwise).
  std::string rpb_robustness;                    ///< RPB's robustness metric (RPB only).
  std::vector<std::vector<double>> preferences;  ///< The schedule the run followed.
  std::vector<double> gamma_c, gamma_l, loss, median;
  std::vector<double> greedy_start, greedy_end, greedy_loss;
  std::vector<int> bootstrapped;  ///< Per change: 1 where the learner bootstrapped.
  std::optional<Quality> quality;

  double mean_loss() const;         ///< Mean of `loss` (0 without changes).
  double sum_median() const;        ///< Sum of `median` (the paper's design-experiment criterion).
  double mean_gamma_c() const;      ///< Mean of `gamma_c`.
  double mean_greedy_end() const;   ///< Mean of `greedy_end`.
  double mean_greedy_loss() const;  ///< Mean of `greedy_loss`.
  int bootstraps() const;           ///< Changes that bootstrapped.
  bool operator==(const UnitRecord&) const = default;
};

/// The record of run `run` of `cell` of `plan`, run with `config` (unit_config), that produced `result`.
UnitRecord unit_record(const ExperimentPlan& plan, const Cell& cell, int run, const RunConfig& config,
                       const RunResult& result);

/// Why `record`, found at `path` (relative to its experiment folder), cannot be a unit of `plan`:
/// it belongs at another path, as "the record of another unit (run 2 of phi/dst/phi-0.10)", or a
/// plan setting or its seed (which follows from the plan, its experiment, world and run)
/// differs, as "a run of another plan (backend grid, not bullet)"; empty when neither.
std::string plan_mismatch(const UnitRecord& record, const ExperimentPlan& plan, std::string_view path);

/// Why `record` is not the record of run `run` of `cell` under `plan` (a twin cell's records being
/// its twin's, in its twin's file): plan_mismatch at that file's path, then a difference of
/// algorithm, initial values, state encoding, RPB settings or schedule, as "a run of another plan
/// (algorithm sql, not rpb)"; empty when it is.
std::string unit_mismatch(const UnitRecord& record, const ExperimentPlan& plan, const Cell& cell, int run);

/// The JSON text of a record (one line).
std::string encode_unit(const UnitRecord& record);

/// Parses a record's JSON text; `source` names it in errors. Throws ExperimentFileError.
UnitRecord decode_unit(std::string_view text, std::string_view source);

/// Reads a unit file (bounded); nullopt when there is no such file. Throws ExperimentFileError.
std::optional<UnitRecord> read_unit(const std::string& path);

/// The summaries of a finished plan.
struct Aggregates {
  std::string results_json;  ///< Per cell: means and sds of the run measures, bootstraps, RPB settings.
  std::string runs_csv;      ///< One row per run.
  std::string prefs_csv;     ///< One row per run and preference.
};

/// The summaries of `cells`, `records[c][r]` being run r of cell c (skipped cells have none).
Aggregates aggregate(const ExperimentPlan& plan, const std::vector<Cell>& cells,
                     const std::vector<std::vector<UnitRecord>>& records);

}  // namespace rpb
