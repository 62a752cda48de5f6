#include "rpb/worlds/rg.h"

#include <fmt/format.h>

#include <bit>

#include "define_world.h"

namespace rpb {

ResourceLayout ResourceLayout::of(const Layout& layout) {
  ResourceLayout r{.enemies = items_of_kind(layout, ItemKind::kEnemy), .home = layout.start};
  for (std::size_t i = 0; i < layout.items.size(); ++i) {
    const Item& item = layout.items[i];
    if (item.kind == ItemKind::kGold) r.gold = static_cast<int>(i), r.gold_cell = item.cell;
    if (item.kind == ItemKind::kGem) r.gem = static_cast<int>(i), r.gem_cell = item.cell;
  }
  return r;
}

std::string ResourceLayout::problem(const Layout& l) {
  const int gold = std::popcount(items_of_kind(l, ItemKind::kGold)),
            gems = std::popcount(items_of_kind(l, ItemKind::kGem));
  if (gold > 1 || gems > 1 || gold + gems == 0)
    return fmt::format("a map of world '{}' needs one gold or one gem or both, and at most one of each",
                       l.world);
  return {};
}

RgRules::Model RgRules::model(const Layout& layout, StateEncoding encoding) {
  return {.resources = ResourceLayout::of(layout), .markov = encoding == StateEncoding::kMarkov};
}

WorldSpec RgRules::spec(const Model& m, const Layout& layout) {
  const double resources = (m.resources.gold >= 0 ? 1.0 : 0.0) + (m.resources.gem >= 0 ? 1.0 : 0.0);
  WorldSpec spec{.state_count = layout.cell_count() * (m.markov ? 32 : 8), .step_limit = kStepLimit};
  spec.return_min = Vector{{0.0, -1.0}};
  spec.return_max = Vector{{resources, 0.0}};
  // One action: a delivery of everything the layout holds, or an attack.
  spec.reward_min = Vector{{0.0, -1.0}};
  spec.reward_max = Vector{{resources, 0.0}};
  return spec;
}

void RgRules::describe(const Model& m, const State& s, std::vector<Body>& items) {
  if (m.resources.gold >= 0 && s.gold)
    items[static_cast<std::size_t>(m.resources.gold)].status = BodyStatus::kTaken;
  if (m.resources.gem >= 0 && s.gem)
    items[static_cast<std::size_t>(m.resources.gem)].status = BodyStatus::kTaken;
}

const WorldDefinition& rg_world() {
  static const WorldDefinition definition = define_world<RgRules>({
      .name = "rg",
      // 2: the attack draws have a stream of their own, so every policy of a seed meets the same
      // layouts (docs/algorithms.md, "Seeds"); version 1's runs differ after the first attack.
      .version = 2,
      .objectives = {"resources", "enemy"},
      .title = "Resource Gathering: bring gold and gems home past the enemies",
      .map_symbols = "GDE",
      .start_symbol = 'H',
      .check = ResourceLayout::problem,
      .look = {.home_pad = true},
      // No objective counts time: with gamma 1, circling forever would cost nothing, and an
      // optimistic learner could settle on it (docs/algorithms.md).
      .default_gamma = 0.95,
      .paper_programme = true,
      // Pursuing enemies (--pursuit on, docs/physics.md "Pursuing enemies"): within 2.5 m of its
      // post an enemy comes at the agent at half the agent's top speed.
      .pursuit = {.kind = ItemKind::kEnemy, .zone = 2.5, .speed = 2.0},
      .sloped_map = "slopes/rg-hill",
  });
  return definition;
}

}  // namespace rpb
