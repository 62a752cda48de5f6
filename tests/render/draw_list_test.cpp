// Scene extraction and the camera: plain data, no GL.
#include "rpb/render/draw_list.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "rpb/render/camera.h"
#include "rpb/worlds/map_file.h"

namespace rpb::render {
namespace {

// The number of bodies of a kind: the cells its items stand on (a body's parts share its cell,
// some of them off its centre).
int count(const DrawList& list, BodyKind kind) {
  std::set<std::pair<long, long>> cells;
  for (const DrawItem& item : list.items)
    if (item.kind == kind && item.x == std::round(item.x) && item.y == std::round(item.y))
      cells.insert({std::lround(item.x), std::lround(item.y)});
  return static_cast<int>(cells.size());
}

const DrawItem* find_at(const DrawList& list, BodyKind kind, double x, double y) {
  for (const DrawItem& item : list.items)
    if (item.kind == kind && std::abs(item.x - x) < 1e-9 && std::abs(item.y - y) < 1e-9) return &item;
  return nullptr;
}

TEST(DrawList, SearchAndRescueHasEveryObjectOfItsMap) {
  auto world = make_world({.name = "sar", .backend = Backend::kGrid, .fixed_start = true});
  world->reset(1);
  const DrawList list = extract_draw_list(world->snapshot());
  EXPECT_EQ(count(list, BodyKind::kWall), 4);
  EXPECT_EQ(count(list, BodyKind::kObstacle), 12);
  EXPECT_EQ(count(list, BodyKind::kFire), 7);
  EXPECT_EQ(count(list, BodyKind::kVictim), 4);
  EXPECT_EQ(count(list, BodyKind::kAgent), 1);
  // The fire at row 4, column 0 of the 9-row map stands at x = 0, y = 8 - 4.
  const DrawItem* fire = find_at(list, BodyKind::kFire, 0, 4);
  ASSERT_NE(fire, nullptr);
  EXPECT_EQ(fire->shape, Shape::kCylinder);
  EXPECT_EQ(fire->colour, colour_of(BodyKind::kFire, BodyStatus::kPresent, "sar"));
  // The agent starts at (4, 4): x = 4, y = 4, a sphere of the agent's diameter.
  const DrawItem* agent = find_at(list, BodyKind::kAgent, 4, 4);
  ASSERT_NE(agent, nullptr);
  EXPECT_EQ(agent->shape, Shape::kSphere);
  EXPECT_DOUBLE_EQ(agent->sx, 0.6);
}

TEST(DrawList, RelocatedObjectsAreDrawnWhereTheyMoved) {
  auto world = make_world(
      {.name = "sar", .backend = Backend::kGrid, .relocation = {.every_episodes = 1, .fraction = 0.5}});
  world->reset(2);
  world->reset();  // relocation happens here
  const Layout& layout = world->layout();
  const DrawList list = extract_draw_list(world->snapshot());
  EXPECT_EQ(count(list, BodyKind::kFire), 7);
  EXPECT_EQ(count(list, BodyKind::kObstacle), 12);
  for (const Item& item : layout.items) {
    const Point p = cell_center(layout, item.cell);
    const BodyKind kind = item.kind == ItemKind::kFire ? BodyKind::kFire : BodyKind::kVictim;
    EXPECT_NE(find_at(list, kind, p.x, p.y), nullptr) << "item at cell " << item.cell;
  }
  for (int c = 0; c < layout.cell_count(); ++c) {
    if (!layout.is_solid(c)) continue;
    const Point p = cell_center(layout, c);
    EXPECT_NE(find_at(list, BodyKind::kObstacle, p.x, p.y), nullptr) << "obstacle at cell " << c;
  }
}

DrawList one_victim(BodyStatus status) {
  Snapshot snap{.world = "sar", .rows = 2, .cols = 2};
  snap.bodies = {{.kind = BodyKind::kVictim, .status = status}};
  return extract_draw_list(snap);
}

TEST(DrawList, VictimStatusesChangeTheirLook) {
  const DrawList waiting = one_victim(BodyStatus::kPresent), rescued = one_victim(BodyStatus::kRescued),
                 dead = one_victim(BodyStatus::kDead);
  ASSERT_FALSE(waiting.items.empty());
  ASSERT_FALSE(rescued.items.empty());
  ASSERT_FALSE(dead.items.empty());
  // Waiting: a standing figure; dead: the figure lying down (tipped 90 degrees) over a red cross
  // that glows (unlit); rescued: another colour on a wider bright disc.
  EXPECT_EQ(waiting.items[0].tilt, 0);
  EXPECT_EQ(dead.items[0].tilt, 90);
  EXPECT_NE(waiting.items[0].colour, rescued.items[0].colour);
  EXPECT_NE(rescued.items[0].colour, dead.items[0].colour);
  auto widest_disc = [](const DrawList& l) {
    double w = 0;
    for (const DrawItem& it : l.items)
      if (it.shape == Shape::kCylinder && it.sz < 0.05) w = std::max(w, it.sx);
    return w;
  };
  EXPECT_GT(widest_disc(rescued), widest_disc(waiting));
  bool red_cross = false;
  for (const DrawItem& it : dead.items)
    red_cross |= it.glow == 1 && it.colour.r > 0.7f && it.colour.g < 0.2f && it.yaw != 0;
  EXPECT_TRUE(red_cross);
}

TEST(DrawList, SarVictimsCarryTheirDeadlines) {
  auto world = make_world({.name = "sar", .backend = Backend::kGrid, .fixed_start = true});
  world->reset(1);
  int waiting = 0;
  for (const Body& b : world->snapshot().bodies)
    if (b.kind == BodyKind::kVictim && b.status == BodyStatus::kPresent) {
      ++waiting;
      EXPECT_GT(b.deadline, 0);
    }
  EXPECT_EQ(waiting, 4);
}

TEST(DrawList, TreasuresCarryTheirValuesAndCarriedResourcesRideOnTheAgent) {
  auto dst = make_world({.name = "dst", .backend = Backend::kGrid});
  dst->reset(1);
  const DrawList d = extract_draw_list(dst->snapshot());
  ASSERT_EQ(d.labels.size(), 10u);
  EXPECT_EQ(d.labels.back().text, "124");
  int chests = 0;
  for (const DrawItem& it : d.items)
    chests += it.kind == BodyKind::kTreasure && it.shape == Shape::kBox && it.sz > 0.2;
  EXPECT_EQ(chests, 10);
  // The rock: its tops unlike its sides.
  for (const DrawItem& it : d.items) {
    if (it.kind == BodyKind::kWall) {
      EXPECT_NE(it.top, it.colour);
    }
  }

  auto rg = make_world({.name = "rg", .backend = Backend::kGrid});
  rg->reset(1);
  EXPECT_EQ(count(extract_draw_list(rg->snapshot()), BodyKind::kHome), 1);
  const DrawList before = extract_draw_list(rg->snapshot());
  const DrawItem* gold_before = nullptr;
  for (const DrawItem& it : before.items)
    if (it.kind == BodyKind::kGold) gold_before = &it;
  ASSERT_NE(gold_before, nullptr);
  for (int a : {kNorth, kNorth, kWest, kNorth, kNorth, kEast}) rg->step(a);  // picks up the gold
  const DrawList after = extract_draw_list(rg->snapshot());
  const DrawItem* agent = find_agent(after);
  ASSERT_NE(agent, nullptr);
  int riding = 0;
  for (const DrawItem& it : after.items)
    if (it.kind == BodyKind::kGold) {
      ++riding;
      EXPECT_NEAR(it.x, agent->x, 0.3);
      EXPECT_NEAR(it.y, agent->y, 0.3);
      EXPECT_GT(it.z, agent->z);  // on its back
    }
  EXPECT_GE(riding, 1);
}

TEST(DrawList, ItemsBetweenTheCameraAndTheAgentBecomeSeeThrough) {
  // The agent at (1, 1); an obstacle south of it (in front of the oblique camera) and one north.
  Snapshot snap{.world = "sar", .rows = 3, .cols = 3};
  snap.bodies = {
      {.kind = BodyKind::kObstacle, .x = 1, .y = 0, .z = 0.5},
      {.kind = BodyKind::kObstacle, .x = 1, .y = 2, .z = 0.5},
      {.kind = BodyKind::kAgent, .x = 1, .y = 1, .z = 0.3, .size_x = 0.6, .size_y = 0.6, .size_z = 0.6}};
  DrawList list = extract_draw_list(snap);
  const Camera cam = frame_world(3, 3, 320, 240);
  EXPECT_EQ(mark_occluders(
                list, [&](double x, double y, double z) { return cam.project(x, y, z); }, cam.eye),
            1);
  EXPECT_LT(find_at(list, BodyKind::kObstacle, 1, 0)->alpha, 1.0f);
  EXPECT_EQ(find_at(list, BodyKind::kObstacle, 1, 2)->alpha, 1.0f);
}

// The world's floor and wall (x, y in [-1.5, cols + 0.5] x [-1.5, rows + 0.5], z in [0, 1]) as
// the camera shows it: its pixel bounds.
struct Bounds {
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
};
Bounds bounds(const Camera& cam, int rows, int cols) {
  Bounds b;
  for (double x : {-1.5, cols + 0.5})
    for (double y : {-1.5, rows + 0.5})
      for (double z : {0.0, 1.0}) {
        const Eigen::Vector2d p = cam.project(x, y, z);
        b.x0 = std::min(b.x0, p.x()), b.x1 = std::max(b.x1, p.x());
        b.y0 = std::min(b.y0, p.y()), b.y1 = std::max(b.y1, p.y());
      }
  return b;
}

TEST(DrawList, OnAFloorEverythingStandsOnItAndSolidsReachDownToItsLowestPoint) {
  // dst's seabed falls east at 5 degrees (tan 5 deg = 0.0875 m per metre, 0 at column 0): a
  // treasure's chest stands that much lower per column, the list carries the floors for the ground,
  // and rock and walls (solid boxes) reach down to the lowest floor corner, 9.5 x 0.0875 = 0.83 m
  // down.
  const Layout flat = canonical_layout("dst");
  const Layout sloped = parse_map(canonical_map_text("slopes/dst-seabed"), "dst-seabed.map");
  auto list_of = [](const Layout& layout) {
    auto world = make_world({.name = "dst", .backend = Backend::kGrid, .layout = layout});
    world->reset(1);
    return extract_draw_list(world->snapshot());
  };
  const DrawList a = list_of(flat), b = list_of(sloped);
  EXPECT_TRUE(a.floor.empty());
  EXPECT_EQ(b.floor, sloped.floor);
  const double rise = std::tan(5 * 3.141592653589793 / 180);
  const DrawItem* chest_flat = find_at(a, BodyKind::kTreasure, 9, 0);  // the 124 chest, column 9
  const DrawItem* chest = find_at(b, BodyKind::kTreasure, 9, 0);
  ASSERT_TRUE(chest_flat && chest);
  EXPECT_NEAR(chest->z, chest_flat->z - 9 * rise, 1e-12);
  double lowest = 0;
  for (const DrawItem& item : b.items)
    if (item.kind == BodyKind::kWall) lowest = std::min(lowest, item.z - item.sz / 2);
  // At least down to the lowest corner (and 5 cm below); no lower than the east wall's own
  // footing, whose centre (x = 10) lies 10 x 0.0875 m down.
  EXPECT_LE(lowest, -9.5 * rise - 0.05 + 1e-9);
  EXPECT_GE(lowest, -10 * rise - 0.05 - 1e-9);
}

TEST(DrawList, ADebrisBallCarriesABandTurnedAsTheBallIs) {
  // sar's force dynamics with debris: pushed west, the debris at (4, 3) rolls; its band is a
  // cylinder at the ball's centre carrying the ball's orientation, which is no longer the identity.
  WorldOptions o{.name = "sar", .fixed_start = true, .debris = true};
  o.physics.dynamics = Dynamics::kForce;
  auto world = make_world(o);
  world->reset(5);
  for (int i = 0; i < 6; ++i) world->step(kWest);
  const Snapshot snap = world->snapshot();
  const DrawList list = extract_draw_list(snap);
  int bands = 0;
  for (const Body& body : snap.bodies) {
    if (body.kind != BodyKind::kDebris) continue;
    const auto band = std::find_if(list.items.begin(), list.items.end(), [&](const DrawItem& item) {
      return item.kind == BodyKind::kDebris && item.shape == Shape::kCylinder && item.x == body.x &&
             item.y == body.y;
    });
    ASSERT_NE(band, list.items.end());
    EXPECT_EQ(band->turn, body.turn);
    ++bands;
  }
  EXPECT_EQ(bands, 3);
  EXPECT_NE(snap.bodies.size(), 0u);
  const auto pushed = std::find_if(snap.bodies.begin(), snap.bodies.end(),
                                   [](const Body& b) { return b.kind == BodyKind::kDebris; });
  EXPECT_NE(pushed->turn, (std::array<double, 4>{1, 0, 0, 0}));  // the first debris, (4, 3), rolled
}

TEST(Camera, TheObliqueViewFillsTheFrameAt4To3And16To9) {
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1280, 720}})
    for (const auto& [rows, cols] : {std::pair{9, 9}, std::pair{11, 10}, std::pair{5, 5}}) {
      const double margin = 0.2;
      const Camera cam = frame_world(rows, cols, w, h, margin);
      const Bounds b = bounds(cam, rows, cols);
      EXPECT_GE(b.x0, 0);
      EXPECT_LE(b.x1, w);
      EXPECT_GE(b.y0, margin * h - 1e-6);  // below the HUD's band
      EXPECT_LE(b.y1, h);
      // It fills the free area along one side (96 %, a margin of 2 % each side).
      EXPECT_TRUE(b.x1 - b.x0 > 0.95 * w || b.y1 - b.y0 > 0.95 * (1 - margin) * h) << w << "x" << h;
      EXPECT_LT(cam.project(4, 8, 0).y(), cam.project(4, 0, 0).y());  // north is up in the image
      EXPECT_LT(cam.project(0, 4, 0).x(), cam.project(8, 4, 0).x());  // east is right
    }
}

