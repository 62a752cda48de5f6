// Strict reading of the JSON that rpb's files hold (coverage-set headers, experiment files):
// every field checked for presence, kind, range and finiteness before it is used, so that no
// library exception or silent conversion (a float read as an int, a negative number as unsigned)
// escapes. Failures are FieldError with a short message naming the field; callers add the file.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rpb::json_fields {

using Json = nlohmann::json;

/// A field that is missing, of the wrong kind or out of range; what() names it.
class FieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses JSON text; FieldError "not valid JSON (at byte N)" without quoting the text.
Json parse(std::string_view text);

/// The object's field `key`; FieldError when `object` is not an object or has no such field.
const Json& field(const Json& object, std::string_view key);

/// An integer field in [min, max].
std::int64_t integer(const Json& object, std::string_view key, std::int64_t min, std::int64_t max);

/// A non-negative integer field of 64 bits (seeds).
std::uint64_t unsigned_integer(const Json& object, std::string_view key);

/// A finite number field.
double number(const Json& object, std::string_view key);

/// A string field of at most `max_bytes` bytes.
std::string text(const Json& object, std::string_view key, std::size_t max_bytes);

/// An array of at most `max_count` finite numbers.
std::vector<double> numbers(const Json& object, std::string_view key, std::size_t max_count);

/// An array of at most `max_count` strings of at most `max_bytes` bytes each.
std::vector<std::string> texts(const Json& object, std::string_view key, std::size_t max_count,
                               std::size_t max_bytes);

/// A non-empty string field of at most `max_bytes` bytes.
std::string name(const Json& object, std::string_view key, std::size_t max_bytes);

/// A non-empty array of at most `max_count` non-empty strings of at most `max_bytes` bytes each.
std::vector<std::string> names(const Json& object, std::string_view key, std::size_t max_count,
                               std::size_t max_bytes);

}  // namespace rpb::json_fields
