// Fuzzes preference files and --pref values: refused with a PreferenceError of one line, or
// preferences on the simplex that format_preferences writes out and the parsers read back equal.
// The first byte chooses the number of objectives (1 to kMaxObjectives).
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "rpb/learning/preferences.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rpb;
  if (size < 1 || size > kMaxPreferenceFileBytes) return 0;
  const int objectives = 1 + data[0] % kMaxObjectives;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const std::vector<Vector> schedule = parse_preferences(text, "fuzz.txt", objectives);
    fuzz::check(!schedule.empty() && schedule.size() <= static_cast<std::size_t>(kMaxPreferences),
                "schedule size");
    for (const Vector& w : schedule)
      fuzz::check(preference_problem(w, objectives).empty(), "an accepted preference is bad");
    const std::string written = format_preferences(schedule);
    fuzz::check(parse_preferences(written, "again.txt", objectives) == schedule,
                "a schedule does not read back equal");
    for (const Vector& w : schedule) {
      const std::string line = format_preferences({w});
      fuzz::check(parse_preference(line.substr(0, line.size() - 1), objectives, "--pref") == w,
                  "a preference does not read back");
    }
  } catch (const PreferenceError& e) {
    fuzz::check_one_line(e.what());
  }
  try {
    const Vector w = parse_preference(text, objectives, "--pref");
    fuzz::check(preference_problem(w, objectives).empty(), "an accepted --pref is bad");
  } catch (const PreferenceError& e) {
    fuzz::check_one_line(e.what());
  }
  return 0;
}
