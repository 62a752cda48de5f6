#include "rpb/render/draw_list.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "rpb/worlds/registry.h"

namespace rpb::render {
namespace {

Colour colour(Rgb c) { return {c.r, c.g, c.b}; }

// The look of a body: its kind's (kinds.h), with the world's colours for walls.
Look look_of(const Body& b, const WorldLook& world) {
  Look look = body_look(b.kind, b.status);
  if (b.kind == BodyKind::kWall) {
    look.colour = world.walls;
    if (world.wall_tops) look.top = world.wall_tops;
  }
  return look;
}

DrawItem part_item(const Part& p, BodyKind kind, double x, double y, double z) {
  return {.shape = p.shape,
          .kind = kind,
          .x = x + p.x,
          .y = y + p.y,
          .z = z + p.z,
          .sx = p.sx,
          .sy = p.sy,
          .sz = p.sz,
          .yaw = p.yaw,
          .tilt = p.tilt,
          .colour = colour(p.colour),
          .top = colour(p.colour),
          .glow = p.glow};
}

}  // namespace

Colour colour_of(BodyKind kind, BodyStatus status, const std::string& world) {
  return colour(look_of(Body{.kind = kind, .status = status}, world_definition(world).look).colour);
}

DrawList extract_draw_list(const Snapshot& snap) {
  const WorldLook& world = world_definition(snap.world).look;
  DrawList list{.rows = snap.rows,
                .cols = snap.cols,
                .ground = colour(world.ground),
                .grid_lines = colour(world.grid_lines),
                .floor = snap.floor};
  // On a floor that is not flat (docs/physics.md, "Floors and slopes") everything stands on the
  // floor under its centre, and walls and solids reach down to the lowest floor.
  double lowest = 0.0;
  for (const Floor& f : snap.floor)
    lowest = std::min(lowest, f.height - 0.5 * (std::abs(f.rise_x) + std::abs(f.rise_y)));
  auto lift = [&](double x, double y) { return floor_height(snap.floor, snap.rows, snap.cols, {x, y}); };
  const Body* agent = nullptr;
  for (const Body& b : snap.bodies)
    if (b.kind == BodyKind::kAgent) agent = &b;
  for (const Body& b : snap.bodies) {
    const Look look = look_of(b, world);
    if (look.hidden) {
      // A carried resource rides on the agent.
      if (look.on_agent && agent)
        for (const Part& p : look.parts) {
          list.items.push_back(part_item(p, b.kind, agent->x, agent->y, agent->z + lift(agent->x, agent->y)));
          list.items.back().rides_agent = true;
          list.items.back().moving = true;
        }
      continue;
    }
    if (const KindInfo* kind = kind_of_body(b.kind)) {
      if (kind->zone)  // a flat zone under the object (an enemy's)
        list.items.push_back({.shape = kind->zone->shape,
                              .kind = b.kind,
                              .x = b.x,
                              .y = b.y,
                              .z = kind->zone->z + lift(b.x, b.y),
                              .sx = kind->zone->sx,
                              .sy = kind->zone->sy,
                              .sz = kind->zone->sz,
                              .colour = colour(kind->zone->colour),
                              .top = colour(kind->zone->top.value_or(kind->zone->colour)),
                              .glow = kind->zone->glow,
                              .moving = b.moving});
      if (kind->has_value)
        list.labels.push_back({fmt::format("{}", b.value), b.x, b.y, 0.9 + lift(b.x, b.y)});
    }
    DrawItem item{.shape = look.shape,
                  .kind = b.kind,
                  .x = b.x,
                  .y = b.y,
                  .yaw = look.yaw,
                  .tilt = look.tilt,
                  .colour = colour(look.colour),
                  .top = colour(look.top.value_or(look.colour)),
                  .glow = look.glow,
                  .agent = b.kind == BodyKind::kAgent,
                  .moving = b.moving || b.kind == BodyKind::kAgent};
    if (look.sized_by_body) {
      item.sx = b.size_x, item.sy = b.size_y, item.sz = look.height > 0 ? look.height : b.size_z;
      item.z = b.kind == BodyKind::kAgent ? b.z : item.sz / 2;
    } else {
      item.sx = look.sx, item.sy = look.sy, item.sz = look.sz, item.z = look.z;
    }
    const double base = lift(b.x, b.y);
    item.z += base;
    // Walls, obstacles and rock are the boxes that are no item of the layout (the home pad, also
    // none, is a flat plate).
    const bool solid =
        look.shape == Shape::kBox && b.item < 0 && b.kind != BodyKind::kAgent && item.sz >= 0.1;
    if (!snap.floor.empty() && solid && item.z - item.sz / 2 <= base + 1e-9) {
      // A wall, obstacle or rock standing on the floor reaches down to the lowest floor, so that no
      // gap shows under it.
      const double bottom = std::min(lowest, base) - 0.05, top = item.z + item.sz / 2;
      item.z = (bottom + top) / 2, item.sz = top - bottom;
    }
    list.items.push_back(item);
    if (b.kind == BodyKind::kDebris) {
      // A turning ball carries a dark band around its equator, turning with it, so that a roll
      // shows (a plain sphere looks the same at any orientation).
      DrawItem band = item;
      band.shape = Shape::kCylinder;
      band.sx = band.sy = item.sx * 1.02, band.sz = item.sz * 0.22;
      band.turn = b.turn;
      band.colour = band.top = {item.colour.r * 0.45f, item.colour.g * 0.45f, item.colour.b * 0.45f};
      list.items.push_back(band);
    }
    for (const Part& p : look.parts) {
      list.items.push_back(part_item(p, b.kind, b.x, b.y, base));
      list.items.back().moving = item.moving;
    }
  }
  return list;
}

const DrawItem* find_agent(const DrawList& list) {
  for (const DrawItem& item : list.items)
    if (item.agent) return &item;
  return nullptr;
}

int mark_occluders(DrawList& list, const std::function<Eigen::Vector2d(double, double, double)>& project,
                   const Eigen::Vector3d& eye, float alpha) {
  const DrawItem* agent = find_agent(list);
  if (!agent) return 0;
  struct Box {
    double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  };
  // The screen box of an item's bounding box (its turn ignored: a generous box).
  auto screen_box = [&](const DrawItem& it) {
    Box b;
    const double r = std::max(it.sx, it.sy) / 2;
    for (double dx : {-r, r})
      for (double dy : {-r, r})
        for (double dz : {-it.sz / 2, it.sz / 2}) {
          const Eigen::Vector2d p = project(it.x + dx, it.y + dy, it.z + dz);
          b.x0 = std::min(b.x0, p.x()), b.x1 = std::max(b.x1, p.x());
          b.y0 = std::min(b.y0, p.y()), b.y1 = std::max(b.y1, p.y());
        }
    return b;
  };
  const Box a = screen_box(*agent);
  const Eigen::Vector3d agent_centre(agent->x, agent->y, agent->z);
  const double agent_distance = (agent_centre - eye).norm();
  int changed = 0;
  for (DrawItem& it : list.items) {
    if (it.agent || it.rides_agent || it.z + it.sz / 2 < 0.15) continue;  // flat things hide nothing
    const Box b = screen_box(it);
    if (b.x1 < a.x0 || a.x1 < b.x0 || b.y1 < a.y0 || a.y1 < b.y0) continue;
    if ((Eigen::Vector3d(it.x, it.y, it.z) - eye).norm() >= agent_distance) continue;
    it.alpha = alpha;
    ++changed;
  }
  return changed;
}

}  // namespace rpb::render
