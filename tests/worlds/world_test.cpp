// The world factory: what it refuses to build.
#include "rpb/worlds/world.h"

#include <gtest/gtest.h>

#include "rpb/worlds/map_file.h"

namespace rpb {
namespace {

std::string build_error(const WorldOptions& options) {
  try {
    make_world(options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(MakeWorld, RefusesALayoutWithMoreStatesThanTheLimit) {
  // 64 x 64 cells, 8 flags per cell, 2^8 victim sets: 8,388,608 states, a valid map all the same.
  std::string map = "world sar\nmap\nS" + std::string(55, '.') + "VVVVVVVV\n";
  for (int r = 1; r < 64; ++r) map += std::string(64, '.') + "\n";
  const Layout big = parse_map(map + "end\n", "big.map");
  EXPECT_EQ(build_error({.name = "sar", .backend = Backend::kGrid, .layout = big}),
            "the layout has 8388608 states; a world has at most 1048576");
  // Four victims on the same grid: 524,288 states.
  std::string small = "world sar\nmap\nS" + std::string(59, '.') + "VVVV\n";
  for (int r = 1; r < 64; ++r) small += std::string(64, '.') + "\n";
  EXPECT_EQ(
      make_world({.name = "sar", .backend = Backend::kGrid, .layout = parse_map(small + "end\n", "s.map")})
          ->spec()
          .state_count,
      524288);
}

TEST(MakeWorld, RefusesTicksPerActionOutsideTheirRange) {
  WorldOptions options{.name = "dst", .backend = Backend::kBullet};
  options.physics.ticks_per_action = kMaxTicksPerAction + 1;
  EXPECT_EQ(build_error(options), "ticks per action must be 1 to 1000");
  options.physics.ticks_per_action = 0;
  EXPECT_EQ(build_error(options), "ticks per action must be 1 to 1000");
}

}  // namespace
}  // namespace rpb
