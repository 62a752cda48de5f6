#include "rpb/worlds/kinds.h"

#include <cassert>
#include <utility>

namespace rpb {
namespace {

// Looks in BodyStatus order: present, rescued, dead, taken.
constexpr std::array<Look, kBodyStatusCount> same(Look look) { return {look, look, look, look}; }

// Fire: embers on the floor and three flames (a cell the agent can be seen in).
constexpr Part kFlames[] = {
    {.shape = Shape::kCone,
     .sx = 0.42,
     .sy = 0.42,
     .sz = 0.62,
     .z = 0.37,
     .colour = {1.00f, 0.42f, 0.04f},
     .glow = 0.55f},
    {.shape = Shape::kCone,
     .sx = 0.26,
     .sy = 0.26,
     .sz = 0.40,
     .x = 0.20,
     .y = -0.10,
     .z = 0.26,
     .colour = {1.00f, 0.72f, 0.10f},
     .glow = 0.65f},
    {.shape = Shape::kCone,
     .sx = 0.24,
     .sy = 0.24,
     .sz = 0.34,
     .x = -0.19,
     .y = 0.12,
     .z = 0.23,
     .colour = {1.00f, 0.62f, 0.08f},
     .glow = 0.65f},
};

// Victims: a figure (body and head) on a disc; rescued green on a bright disc; dead lying down,
// pale, over a red cross.
constexpr Rgb kVictimColour{0.60f, 0.30f, 0.92f};
constexpr Rgb kRescuedColour{0.16f, 0.74f, 0.30f};
constexpr Part kWaitingParts[] = {
    {.shape = Shape::kSphere, .sx = 0.25, .sy = 0.25, .sz = 0.25, .z = 0.66, .colour = {0.80f, 0.64f, 1.00f}},
    {.shape = Shape::kCylinder,
     .sx = 0.72,
     .sy = 0.72,
     .sz = 0.02,
     .z = 0.01,
     .colour = {0.78f, 0.66f, 1.00f},
     .glow = 0.35f},
};
constexpr Part kRescuedParts[] = {
    {.shape = Shape::kSphere, .sx = 0.25, .sy = 0.25, .sz = 0.25, .z = 0.66, .colour = {0.62f, 0.95f, 0.66f}},
    {.shape = Shape::kCylinder,
     .sx = 0.92,
     .sy = 0.92,
     .sz = 0.02,
     .z = 0.01,
     .colour = {0.55f, 0.95f, 0.60f},
     .glow = 0.6f},
};
constexpr Part kDeadParts[] = {
    {.shape = Shape::kSphere,
     .sx = 0.23,
     .sy = 0.23,
     .sz = 0.23,
     .y = 0.38,
     .z = 0.12,
     .colour = {0.80f, 0.80f, 0.82f}},
    {.shape = Shape::kBox,
     .sx = 0.86,
     .sy = 0.09,
     .sz = 0.02,
     .z = 0.01,
     .yaw = 45,
     .colour = {0.86f, 0.08f, 0.08f},
     .glow = 1},
    {.shape = Shape::kBox,
     .sx = 0.86,
     .sy = 0.09,
     .sz = 0.02,
     .z = 0.01,
     .yaw = -45,
     .colour = {0.86f, 0.08f, 0.08f},
     .glow = 1},
};
constexpr Look kRescued{.shape = Shape::kCylinder,
                        .sx = 0.3,
                        .sy = 0.3,
                        .sz = 0.5,
                        .z = 0.27,
                        .colour = kRescuedColour,
                        .parts = kRescuedParts};

// A treasure: a chest with a lid.
constexpr Part kLid[] = {
    {.shape = Shape::kBox,
     .sx = 0.62,
     .sy = 0.46,
     .sz = 0.1,
     .z = 0.35,
     .colour = {0.95f, 0.72f, 0.12f},
     .glow = 0.1f},
};

// The gem is two cones base to base (a cut stone); carried resources ride on the agent's back.
constexpr Rgb kGoldColour{1.00f, 0.84f, 0.00f};
constexpr Rgb kGemColour{0.10f, 0.90f, 0.92f};
constexpr Part kGemLower[] = {
    {.shape = Shape::kCone, .sx = 0.44, .sy = 0.44, .sz = 0.2, .z = 0.14, .tilt = 180, .colour = kGemColour},
};
constexpr Part kCarriedGold[] = {
    {.shape = Shape::kSphere,
     .sx = 0.24,
     .sy = 0.24,
     .sz = 0.24,
     .x = -0.11,
     .z = 0.36,
     .colour = kGoldColour,
     .glow = 0.2f},
};
constexpr Part kCarriedGem[] = {
    {.shape = Shape::kCone,
     .sx = 0.24,
     .sy = 0.24,
     .sz = 0.13,
     .x = 0.12,
     .z = 0.43,
     .colour = kGemColour,
     .glow = 0.2f},
    {.shape = Shape::kCone,
     .sx = 0.24,
     .sy = 0.24,
     .sz = 0.11,
     .x = 0.12,
     .z = 0.31,
     .tilt = 180,
     .colour = kGemColour,
     .glow = 0.2f},
};
constexpr Look kGold{
    .shape = Shape::kSphere, .sx = 0.42, .sy = 0.42, .sz = 0.42, .z = 0.25, .colour = kGoldColour};
constexpr Look kGem{.shape = Shape::kCone,
                    .sx = 0.44,
                    .sy = 0.44,
                    .sz = 0.26,
                    .z = 0.37,
                    .colour = kGemColour,
                    .parts = kGemLower};

// An enemy: a horned figure.
constexpr Part kEnemyParts[] = {
    {.shape = Shape::kSphere, .sx = 0.3, .sy = 0.3, .sz = 0.3, .z = 0.64, .colour = {0.80f, 0.10f, 0.10f}},
    {.shape = Shape::kCone,
     .sx = 0.09,
     .sy = 0.09,
     .sz = 0.18,
     .x = -0.1,
     .z = 0.83,
     .colour = {0.25f, 0.05f, 0.05f}},
    {.shape = Shape::kCone,
     .sx = 0.09,
     .sy = 0.09,
     .sz = 0.18,
     .x = 0.1,
     .z = 0.83,
     .colour = {0.25f, 0.05f, 0.05f}},
};

constexpr std::array<std::string_view, kBodyStatusCount> kVictimWords{"waiting", "rescued", "dead",
                                                                      "rescued"};
constexpr std::array<std::string_view, kBodyStatusCount> kResourceWords{"", "", "", "carried"};

const KindInfo kKinds[] = {
    {.kind = ItemKind::kFire,
     .symbol = 'F',
     .name = "fire",
     .plural = "fires",
     .goal = false,
     .may_patrol = true,
     .has_value = false,
     .body = BodyKind::kFire,
     .looks = same({.shape = Shape::kCylinder,
                    .sx = 0.84,
                    .sy = 0.84,
                    .sz = 0.06,
                    .z = 0.03,
                    .colour = {0.62f, 0.10f, 0.02f},
                    .glow = 0.35f,
                    .parts = kFlames})},
    {.kind = ItemKind::kVictim,
     .symbol = 'V',
     .name = "victim",
     .plural = "victims",
     .goal = true,
     .may_patrol = false,
     .has_value = false,
     .body = BodyKind::kVictim,
     .looks = {Look{.shape = Shape::kCylinder,
                    .sx = 0.3,
                    .sy = 0.3,
                    .sz = 0.5,
                    .z = 0.27,
                    .colour = kVictimColour,
                    .parts = kWaitingParts},
               kRescued,
               Look{.shape = Shape::kCylinder,
                    .sx = 0.28,
                    .sy = 0.28,
                    .sz = 0.5,
                    .z = 0.14,
                    .colour = {0.70f, 0.70f, 0.73f},
                    .tilt = 90,
                    .parts = kDeadParts},
               kRescued},
     .status_words = kVictimWords},
    {.kind = ItemKind::kTreasure,
     .symbol = 'T',
     .name = "treasure",
     .plural = "treasures",
     .goal = true,
     .may_patrol = false,
     .has_value = true,
     .body = BodyKind::kTreasure,
     .looks = same({.shape = Shape::kBox,
                    .sx = 0.56,
                    .sy = 0.42,
                    .sz = 0.3,
                    .z = 0.15,
                    .colour = {0.62f, 0.38f, 0.12f},
                    .top = Rgb{0.80f, 0.55f, 0.20f},
                    .parts = kLid})},
    {.kind = ItemKind::kGold,
     .symbol = 'G',
     .name = "gold",
     .plural = "gold",
     .goal = true,
     .may_patrol = false,
     .has_value = false,
     .body = BodyKind::kGold,
     .looks = {kGold, kGold, kGold, Look{.hidden = true, .parts = kCarriedGold, .on_agent = true}},
     .status_words = kResourceWords},
    {.kind = ItemKind::kGem,
     .symbol = 'D',
     .name = "gem",
     .plural = "gems",
     .goal = true,
     .may_patrol = false,
     .has_value = false,
     .body = BodyKind::kGem,
     .looks = {kGem, kGem, kGem, Look{.hidden = true, .parts = kCarriedGem, .on_agent = true}},
     .status_words = kResourceWords},
    {.kind = ItemKind::kEnemy,
     .symbol = 'E',
     .name = "enemy",
     .plural = "enemies",
     .goal = false,
     .may_patrol = true,
     .has_value = false,
     .body = BodyKind::kEnemy,
     .looks = same({.shape = Shape::kCylinder,
                    .sx = 0.36,
                    .sy = 0.36,
                    .sz = 0.5,
                    .z = 0.25,
                    .colour = {0.62f, 0.06f, 0.06f},
                    .parts = kEnemyParts}),
     .zone = Look{.shape = Shape::kCylinder,
                  .sx = 0.95,
                  .sy = 0.95,
                  .sz = 0.03,
                  .z = 0.015,
                  .colour = {0.98f, 0.58f, 0.58f},
                  .glow = 0.25f}},
};

static_assert(std::size(kKinds) == static_cast<std::size_t>(ItemKind::kEnemy) + 1, "one entry per item kind");

// The bodies that are not objects: sized by the snapshot where it says so, drawn lower than
// their 1 m bodies (walls 0.4 m, obstacles 0.7 m) so that they hide little of the floor behind.
const std::pair<BodyKind, Look> kStructures[] = {
    {BodyKind::kWall,
     {.shape = Shape::kBox,
      .colour = {0.45f, 0.45f, 0.50f},
      .sized_by_body = true,
      .top = Rgb{0.68f, 0.68f, 0.72f},
      .height = 0.4}},
    {BodyKind::kObstacle,
     {.shape = Shape::kBox,
      .colour = {0.50f, 0.33f, 0.18f},
      .sized_by_body = true,
      .top = Rgb{0.72f, 0.52f, 0.32f},
      .height = 0.7}},
    {BodyKind::kHome,
     {.shape = Shape::kBox,
      .sx = 0.9,
      .sy = 0.9,
      .sz = 0.04,
      .z = 0.02,
      .colour = {0.20f, 0.60f, 0.22f},
      .top = Rgb{0.30f, 0.78f, 0.32f}}},
    {BodyKind::kAgent, {.shape = Shape::kSphere, .colour = {0.10f, 0.50f, 1.00f}, .sized_by_body = true}},
    {BodyKind::kDebris, {.shape = Shape::kSphere, .colour = {0.42f, 0.40f, 0.36f}, .sized_by_body = true}},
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
