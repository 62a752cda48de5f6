#include "json_fields.h"

#include <fmt/format.h>

#include <cmath>

namespace rpb::json_fields {
namespace {

[[noreturn]] void fail(std::string_view key, std::string_view what) {
  throw FieldError(fmt::format("'{}' {}", key, what));
}

double finite(const Json& v, std::string_view key) {
  if (!v.is_number()) fail(key, "must hold numbers");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(key, "must hold finite numbers");
  return d;
}

const Json& array(const Json& object, std::string_view key, std::size_t max_count) {
  const Json& v = field(object, key);
  if (!v.is_array()) fail(key, "must be a list");
  if (v.size() > max_count) fail(key, fmt::format("has more than {} entries", max_count));
  return v;
}

}  // namespace

Json parse(std::string_view text) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    throw FieldError(fmt::format("not valid JSON (at byte {})", e.byte));
  } catch (const Json::exception&) {  // a number beyond the range of doubles
    throw FieldError("not valid JSON (a number out of range)");
  }
}

const Json& field(const Json& object, std::string_view key) {
  if (!object.is_object()) throw FieldError("not a JSON object");
  const auto it = object.find(key);
  if (it == object.end()) fail(key, "is missing");
  return *it;
}

std::int64_t integer(const Json& object, std::string_view key, std::int64_t min, std::int64_t max) {
  const Json& v = field(object, key);
  if (!v.is_number_integer()) fail(key, "must be a whole number");
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(max))
    fail(key, fmt::format("must be {} to {}", min, max));
  const std::int64_t i = v.get<std::int64_t>();
  if (i < min || i > max) fail(key, fmt::format("must be {} to {}", min, max));
  return i;
}

std::uint64_t unsigned_integer(const Json& object, std::string_view key) {
  const Json& v = field(object, key);
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  if (v.is_number_integer() && v.get<std::int64_t>() >= 0)
    return static_cast<std::uint64_t>(v.get<std::int64_t>());
  fail(key, "must be a whole number >= 0");
}

double number(const Json& object, std::string_view key) { return finite(field(object, key), key); }

std::string text(const Json& object, std::string_view key, std::size_t max_bytes) {
  const Json& v = field(object, key);
  if (!v.is_string()) fail(key, "must be a string");
  const auto& s = v.get_ref<const std::string&>();
  if (s.size() > max_bytes) fail(key, fmt::format("is longer than {} bytes", max_bytes));
  return s;
}

std::vector<double> numbers(const Json& object, std::string_view key, std::size_t max_count) {
  std::vector<double> out;
  for (const Json& v : array(object, key, max_count)) out.push_back(finite(v, key));
  return out;
}

std::vector<std::string> texts(const Json& object, std::string_view key, std::size_t max_count,
                               std::size_t max_bytes) {
  std::vector<std::string> out;
  for (const Json& v : array(object, key, max_count)) {
    if (!v.is_string()) fail(key, "must hold strings");
    if (v.get_ref<const std::string&>().size() > max_bytes)
      fail(key, fmt::format("holds a string longer than {} bytes", max_bytes));
    out.push_back(v.get<std::string>());
  }
  return out;
}

std::string name(const Json& object, std::string_view key, std::size_t max_bytes) {
  std::string s = text(object, key, max_bytes);
  if (s.empty()) throw FieldError(fmt::format("'{}' must not be empty", key));
  return s;
}

std::vector<std::string> names(const Json& object, std::string_view key, std::size_t max_count,
                               std::size_t max_bytes) {
  std::vector<std::string> list = texts(object, key, max_count, max_bytes);
  if (list.empty()) throw FieldError(fmt::format("'{}' must not be empty", key));
  for (const std::string& s : list)
    if (s.empty()) throw FieldError(fmt::format("'{}' holds an empty name", key));
  return list;
}

}  // namespace rpb::json_fields
