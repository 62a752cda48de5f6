// Fuzzes the command line's number options through CLI11 with rpb's validators: a value is
// refused with a CLI11 ParseError of one line, or it is stored in range, and the stored value
// written back ("{}") parses to the same value. The first byte chooses the option.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "cli_options.h"
#include "fuzz_check.h"

namespace {

using namespace rpb;

template <class T>
void check_option(const std::string& value, const CLI::Validator& validator, double low, double high) {
  T stored{};
  CLI::App app;
  app.add_option("--x", stored)->check(validator);
  try {
    app.parse(std::vector<std::string>{"--x=" + value});
  } catch (const CLI::ParseError& e) {
    fuzz::check_one_line(e.what());
    return;
  }
  fuzz::check(static_cast<double>(stored) >= low && static_cast<double>(stored) <= high,
              "a stored value is out of range");
  T again{};
  CLI::App twin;
  twin.add_option("--x", again)->check(validator);
  twin.parse(std::vector<std::string>{"--x=" + fmt::format("{}", stored)});
  fuzz::check(again == stored, "a stored value does not read back equal");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 256) return 0;
  const std::string value(reinterpret_cast<const char*>(data + 1), size - 1);
  switch (data[0] % 9) {
    case 0:
      check_option<std::uint64_t>(value, app::kCount, 0, 1.8446744073709552e19);
      break;
    case 1:
      check_option<int>(value, app::kPositiveCount, 1, 2147483647);
      break;
    case 2:
      check_option<int>(value, app::count_in(1, kMaxRuns), 1, kMaxRuns);
      break;
    case 3:
      check_option<std::int64_t>(value, app::count_in(0, kMaxSimulateEpisodes), 0, kMaxSimulateEpisodes);
      break;
    case 4:
      check_option<double>(value, app::kPositiveReal, 0x1p-1074, 1.7976931348623157e308);
      break;
    case 5:
      check_option<double>(value, app::kFraction, 0x1p-1074, 1);
      break;
    case 6:
      check_option<double>(value, app::kUnitInterval, 0, 1);
      break;
    case 7:
      check_option<double>(value, app::real_in(0, kMaxBenchSeconds, false), 0x1p-1074, kMaxBenchSeconds);
      break;
    default:
      check_option<int>(value, app::count_in(2, kMaxRfpbRegions), 2, kMaxRfpbRegions);
      break;
  }
  return 0;
}
