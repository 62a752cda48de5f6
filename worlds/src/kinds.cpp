#include "rpb/worlds/kinds.h"

#include <cassert>
#include <utility>

namespace rpb {
namespace {

constexpr Rgb kFireColour{1.00f, 0.33f, 0.05f};

// Looks in BodyStatus order: present, rescued, dead, taken.
constexpr std::array<Look, kBodyStatusCount> same(Look look) { return {look, look, look, look}; }

const KindInfo kKinds[] = {
    {.kind = ItemKind::kFire,
     .symbol = 'F',
     .name = "fire",
     .plural = "fires",
     .goal = false,
     .may_patrol = true,
     .has_value = false,
     .body = BodyKind::kFire,
     .looks =
         same({.shape = Shape::kCylinder, .sx = 0.6, .sy = 0.6, .sz = 0.8, .z = 0.4, .colour = kFireColour})},
    {.kind = ItemKind::kVictim,
     .symbol = 'V',
     .name = "victim",
     .plural = "victims",
     .goal = true,
     .may_patrol = false,
     .has_value = false,
     .body = BodyKind::kVictim,
     .looks = {Look{.shape = Shape::kCylinder,
                    .sx = 0.35,
                    .sy = 0.35,
                    .sz = 0.9,
                    .z = 0.45,
                    .colour = {0.60f, 0.30f, 0.90f}},
               Look{.shape = Shape::kCylinder,
                    .sx = 0.3,
                    .sy = 0.3,
                    .sz = 0.3,
                    .z = 0.15,
                    .colour = {0.20f, 0.80f, 0.30f}},
               Look{.shape = Shape::kBox,
                    .sx = 0.7,
                    .sy = 0.3,
                    .sz = 0.15,
                    .z = 0.075,
                    .colour = {0.22f, 0.22f, 0.22f}},
               Look{.shape = Shape::kCylinder,
                    .sx = 0.3,
                    .sy = 0.3,
                    .sz = 0.3,
                    .z = 0.15,
                    .colour = {0.20f, 0.80f, 0.30f}}}},
    {.kind = ItemKind::kTreasure,
     .symbol = 'T',
     .name = "treasure",
     .plural = "treasures",
     .goal = true,
     .may_patrol = false,
     .has_value = true,
     .body = BodyKind::kTreasure,
     .looks = same({.shape = Shape::kBox,
                    .sx = 0.6,
                    .sy = 0.45,
                    .sz = 0.4,
                    .z = 0.2,
                    .colour = {1.00f, 0.80f, 0.10f}})},
    {.kind = ItemKind::kGold,
     .symbol = 'G',
     .name = "gold",
     .plural = "gold",
     .goal = true,
     .may_patrol = false,
     .has_value = false,
     .body = BodyKind::kGold,
     .looks = {Look{.shape = Shape::kSphere,
                    .sx = 0.45,
                    .sy = 0.45,
                    .sz = 0.45,
                    .z = 0.25,
                    .colour = {1.00f, 0.85f, 0.00f}},
               Look{.shape = Shape::kSphere,
                    .sx = 0.45,
                    .sy = 0.45,
                    .sz = 0.45,
                    .z = 0.25,
                    .colour = {1.00f, 0.85f, 0.00f}},
               Look{.shape = Shape::kSphere,
                    .sx = 0.45,
                    .sy = 0.45,
                    .sz = 0.45,
                    .z = 0.25,
                    .colour = {1.00f, 0.85f, 0.00f}},
               Look{.hidden = true}}},
    {.kind = ItemKind::kGem,
     .symbol = 'D',
     .name = "gem",
     .plural = "gems",
     .goal = true,
     .may_patrol = false,
     .has_value = false,
     .body = BodyKind::kGem,
     .looks = {Look{.shape = Shape::kSphere,
                    .sx = 0.45,
                    .sy = 0.45,
                    .sz = 0.45,
                    .z = 0.25,
                    .colour = {0.10f, 0.90f, 0.90f}},
               Look{.shape = Shape::kSphere,
                    .sx = 0.45,
                    .sy = 0.45,
                    .sz = 0.45,
                    .z = 0.25,
                    .colour = {0.10f, 0.90f, 0.90f}},
               Look{.shape = Shape::kSphere,
                    .sx = 0.45,
                    .sy = 0.45,
                    .sz = 0.45,
                    .z = 0.25,
                    .colour = {0.10f, 0.90f, 0.90f}},
               Look{.hidden = true}}},
    {.kind = ItemKind::kEnemy,
     .symbol = 'E',
     .name = "enemy",
     .plural = "enemies",
     .goal = false,
     .may_patrol = true,
     .has_value = false,
     .body = BodyKind::kEnemy,
     .looks = same({.shape = Shape::kCylinder,
                    .sx = 0.4,
                    .sy = 0.4,
                    .sz = 0.7,
                    .z = 0.35,
                    .colour = {0.85f, 0.10f, 0.10f}}),
     .zone = Look{.shape = Shape::kCylinder,
                  .sx = 0.95,
                  .sy = 0.95,
                  .sz = 0.04,
                  .z = 0.02,
                  .colour = {0.95f, 0.55f, 0.55f}}},
};

static_assert(std::size(kKinds) == static_cast<std::size_t>(ItemKind::kEnemy) + 1, "one entry per item kind");

// The bodies that are not objects: sized by the snapshot where it says so.
const std::pair<BodyKind, Look> kStructures[] = {
    {BodyKind::kWall, {.shape = Shape::kBox, .colour = {0.45f, 0.45f, 0.50f}, .sized_by_body = true}},
    {BodyKind::kObstacle, {.shape = Shape::kBox, .colour = {0.55f, 0.38f, 0.22f}, .sized_by_body = true}},
    {BodyKind::kHome,
     {.shape = Shape::kBox, .sx = 0.9, .sy = 0.9, .sz = 0.04, .z = 0.02, .colour = {0.25f, 0.65f, 0.25f}}},
    {BodyKind::kAgent, {.shape = Shape::kSphere, .colour = {0.10f, 0.50f, 1.00f}, .sized_by_body = true}},
};

}  // namespace

std::span<const KindInfo> item_kinds() { return kKinds; }

const KindInfo& kind_info(ItemKind kind) {
  const auto& entry = kKinds[static_cast<std::size_t>(kind)];
  assert(entry.kind == kind && "the kind table is in ItemKind order");
  return entry;
}

const KindInfo* kind_of_symbol(char symbol) {
  for (const KindInfo& k : kKinds)
    if (k.symbol == symbol) return &k;
  return nullptr;
}

const KindInfo* kind_of_body(BodyKind body) {
  for (const KindInfo& k : kKinds)
    if (k.body == body) return &k;
  return nullptr;
}

Look body_look(BodyKind kind, BodyStatus status) {
  if (const KindInfo* k = kind_of_body(kind)) return k->looks[static_cast<std::size_t>(status)];
  for (const auto& [body, look] : kStructures)
    if (body == kind) return look;
  return {};
}

}  // namespace rpb
