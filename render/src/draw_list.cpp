#include "rpb/render/draw_list.h"

#include <fmt/format.h>

#include "rpb/worlds/registry.h"

namespace rpb::render {
namespace {

Colour colour(Rgb c) { return {c.r, c.g, c.b}; }

// The look of a body: its kind's (kinds.h), with the world's colour for walls.
Look look_of(const Body& b, const WorldLook& world) {
  Look look = body_look(b.kind, b.status);
  if (b.kind == BodyKind::kWall) look.colour = world.walls;
  return look;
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
                .grid_lines = colour(world.grid_lines)};
  for (const Body& b : snap.bodies) {
    const Look look = look_of(b, world);
    if (look.hidden) continue;
    if (const KindInfo* kind = kind_of_body(b.kind)) {
      if (kind->zone)  // a flat zone under the object (an enemy's)
        list.items.push_back({.shape = kind->zone->shape,
                              .kind = b.kind,
                              .x = b.x,
                              .y = b.y,
                              .z = kind->zone->z,
                              .sx = kind->zone->sx,
                              .sy = kind->zone->sy,
                              .sz = kind->zone->sz,
                              .colour = colour(kind->zone->colour)});
      if (kind->has_value) list.labels.push_back({fmt::format("{}", b.value), b.x, b.y, 0.9});
    }
    DrawItem item{.shape = look.shape, .kind = b.kind, .x = b.x, .y = b.y, .colour = colour(look.colour)};
    if (look.sized_by_body) {
      item.sx = b.size_x, item.sy = b.size_y, item.sz = b.size_z;
      item.z = b.kind == BodyKind::kAgent ? b.z : b.size_z / 2;
    } else {
      item.sx = look.sx, item.sy = look.sy, item.sz = look.sz, item.z = look.z;
    }
    list.items.push_back(item);
  }
  return list;
}

}  // namespace rpb::render
