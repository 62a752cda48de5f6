// Robustness metrics of a policy, the second design option of RPB (paper, Table of robustness
// metrics), computed over the scalarized returns of the policy's last episodes and each defined
// so that a larger value means more robust, also when returns are negative.
//
// Returns are first shifted by the scalarized lower bound of the world's returns,
// x_i = G_i - w . return_min >= 0, so that a higher mean is always better and the ratios below
// keep their sign (the paper's mu / sigma would otherwise rank a stable bad policy above a
// stable good one when returns are negative, as SAR's always are). With mu and sigma the mean
// and population standard deviation of x, and eps = kRobustnessEpsilon:
// - stability: mu / (sigma + eps)                    (the paper's mu / sigma)
// - iod:       -sigma^2 / (mu + eps)                 (index of dispersion, negated)
// - cv:        -sigma / (mu + eps)                   (coefficient of variation, negated)
// - entropy:   -H, H the natural-log entropy of the histogram of x over kEntropyBins equal bins
//              spanning the world's scalarized return range (negated: predictable is robust)
// - regret:    mu_pi - mu_opt, the negated regret against the optimal policy's mean return
//              (needs the optimum from exact planning; see RobustnessInputs::optimal_return).
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace rpb {

/// The robustness metrics RPB can use.
enum class Robustness { kStability, kIod, kCv, kEntropy, kRegret };

inline constexpr double kRobustnessEpsilon = 1e-9;
inline constexpr int kEntropyBins = 50;

/// What a robustness metric needs besides the returns.
struct RobustnessInputs {
  double return_min = 0.0;               ///< Scalarized lower bound of an episode's return.
  double return_max = 0.0;               ///< Scalarized upper bound of an episode's return.
  std::optional<double> optimal_return;  ///< Mean return of the optimal policy (regret only).
};

/// The robustness of a policy whose episodes returned `returns` (at least one).
/// Throws std::invalid_argument for regret without an optimal return.
double robustness(Robustness kind, std::span<const double> returns, const RobustnessInputs& inputs);

/// Parses "stability", "iod", "cv", "entropy" or "regret".
std::optional<Robustness> parse_robustness(std::string_view name);

/// The name of a robustness metric.
std::string_view robustness_name(Robustness kind);

}  // namespace rpb
