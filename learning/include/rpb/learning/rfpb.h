// Robust Fuzzy Policy Bootstrapping (RFPB), the authors' 2018 algorithm (Abdelfattah, Kasmarik
// and Hu, Frontiers in Neurorobotics 12:65), reconstructed from the RPB paper's description; its
// own method section was not available to us (docs/algorithms.md states what is reconstructed).
//
// The preference space is covered by fixed fuzzy regions instead of regions cut by a threshold
// phi: with two objectives, `regions` triangular membership functions over the first weight,
// centred at 0, 1/(K-1), ..., 1 and each reaching zero at its neighbours' centres, so that the
// memberships of any preference sum to 1. (With more objectives the centres form the simplex
// lattice of resolution K-1 and memberships are hat functions of the L1 distance, normalised.)
// A preference belongs to the regions in which its membership is at least `membership` (0.5: the
// region whose centre is nearest). On a preference change w_{t-1} -> w_t:
// - if w_t belongs to a region that w_{t-1} belongs to, the change is not significant and
//   learning continues from the current policy;
// - otherwise the current policy is offered to the region in which w_{t-1} has the highest
//   membership (stored there if the region is empty or the policy is more robust), and the next
//   policy is the fuzzy blend of the stored policies' per-objective values, each weighted by the
//   membership of w_t in its region, re-scalarised for w_t: Qv = sum_k mu_k(w_t) Qv_k / sum_k
//   mu_k(w_t), Q = w_t . Qv, over the regions that hold a policy and in which w_t has
//   membership; when none does, learning continues from the current policy.
// The segmentation is fixed and soft: there is no phi to tune.
#pragma once

#include <memory>

#include "rpb/learning/learner_interface.h"

namespace rpb {

/// The centres of RFPB's fuzzy regions on the simplex of `objectives` objectives.
std::vector<Vector> fuzzy_centres(int objectives, int regions);

/// The membership of preference `w` in each region (non-negative, summing to 1).
std::vector<double> fuzzy_memberships(const Vector& w, const std::vector<Vector>& centres, int regions);

/// Whether the change `from` -> `to` is significant for RFPB: `to` belongs to no region that
/// `from` belongs to.
bool rfpb_significant(const RfpbConfig& config, const Vector& from, const Vector& to);

/// The region a policy learned under `w` is offered to: the one where `w` has the highest membership.
int rfpb_home_region(const Vector& w, const std::vector<Vector>& centres, int regions);

/// The most changes of `schedule` at which RFPB can hand over another policy than the current
/// one (a blend holding a stored policy of another region, or an older one), over both outcomes
/// of every robustness comparison.
int rfpb_handovers(const RfpbConfig& config, const std::vector<Vector>& schedule);

/// RFPB; `init_seed` seeds its random initial values.
std::unique_ptr<Learner> make_rfpb_learner(const WorldSpec& spec, const LearnerConfig& config,
                                           std::uint64_t init_seed);

}  // namespace rpb