TEST(Camera, TheTopViewIsOrthographicNorthUp) {
  const Camera cam = top_view(11, 10, 640, 480, 0.1);
  // Straight down: a point's height does not move it; cells are evenly spaced and square.
  EXPECT_NEAR((cam.project(3, 4, 1) - cam.project(3, 4, 0)).norm(), 0, 1e-9);
  const Eigen::Vector2d a = cam.project(0, 0, 0), b = cam.project(1, 0, 0), c = cam.project(2, 0, 0),
                        d = cam.project(0, 1, 0);
  EXPECT_NEAR((b - a).x(), (c - b).x(), 1e-9);
  EXPECT_NEAR((b - a).x(), -(d - a).y(), 1e-9);  // north up, square cells
  const Bounds box = bounds(cam, 11, 10);
  EXPECT_GE(box.y0, 48 - 1e-6);
  EXPECT_GT(box.y1 - box.y0, 0.95 * 0.9 * 480);  // 13 m tall fills the height
}

TEST(Camera, TheFollowViewCentresTheAgentAwayFromTheWalls) {
  const Camera cam = follow_view(20, 20, 640, 480, 10, 10, 0);
  const Eigen::Vector2d p = cam.project(10, 10, 0);
  EXPECT_NEAR(p.x(), 320, 1);
  EXPECT_NEAR(p.y(), 240, 1);
  // Near a corner the view stops at the wall: the agent is off centre.
  const Camera corner = follow_view(20, 20, 640, 480, 0, 0, 0);
  EXPECT_LT(corner.project(0, 0, 0).x(), 300);
  EXPECT_GT(corner.project(-1.5, -1.5, 0).x(), -1);
}

}  // namespace
}  // namespace rpb::render
