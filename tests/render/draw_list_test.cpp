// Scene extraction and the camera: plain data, no GL.
#include "rpb/render/draw_list.h"

#include <gtest/gtest.h>

#include "rpb/render/camera.h"
#include "rpb/worlds/map_file.h"

namespace rpb::render {
namespace {

int count(const DrawList& list, BodyKind kind) {
  int n = 0;
  for (const DrawItem& item : list.items) n += item.kind == kind;
  return n;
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

TEST(DrawList, VictimStatusesChangeTheirLook) {
  Snapshot snap{.world = "sar", .rows = 2, .cols = 2};
  snap.bodies = {{.kind = BodyKind::kVictim, .status = BodyStatus::kPresent},
                 {.kind = BodyKind::kVictim, .status = BodyStatus::kRescued},
                 {.kind = BodyKind::kVictim, .status = BodyStatus::kDead}};
  const DrawList list = extract_draw_list(snap);
  ASSERT_EQ(list.items.size(), 3u);
  EXPECT_EQ(list.items[0].shape, Shape::kCylinder);
  EXPECT_LT(list.items[1].sz, list.items[0].sz);  // rescued: small
  EXPECT_EQ(list.items[2].shape, Shape::kBox);    // dead: lying down
  EXPECT_NE(list.items[0].colour, list.items[1].colour);
  EXPECT_NE(list.items[1].colour, list.items[2].colour);
}

TEST(DrawList, TreasuresCarryTheirValuesAndCarriedResourcesDisappear) {
  auto dst = make_world({.name = "dst", .backend = Backend::kGrid});
  dst->reset(1);
  const DrawList d = extract_draw_list(dst->snapshot());
  ASSERT_EQ(d.labels.size(), 10u);
  EXPECT_EQ(d.labels.back().text, "124");
  EXPECT_EQ(count(d, BodyKind::kTreasure), 10);

  auto rg = make_world({.name = "rg", .backend = Backend::kGrid});
  rg->reset(1);
  EXPECT_EQ(count(extract_draw_list(rg->snapshot()), BodyKind::kEnemy), 4);  // two zones, two enemies
  EXPECT_EQ(count(extract_draw_list(rg->snapshot()), BodyKind::kHome), 1);
  for (int a : {kNorth, kNorth, kWest, kNorth, kNorth, kEast}) rg->step(a);  // picks up the gold
  const DrawList after = extract_draw_list(rg->snapshot());
  EXPECT_EQ(count(after, BodyKind::kGold), 0);
  EXPECT_EQ(count(after, BodyKind::kGem), 1);
}

TEST(Camera, FramesTheWholeWorldWithNorthUp) {
  const Camera cam = frame_world(9, 9, 640, 480);
  const Eigen::Vector2d centre = cam.project(4, 4, 0);
  EXPECT_NEAR(centre.x(), 320, 1e-6);
  EXPECT_NEAR(centre.y(), 240, 1e-6);
  for (double x : {-1.5, 9.5})
    for (double y : {-1.5, 9.5}) {
      const Eigen::Vector2d p = cam.project(x, y, 0);
      EXPECT_GT(p.x(), 0);
      EXPECT_LT(p.x(), 640);
      EXPECT_GT(p.y(), 0);
      EXPECT_LT(p.y(), 480);
    }
  EXPECT_LT(cam.project(4, 8, 0).y(), cam.project(4, 0, 0).y());  // north is up in the image
  EXPECT_LT(cam.project(0, 4, 0).x(), cam.project(8, 4, 0).x());  // east is right
}

}  // namespace
}  // namespace rpb::render
