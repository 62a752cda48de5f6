#include "rpb/worlds/rg3.h"

#include "define_world.h"

namespace rpb {

WorldSpec Rg3Rules::spec(const Model& m, const Layout& layout) {
  WorldSpec spec{.state_count = layout.cell_count() * 4, .step_limit = kStepLimit};
  spec.return_min = Vector{{-1.0, 0.0, 0.0}};
  spec.return_max = Vector{{0.0, m.resources.gold >= 0 ? 1.0 : 0.0, m.resources.gem >= 0 ? 1.0 : 0.0}};
  // One action: an attack, or a return home with what the layout holds.
  spec.reward_min = spec.return_min;
  spec.reward_max = spec.return_max;
  return spec;
}

void Rg3Rules::describe(const Model& m, const State& s, std::vector<Body>& items) {
  if (m.resources.gold >= 0 && s.gold)
    items[static_cast<std::size_t>(m.resources.gold)].status = BodyStatus::kTaken;
  if (m.resources.gem >= 0 && s.gem)
    items[static_cast<std::size_t>(m.resources.gem)].status = BodyStatus::kTaken;
}

const WorldDefinition& rg3_world() {
  static const WorldDefinition definition = define_world<Rg3Rules>({
      .name = "rg3",
      // 2: the attack draws have a stream of their own (docs/algorithms.md, "Seeds").
      .version = 2,
      .objectives = {"enemy", "gold", "gem"},
      .title = "Resource Gathering with three objectives, as MO-Gymnasium defines it",
      .map_symbols = "GDE",
      .start_symbol = 'H',
      .check = ResourceLayout::problem,
      .look = {.home_pad = true},
      .default_gamma = 0.95,  // as rg: no objective counts time
      // Nine preferences spread over the three-objective simplex (the paper's Table has two).
      .schedule = {{0.2, 0.4, 0.4},
                   {0.1, 0.8, 0.1},
                   {0.1, 0.1, 0.8},
                   {0.4, 0.3, 0.3},
                   {0.05, 0.6, 0.35},
                   {0.6, 0.2, 0.2},
                   {0.1, 0.45, 0.45},
                   {0.3, 0.1, 0.6},
                   {0.15, 0.7, 0.15}},
  });
  return definition;
}

}  // namespace rpb
