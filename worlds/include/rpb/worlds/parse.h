// Strict parsing of numbers in text inputs (maps, preference files, command-line lists): the
// whole text must be the number, so that "0.5x" or "" is an error rather than 0.5 or 0.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace rpb {

/// The number `text` spells, or nullopt when it is not exactly one number (NaN and infinities
/// are returned as such; callers that need finite values check).
inline std::optional<double> parse_number(std::string_view text) {
  if (text.empty()) return std::nullopt;
  const std::string s(text);
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != s.size()) return std::nullopt;
  return v;
}

}  // namespace rpb
