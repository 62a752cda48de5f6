#include "rpb/learning/robustness.h"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace rpb {

double robustness(Robustness kind, std::span<const double> returns, const RobustnessInputs& in) {
  assert(!returns.empty());
  const double n = static_cast<double>(returns.size());
  double mean = 0;
  for (double g : returns) mean += g - in.return_min;
  mean /= n;
  double variance = 0;
  for (double g : returns) variance += (g - in.return_min - mean) * (g - in.return_min - mean);
  variance /= n;
  const double sigma = std::sqrt(variance);
  switch (kind) {
    case Robustness::kStability:
      return mean / (sigma + kRobustnessEpsilon);
    case Robustness::kIod:
      return -variance / (mean + kRobustnessEpsilon);
    case Robustness::kCv:
      return -sigma / (mean + kRobustnessEpsilon);
    case Robustness::kEntropy: {
      const double width = (in.return_max - in.return_min) / kEntropyBins;
      std::vector<int> counts(kEntropyBins, 0);
      for (double g : returns) {
        int bin = width > 0 ? static_cast<int>(std::floor((g - in.return_min) / width)) : 0;
        bin = bin < 0 ? 0 : (bin >= kEntropyBins ? kEntropyBins - 1 : bin);
        ++counts[static_cast<std::size_t>(bin)];
      }
      double entropy = 0;
      for (int c : counts)
        if (c > 0) entropy -= (c / n) * std::log(c / n);
      return -entropy;
    }
    case Robustness::kRegret:
      if (!in.optimal_return)
        throw std::invalid_argument("the regret metric needs the optimal policy's return");
      return (mean + in.return_min) - *in.optimal_return;
  }
  return 0.0;
}

std::optional<Robustness> parse_robustness(std::string_view name) {
  if (name == "stability") return Robustness::kStability;
  if (name == "iod") return Robustness::kIod;
  if (name == "cv") return Robustness::kCv;
  if (name == "entropy") return Robustness::kEntropy;
  if (name == "regret") return Robustness::kRegret;
  return std::nullopt;
}

std::string_view robustness_name(Robustness kind) {
  switch (kind) {
    case Robustness::kStability:
      return "stability";
    case Robustness::kIod:
      return "iod";
    case Robustness::kCv:
      return "cv";
    case Robustness::kEntropy:
      return "entropy";
    case Robustness::kRegret:
      return "regret";
  }
  return "?";
}

}  // namespace rpb
