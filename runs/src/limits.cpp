#include "rpb/runs/limits.h"

#include <fmt/format.h>

#include <cmath>

#include "rpb/worlds/input.h"

namespace rpb {

std::string range_problem(const RealRange& range, double value, std::string_view written) {
  if (std::isfinite(value) && value <= range.high && value >= range.low &&
      (range.closed_low || value != range.low))
    return {};
  return fmt::format("must be a number in {}{}, {}], got '{}'", range.closed_low ? "[" : "(", range.low,
                     range.high, written.empty() ? fmt::format("{}", value) : excerpt(written));
}

std::string count_problem(std::uint64_t min, std::uint64_t max, long long value, std::string_view written) {
  if (value >= 0 && static_cast<std::uint64_t>(value) >= min && static_cast<std::uint64_t>(value) <= max)
    return {};
  return fmt::format("must be a whole number from {} to {}, got '{}'", min, max,
                     written.empty() ? fmt::format("{}", value) : excerpt(written));
}

}  // namespace rpb
