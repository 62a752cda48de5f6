#include "rpb/runs/limits.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "rpb/worlds/input.h"

namespace rpb {

bool in_range(const RealRange& range, double value) {
  return std::isfinite(value) && value <= range.high && value >= range.low &&
         (range.closed_low || value != range.low);
}

std::string range_message(const RealRange& range, std::string_view written) {
  return fmt::format("must be a number in {}{}, {}], got '{}'", range.closed_low ? "[" : "(", range.low,
                     range.high, excerpt(written));
}

std::string count_message(std::uint64_t min, std::uint64_t max, std::string_view written) {
  return fmt::format("must be a whole number from {} to {}, got '{}'", min, max, excerpt(written));
}

void check_real(std::string_view option, double value, const RealRange& range) {
  if (!in_range(range, value))
    throw std::invalid_argument(
        fmt::format("{}: {}", option, range_message(range, fmt::format("{}", value))));
}

void check_count(std::string_view option, long long value, std::uint64_t min, std::uint64_t max) {
  if (value < 0 || static_cast<std::uint64_t>(value) < min || static_cast<std::uint64_t>(value) > max)
    throw std::invalid_argument(
        fmt::format("{}: {}", option, count_message(min, max, fmt::format("{}", value))));
}

}  // namespace rpb
