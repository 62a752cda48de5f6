// Floors and slopes (docs/physics.md, "Floors and slopes"): map files give cells a plane of floor,
// the force dynamics' bodies slide and roll on it under gravity against the closed form, a thrust
// carries farther downhill, and the grid model ignores the floor.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "world_testing.h"

namespace rpb {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kG = 9.81;
constexpr double kStep = 0.25 / 8;  // the force dynamics' Bullet step, seconds
constexpr double kFloat = 1e-5;     // metres: single-precision positions

// A 6 x 6 dst-like map: open water but one treasure in the far corner.
std::string open_map(const std::string& floor) {
  return "world dst\nmap\nS.....\n......\n......\n......\n......\n.....T\nend\nat 5 5 value=1\n" + floor;
}

TEST(Floors, AFloorLineGivesItsRectangleOnePlane) {
  // down=east angle=45: the plane falls 1 m per metre east; height 0.5 at (1, 1)'s centre.
  const Layout l = parse_map(open_map("floor 1 1 2 3 height=0.5 down=east angle=45\n"), "m.map");
  ASSERT_EQ(l.floor.size(), 36u);
  const Floor& f = l.floor[static_cast<std::size_t>(l.cell(2, 3))];
  EXPECT_NEAR(f.rise_x, -1.0, 1e-15);
  EXPECT_EQ(f.rise_y, 0.0);
  EXPECT_NEAR(f.height, 0.5 - 2.0, 1e-15);  // two columns east of the origin cell
  EXPECT_EQ(l.floor[static_cast<std::size_t>(l.cell(0, 0))], Floor{});
  // The height under a point: the plane of the cell it lies in.
  const Point c = cell_center(l, l.cell(1, 1));
  EXPECT_NEAR(floor_height(l, {c.x + 0.25, c.y}), 0.25, 1e-15);
  EXPECT_EQ(floor_height(l, cell_center(l, l.cell(0, 0))), 0.0);
  // Written out and read back, the same layout; a flat map has no floor at all.
  EXPECT_EQ(parse_map(format_map(l), "again"), l);
  EXPECT_TRUE(parse_map(open_map("floor 1 1 height=0\n"), "m.map").floor.empty());
  // A negative zero height (or rise) is written and read back as zero: the text is stable.
  const Layout zero = parse_map(open_map("floor 0 0 0 5 height=-0 down=east angle=10\n"), "m.map");
  EXPECT_EQ(format_map(parse_map(format_map(zero), "again")), format_map(zero));
}

TEST(Floors, BadFloorLinesAreRefusedWithTheirLine) {
  auto error = [](const std::string& floor) {
    try {
      parse_map(open_map(floor), "m.map");
    } catch (const MapError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error("floor 1 9 height=1\n"), "m.map:11:1: cell 1,9 is outside the 6x6 grid");
  EXPECT_EQ(error("floor 1 1 angle=10\n"),
            "m.map:11:1: a sloped floor needs both down=DIRECTION and angle=DEGREES");
  EXPECT_EQ(error("floor 1 1 down=up angle=10\n"),
            "m.map:11:1: down 'up' must be east, west, north or south");
  EXPECT_EQ(error("floor 1 1 down=east angle=50\n"), "m.map:11:1: angle '50' must be 0 to 45 degrees");
  EXPECT_EQ(error("floor 1 1 height=nan\n"),
            "m.map:11:1: height 'nan' must be a number of metres within +-10");
  EXPECT_EQ(error("floor 0 0 5 5 height=9 down=west angle=45\n"),
            "m.map:11:1: the floor of cell 0,2 would lie 11 m high, beyond +-10");
  EXPECT_EQ(error("floor 1 1 height=1 colour=red\n"),
            "m.map:11:1: unknown floor option 'colour' (expected height, down, angle, rise_x or rise_y)");
  EXPECT_EQ(
      error("floor 1 1 rise_x=0.9 rise_y=0.9\n"),
      "m.map:11:1: the floor rises 1.2727922061357855 m per metre at its steepest, more than 1 (45 degrees)");
  EXPECT_EQ(error("floor 1 1 height=1 height=2\n"), "m.map:11:1: floor option 'height' given twice");
  EXPECT_EQ(parse_map(open_map("floor 1 1 rise_x=1\n"), "m.map").floor[7].rise_x, 1.0);  // exactly 45 degrees
  EXPECT_EQ(error("floor 1\n"),
            "m.map:11:1: expected 'floor ROW COL [ROW2 COL2] height=H [down=DIRECTION angle=DEGREES]'");
}

WorldOptions force_on(const std::string& floor, double thrust, double drag) {
  WorldOptions o{.name = "dst", .layout = parse_map(open_map(floor), "m.map")};
  o.physics.dynamics = Dynamics::kForce;
  o.physics.force.direction_noise = 0;
  o.physics.force.magnitude_noise = 0;
  o.physics.force.thrust = thrust;
  o.physics.force.friction = drag;
  return o;
}

Point agent(const World& world) {
  const Snapshot snapshot = world.snapshot();
  const Body& a = snapshot.bodies.back();
  return {a.x, a.y};
}

TEST(Floors, EachPaperWorldsSlopedMapIsItsCanonicalMapOnFloors) {
  // The registry names each paper world's sloped map (compiled in as "slopes/NAME"): the same grid,
  // start and objects as the canonical map, with a floor that is not flat.
  for (const std::string name : {"sar", "dst", "rg"}) {
    const std::string_view map = world_definition(name).sloped_map;
    ASSERT_FALSE(map.empty()) << name;
    Layout sloped = parse_map(canonical_map_text(map), std::string(map));
    EXPECT_EQ(sloped.floor.size(), static_cast<std::size_t>(sloped.cell_count())) << name;
    sloped.floor.clear();
    EXPECT_EQ(sloped, canonical_layout(name)) << name;
  }
}

TEST(Floors, AnIdleAgentSlidesDownASlopeAtGSinThetaCosThetaAcross) {
  // The agent slides without friction: along the plane it accelerates at g sin(theta), so across
  // the grid at g sin(theta) cos(theta). Semi-implicit Euler gives the velocity exactly at each
  // step (constant acceleration) and leads the distance a t^2 / 2 by a h t / 2; the agent starts
  // touching the plane without overlapping it, so its first step falls freely: up to g h sin(theta)
  // cos(theta) more speed, times t more distance (docs/measurements.md, "Accuracy").
  for (const double degrees : {3.0, 10.0}) {
    const double theta = degrees * kPi / 180, a = kG * std::sin(theta) * std::cos(theta);
    const auto world = make_world(
        force_on("floor 0 0 5 5 height=0 down=east angle=" + std::to_string(degrees) + "\n", 0, 0));
    world->reset(1);
    const double x0 = agent(*world).x;
    for (int i = 0; i < 4; ++i) world->step(kNorth);  // no thrust: 1 s of sliding
    const double t = 1.0, start = kG * kStep * std::sin(theta) * std::cos(theta) * t;
    EXPECT_NEAR(agent(*world).x - x0, a * t * t / 2, a * kStep * t / 2 + start + kFloat) << degrees;
  }
}

TEST(Floors, AThrustCarriesFartherDownhillThanUphill) {
  // One action of 16 N from rest in the middle of a plane falling east at 10 degrees, under the
  // drag of 4 /s: gravity adds g sin(10 deg) cos(10 deg) = 1.68 m/s^2 east to the thrust's 16, so
  // east goes farther than west.
  auto travel = [](int action) {
    const auto world = make_world(force_on("floor 0 0 5 5 height=0 down=east angle=10\n", 16, 4));
    world->reset(1);
    world->teleport(world->layout().cell(2, 2));
    const double x0 = agent(*world).x;
    world->step(action);
    return std::abs(agent(*world).x - x0);
  };
  // Hand value: the accelerations differ by 2 g sin(theta) cos(theta) = 3.355 m/s^2, so the
  // distances by (3.355 / k) (tau - (1 - e^{-k tau}) / k) = 0.0771 m (tau 0.25 s, k 4 /s). Bullet's
  // distances lag their closed forms by (h/2) |dv|, which differ by (h/2) (3.355 / k) (1 - e^{-k tau})
  // = 0.0083 m; and each agent's first step falls freely onto the plane, gaining g h sin(theta)
  // cos(theta) downhill for the rest of the action, which adds to east's distance and takes from
  // west's: 2 x 1.678 x h x 0.25 = 0.026 m.
  const double east = travel(kEast), west = travel(kWest);
  const double da = 2 * kG * std::sin(10 * kPi / 180) * std::cos(10 * kPi / 180), k = 4, tau = 0.25;
  const double expected = (da / k) * (tau - (1 - std::exp(-k * tau)) / k);
  const double tolerance = kStep / 2 * (da / k) * (1 - std::exp(-k * tau)) + da * kStep * tau + kFloat;
  EXPECT_NEAR(east - west, expected, tolerance);
}

TEST(Floors, TheGridModelAndServoIgnoreTheFloor) {
  const Layout flat = parse_map(open_map(""), "flat.map");
  const Layout sloped = parse_map(open_map("floor 0 0 5 5 height=0 down=east angle=20\n"), "m.map");
  for (const Backend backend : {Backend::kGrid, Backend::kBullet}) {
    const auto a = testing::make("dst", backend, flat), b = testing::make("dst", backend, sloped);
    a->reset(3);
    b->reset(3);
    for (int i = 0; i < 12; ++i) {
      const int action = (i * 7) % kActionCount;
      EXPECT_EQ(a->step(action).state, b->step(action).state) << static_cast<int>(backend) << " action " << i;
    }
  }
}

}  // namespace
}  // namespace rpb
