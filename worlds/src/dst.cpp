#include "rpb/worlds/dst.h"

#include <algorithm>

#include "define_world.h"

namespace rpb {

DstRules::Model DstRules::model(const Layout& layout, StateEncoding) {
  Model m{.treasures = items_of_kind(layout, ItemKind::kTreasure)};
  for (const Item& item : layout.items) m.values.push_back(item.value);
  return m;
}

WorldSpec DstRules::spec(const Model&, const Layout& layout) {
  double best = 0.0, worst = 0.0;
  for (const Item& item : layout.items) {
    if (item.kind != ItemKind::kTreasure) continue;
    best = std::max(best, item.value);
    worst = std::min(worst, item.value);
  }
  WorldSpec spec{.state_count = layout.cell_count(), .step_limit = kStepLimit};
  spec.return_min = Vector{{-static_cast<double>(kStepLimit), worst}};
  spec.return_max = Vector{{-1.0, best}};
  // One action: -1 time, and nothing or one treasure's value.
  spec.reward_min = Vector{{-1.0, worst}};
  spec.reward_max = Vector{{-1.0, best}};
  return spec;
}

namespace {

// What both Deep Sea Treasure maps share.
WorldDefinition deep_sea(std::string name, std::string title) {
  return define_world<DstRules>({
      .name = std::move(name),
      .objectives = {"time", "treasure"},
      .title = std::move(title),
      .map_symbols = "T",
      .check = [](const Layout& l) -> std::string {
        return items_of_kind(l, ItemKind::kTreasure) ? "" : "a dst map needs at least one treasure";
      },
      .relocation = RelocationPolicy::kColumnDepth,
      .look = {.ground = {0.55f, 0.72f, 0.88f},
               .grid_lines = {0.40f, 0.55f, 0.72f},
               .walls = {0.33f, 0.29f, 0.26f},
               .wall_tops = Rgb{0.74f, 0.64f, 0.46f},
               .solids = BodyKind::kWall},
      .paper_programme = false,
  });
}

}  // namespace

const WorldDefinition& dst_world() {
  static WorldDefinition definition = [] {
    WorldDefinition d = deep_sea("dst", "Deep Sea Treasure: the deeper the treasure, the longer the dive");
    d.paper_programme = true;
    d.sloped_map = "slopes/dst-seabed";
    return d;
  }();
  return definition;
}

const WorldDefinition& dst_convex_world() {
  static const WorldDefinition definition =
      deep_sea("dst-convex", "Deep Sea Treasure with the convex front of MO-Gymnasium's default values");
  return definition;
}

}  // namespace rpb
