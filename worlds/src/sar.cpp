#include "rpb/worlds/sar.h"

#include <fmt/format.h>

#include <bit>

#include "define_world.h"

namespace rpb {

SarRules::Model SarRules::model(const Layout& layout, StateEncoding encoding) {
  Model m{.fires = items_of_kind(layout, ItemKind::kFire), .markov = encoding == StateEncoding::kMarkov};
  for (std::size_t i = 0; i < layout.items.size(); ++i)
    if (layout.items[i].kind == ItemKind::kVictim) m.victims.push_back(static_cast<int>(i));
  return m;
}

WorldSpec SarRules::spec(const Model& m, const Layout& layout) {
  WorldSpec spec{
      .state_count = m.markov ? (layout.cell_count() * 8) << m.victims.size() : layout.cell_count() * 8,
      .step_limit = kStepLimit};
  spec.return_min = Vector{{kFirePenalty * kStepLimit, (-1.0 + kBumpPenalty) * kStepLimit}};
  spec.return_max = Vector{{0.0, -1.0}};
  // One action: fire 0 or kFirePenalty; time -1, or -1 + kBumpPenalty when blocked.
  spec.reward_min = Vector{{kFirePenalty, -1.0 + kBumpPenalty}};
  spec.reward_max = Vector{{0.0, -1.0}};
  return spec;
}

SarRules::State SarRules::begin(const Model& m, Rng& rng) {
  State s{.waiting = (1u << m.victims.size()) - 1u};
  for (std::size_t v = 0; v < m.victims.size(); ++v) s.death[v] = rng.between(kDeathMin, kDeathMax);
  return s;
}

int SarRules::start_state(const Model& m, const State& s, int cell) {
  return encode(m, s, cell, false, false, false);
}

void SarRules::describe(const Model& m, const State& s, std::vector<Body>& items) {
  for (std::size_t v = 0; v < m.victims.size(); ++v) {
    const unsigned bit = 1u << v;
    Body& body = items[static_cast<std::size_t>(m.victims[v])];
    body.status = (s.rescued & bit)   ? BodyStatus::kRescued
                  : (s.waiting & bit) ? BodyStatus::kPresent
                                      : BodyStatus::kDead;
    if (s.waiting & bit) body.deadline = s.death[v];
  }
}

const WorldDefinition& sar_world() {
  static const WorldDefinition definition = define_world<SarRules>({
      .name = "sar",
      .objectives = {"fire", "time"},
      .title = "Search and Rescue: rescue victims before they die, avoiding fire",
      .map_symbols = "FV",
      .check = [](const Layout& l) -> std::string {
        const int victims = std::popcount(items_of_kind(l, ItemKind::kVictim));
        if (victims < 1 || victims > SarRules::kMaxVictims)
          return fmt::format("{} victims; a sar map needs 1 to {}", victims, SarRules::kMaxVictims);
        return {};
      },
      .random_start = true,
      .paper_phi = 0.25,
      .paper_programme = true,
      // Rolling debris (--debris on, docs/physics.md "Rolling debris"): one beside the canonical
      // start, in the way west, and two on routes to the victims; heavier than the agent, rolling
      // with half its friction.
      .debris = {{.row = 4, .col = 3, .radius = 0.45, .mass = 2.0, .friction = 2.0},
                 {.row = 2, .col = 2, .radius = 0.45, .mass = 2.0, .friction = 2.0},
                 {.row = 6, .col = 7, .radius = 0.45, .mass = 2.0, .friction = 2.0}},
      .sloped_map = "slopes/sar-ramp",
  });
  return definition;
}

}  // namespace rpb
