// The algorithms of the paper's protocol behind one interface: SQ-L that re-initialises at each
// preference change (`sql`), SQ-L that keeps its last policy (`sql-keep`), Robust Policy
// Bootstrapping (`rpb`, paper Algorithm 2), and the comparison algorithms `ols`, `tlo` and
// `rfpb` (offline.h, rfpb.h), built by make_learner; the interface they share and the settings
// they take are learner_interface.h's.
//
// The protocol tells a Learner when a preference begins, passing the scalarized returns of the
// previous preference's last episodes (the window), and asks it for learning episodes; at the end
// it asks for the coverage set. Between learning episodes the protocol may ask for the current
// policy's greedy action (`act`) to evaluate it without learning. RPB on a change of preference
// w_{t-1} -> w_t:
//   if d(w_t, w_{t-1}) > phi:
//     p* = the stored policy nearest w_{t-1} among those with d(w*, w_{t-1}) <= phi
//     no p*: store <Q, w_{t-1}, beta>;  beta(current) > beta(p*): replace p* with it
//     continue from the stored policy nearest w_t
//   else continue from the current policy.
// At the end of a run the same store-or-replace step is applied for the last preference, so that
// the saved set covers every region visited.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rpb/learning/coverage_set.h"
#include "rpb/learning/distance.h"
#include "rpb/learning/learner_interface.h"

namespace rpb {

/// The algorithms a run can use.
enum class Algorithm { kRpb, kSql, kSqlKeep, kOls, kTlo, kRfpb };

/// Parses "rpb", "sql", "sql-keep", "ols", "tlo" or "rfpb".
std::optional<Algorithm> parse_algorithm(std::string_view name);

/// The name of an algorithm.
std::string_view algorithm_name(Algorithm algorithm);

/// Why an RPB config is invalid for `objectives` objectives, or empty. (The regret metric's
/// optimum is checked where a learner is built: the protocol supplies it.)
std::string rpb_config_problem(const RpbConfig& config, int objectives);

/// Builds a learner for a world; `init_seed` seeds the stream that random initial values are
/// drawn from. Throws std::invalid_argument for an invalid config.
std::unique_ptr<Learner> make_learner(Algorithm algorithm, const WorldSpec& spec, const LearnerConfig& config,
                                      std::uint64_t init_seed = 0);

/// The most changes of `schedule` at which `algorithm` can bootstrap, that is hand over another
/// policy than the current one: RPB at a change of distance above phi whose nearest stored policy
/// is not the one just stored (at the first such change it always is), RFPB at a change out of
/// the previous preference's regions whose blend holds another region's (or an older) policy;
/// over both outcomes of every robustness comparison, which the schedule alone does not decide.
/// -1 for the algorithms that never bootstrap (SQ-L, and OLS and TLO, which select instead).
int bootstrapping_changes(Algorithm algorithm, const LearnerConfig& config,
                          const std::vector<Vector>& schedule);

/// The store-or-replace step of RPB (Algorithm 2, lines 3-8) on a coverage set: `candidate` is
/// the policy of the region just left. Returns the index it was stored at, or -1 if not stored.
int store_or_replace(CoverageSet& set, SteppingStone candidate, Distance distance, double phi);

}  // namespace rpb
