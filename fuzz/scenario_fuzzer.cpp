// Fuzzes scenario files: refused with an InputError of one line naming the file and a line, or
// read into world arguments that either build world options or are refused with one line.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_check.h"
#include "rpb/runs/scenario.h"
#include "rpb/worlds/input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rpb;
  if (size > kMaxScenarioBytes) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Scenario s = parse_scenario(text, "s.json");
    fuzz::check(s.contents.is_object(), "a scenario that is not an object was accepted");
    WorldArgs args = s.world;
    args.map.clear();  // never read files named by fuzzed input
    try {
      (void)world_options(args);
    } catch (const std::invalid_argument& e) {
      fuzz::check_one_line(e.what());
    }
  } catch (const InputError& e) {
    const std::string what = e.what();
    fuzz::check(what.rfind("s.json:", 0) == 0, "a scenario error does not begin with the file and line");
    fuzz::check_one_line(what);
  }
  return 0;
}
