// Robust Fuzzy Policy Bootstrapping (RFPB), the authors' 2018 algorithm, reconstructed from the
// paper's description (its full definition is not public; docs/algorithms.md states the
// reconstruction and why).
//
// The preference space is covered by fixed fuzzy regions instead of regions cut by a threshold
// phi: with two objectives, `regions` triangular membership functions over the first weight,
// centred at 0, 1/(K-1), ..., 1 and each reaching zero at its neighbours' centres, so that the
// memberships of any preference sum to 1. (With more objectives the centres form the simplex
// lattice of resolution K-1 and memberships are hat functions of the L1 distance, normalised.)
// On every preference change w_{t-1} -> w_t:
// - the current policy is offered to the region in which w_{t-1} has the highest membership; it
//   is stored there if the region is empty or if it is more robust than the region's policy;
// - the next policy is the fuzzy blend of the stored policies, each weighted by the membership of
//   w_t in its region: Q = sum_k mu_k(w_t) Q_k / sum_k mu_k(w_t) over the regions that hold a
//   policy and in which w_t has membership; when none does, learning continues from the current
//   policy.
// There is no threshold to tune.
#pragma once

#include <memory>

#include "rpb/learning/learner.h"

namespace rpb {

/// The centres of RFPB's fuzzy regions on the simplex of `objectives` objectives.
std::vector<Vector> fuzzy_centres(int objectives, int regions);

/// The membership of preference `w` in each region (non-negative, summing to 1).
std::vector<double> fuzzy_memberships(const Vector& w, const std::vector<Vector>& centres, int regions);

/// RFPB.
std::unique_ptr<Learner> make_rfpb_learner(const WorldSpec& spec, const LearnerConfig& config);

}  // namespace rpb
