// The experiment engine (docs/experiments.md): what `rpb experiment` and `rpb merge` do, and
// `rpb.experiment` in Python, through one call each.
//
// A plan (rpb/learning/experiment.h) runs into a folder of unit files, one per run of a cell,
// written atomically as each run ends: a killed experiment resumes where it stopped, under a lock
// that keeps two from writing one folder; `shard` K/N runs a disjoint share of the units, and
// merge_experiments combines shard folders; once every unit is present the summaries
// (results.json, runs.csv, prefs.csv) are written beside them. The physical-drift comparison
// ("physical") is a plan of its own: every comparison algorithm on the force dynamics with
// drifting physics, written whole into its folder.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rpb/runs/scenario.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// What an experiment is asked for, as `rpb experiment`'s options give it (names unparsed).
struct ExperimentRequest {
  std::string name;                ///< An experiment of experiment_names(), "all" or "physical".
  std::string config = "paper";    ///< "paper" or "tuned".
  std::string world = "all";       ///< A world, or "all": the paper's tasks.
  std::string backend = "bullet";  ///< "bullet" or "grid".
  std::string scale = "paper";     ///< "paper" or "quick".
  int jobs = 0;                    ///< Threads; 0: all cores.
  std::uint64_t seed = 0;          ///< The base seed.
  std::string shard;               ///< "K/N", or empty: all units.
  std::string phase = "both";      ///< "sweeps", "comparisons" or "both".
  std::string sweeps;              ///< The folder of the sweeps that configure the tuned comparisons.
  std::string out;                 ///< The experiment folder.
  int ticks_per_action = PhysicsSettings{}.ticks_per_action;
  int runs = 0;               ///< physical: runs per algorithm and world (0: the scale's comparison runs).
  int episodes = 0;           ///< physical: episodes per preference (0: the scale's).
  std::string scenario;       ///< The scenario file the values came from (empty: none).
  std::string scenario_json;  ///< Its record, compact JSON (empty: none).
};

/// One line an experiment reports while it runs ("rpb experiment: 3/40 runs (...)").
using ExperimentProgress = std::function<void(const std::string& line)>;

/// The scenario keys an experiment takes: the rest (dynamics, physics, layouts, drift) its plan
/// fixes (docs/experiments.md, "Scenarios").
const std::vector<std::string>& experiment_scenario_keys();

/// Where request.scenario names a file: reads it (refusing keys outside
/// experiment_scenario_keys, "FILE:LINE: ..."), copies its values into `request` where the option
/// was not `given`, and sets request.scenario_json.
void apply_experiment_scenario(const OptionGiven& given, ExperimentRequest& request);

/// Runs the experiment `request` asks for into request.out (resuming what is there), reporting
/// progress lines to `progress`. A request naming a scenario must have been through
/// apply_experiment_scenario (which sets scenario_json); every number is checked against the
/// command line's ranges before anything is written. Returns the line that says what it wrote. Throws
/// std::invalid_argument for a bad request and std::runtime_error for a folder it may not use,
/// each one line; what a killed or failed run leaves is resumed by the next.
std::string run_experiment(const ExperimentRequest& request, const ExperimentProgress& progress = {});

/// Combines the shard folders `sources` (and what `out` already holds) into `out`, built beside it
/// and swapped in whole. Returns the line that says what it wrote. Throws one line naming the
/// first folder or unit that does not agree.
std::string merge_experiments(const std::string& out, const std::vector<std::string>& sources);

}  // namespace rpb
