#include "rpb/learning/learner_interface.h"

#include <limits>
#include <stdexcept>

namespace rpb {

void check_regret_oracle(Robustness kind, const RpbConfig& rpb) {
  if (kind == Robustness::kRegret && !rpb.optimal_return)
    throw std::invalid_argument("the regret metric needs the optimal policy's return (exact planning)");
}

double policy_robustness(Robustness kind, std::span<const double> recent, const Vector& w,
                         const WorldSpec& spec, const RpbConfig& rpb, const Layout* layout) {
  if (recent.empty()) return -std::numeric_limits<double>::infinity();
  RobustnessInputs inputs{.return_min = w.dot(spec.return_min), .return_max = w.dot(spec.return_max)};
  if (kind == Robustness::kRegret && rpb.optimal_return && layout)
    inputs.optimal_return = rpb.optimal_return(w, *layout);
  return robustness(kind, recent, inputs);
}

}  // namespace rpb
