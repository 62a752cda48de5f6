#include "rpb/render/draw_list.h"

#include <fmt/format.h>

namespace rpb::render {
namespace {

bool is_dst(const std::string& world) { return world == "dst" || world == "dst-convex"; }

}  // namespace

Colour colour_of(BodyKind kind, BodyStatus status, const std::string& world) {
  switch (kind) {
    case BodyKind::kWall: return is_dst(world) ? Colour{0.33f, 0.29f, 0.26f} : Colour{0.45f, 0.45f, 0.50f};
    case BodyKind::kObstacle: return {0.55f, 0.38f, 0.22f};
    case BodyKind::kFire: return {1.00f, 0.33f, 0.05f};
    case BodyKind::kVictim:
      if (status == BodyStatus::kRescued) return {0.20f, 0.80f, 0.30f};
      if (status == BodyStatus::kDead) return {0.22f, 0.22f, 0.22f};
      return {0.60f, 0.30f, 0.90f};
    case BodyKind::kTreasure: return {1.00f, 0.80f, 0.10f};
    case BodyKind::kGold: return {1.00f, 0.85f, 0.00f};
    case BodyKind::kGem: return {0.10f, 0.90f, 0.90f};
    case BodyKind::kEnemy: return {0.85f, 0.10f, 0.10f};
    case BodyKind::kHome: return {0.25f, 0.65f, 0.25f};
    case BodyKind::kAgent: return {0.10f, 0.50f, 1.00f};
  }
  return {1, 0, 1};
}

DrawList extract_draw_list(const Snapshot& snap) {
  DrawList list{.rows = snap.rows, .cols = snap.cols};
  list.ground = is_dst(snap.world) ? Colour{0.55f, 0.72f, 0.88f} : Colour{0.86f, 0.83f, 0.74f};
  list.grid_lines = is_dst(snap.world) ? Colour{0.40f, 0.55f, 0.72f} : Colour{0.62f, 0.59f, 0.52f};
  for (const Body& b : snap.bodies) {
    DrawItem item{.kind = b.kind, .x = b.x, .y = b.y, .colour = colour_of(b.kind, b.status, snap.world)};
    switch (b.kind) {
      case BodyKind::kWall:
      case BodyKind::kObstacle:
        item.shape = Shape::kBox;
        item.sx = b.size_x, item.sy = b.size_y, item.sz = b.size_z, item.z = b.size_z / 2;
        break;
      case BodyKind::kFire:
        item.shape = Shape::kCylinder;
        item.sx = item.sy = 0.6, item.sz = 0.8, item.z = 0.4;
        break;
      case BodyKind::kVictim:
        item.shape = b.status == BodyStatus::kDead ? Shape::kBox : Shape::kCylinder;
        if (b.status == BodyStatus::kDead) item.sx = 0.7, item.sy = 0.3, item.sz = 0.15, item.z = 0.075;
        else if (b.status == BodyStatus::kRescued) item.sx = item.sy = 0.3, item.sz = 0.3, item.z = 0.15;
        else item.sx = item.sy = 0.35, item.sz = 0.9, item.z = 0.45;
        break;
      case BodyKind::kTreasure:
        item.shape = Shape::kBox;
        item.sx = 0.6, item.sy = 0.45, item.sz = 0.4, item.z = 0.2;
        list.labels.push_back({fmt::format("{}", b.value), b.x, b.y, 0.9});
        break;
      case BodyKind::kGold:
      case BodyKind::kGem:
        if (b.status == BodyStatus::kTaken) continue;
        item.shape = Shape::kSphere;
        item.sx = item.sy = item.sz = 0.45, item.z = 0.25;
        break;
      case BodyKind::kEnemy:
        // The zone as a flat disc, and the enemy standing on it.
        list.items.push_back({.shape = Shape::kCylinder, .kind = BodyKind::kEnemy, .x = b.x, .y = b.y, .z = 0.02,
                              .sx = 0.95, .sy = 0.95, .sz = 0.04, .colour = {0.95f, 0.55f, 0.55f}});
        item.shape = Shape::kCylinder;
        item.sx = item.sy = 0.4, item.sz = 0.7, item.z = 0.35;
        break;
      case BodyKind::kHome:
        item.shape = Shape::kBox;
        item.sx = item.sy = 0.9, item.sz = 0.04, item.z = 0.02;
        break;
      case BodyKind::kAgent:
        item.shape = Shape::kSphere;
        item.sx = b.size_x, item.sy = b.size_y, item.sz = b.size_z, item.z = b.z;
        break;
    }
    list.items.push_back(item);
  }
  return list;
}

}  // namespace rpb::render
