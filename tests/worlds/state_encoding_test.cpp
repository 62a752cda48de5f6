// The two state encodings: the paper's tuples and the Markov-complete ones.
#include <gtest/gtest.h>

#include "rpb/worlds/map_file.h"
#include "rpb/worlds/rg.h"
#include "rpb/worlds/sar.h"
#include "rpb/worlds/world.h"

namespace rpb {
namespace {

TEST(StateEncodings, ThePaperTuplesHaveTheirOwnStateCounts) {
  auto count = [](const char* world, StateEncoding e) {
    return make_world({.name = world, .backend = Backend::kGrid, .state = e})->spec().state_count;
  };
  EXPECT_EQ(count("sar", StateEncoding::kPaper), 81 * 8);        // <X, Y, F, O, H>
  EXPECT_EQ(count("sar", StateEncoding::kMarkov), 81 * 8 * 16);  // and the four victims' flags
  EXPECT_EQ(count("rg", StateEncoding::kPaper), 25 * 8);         // <X, Y, G, Gem, E>
  EXPECT_EQ(count("rg", StateEncoding::kMarkov), 25 * 32);       // and the two carried flags
  EXPECT_EQ(count("dst", StateEncoding::kPaper), count("dst", StateEncoding::kMarkov));
}

TEST(StateEncodings, PaperStatesForgetWhatIsCarriedAndWhoWaits) {
  // RG: the same move from the home row before and after taking the gold.
  const Layout rg = canonical_layout("rg");
  std::size_t gold = 0;
  while (rg.items[gold].kind != ItemKind::kGold) ++gold;
  const int home = rg.start, west = home - 1;
  for (StateEncoding e : {StateEncoding::kPaper, StateEncoding::kMarkov}) {
    const RgRules::Model model = RgRules::model(rg, e);
    Rng rng(0);
    WorldChance chance(rng);
    RgRules::State state = RgRules::begin(model, rng);
    const int before = RgRules::step(model, state, {.from = home, .cell = west}, 1, chance).state;
    RgRules::step(model, state,
                  {.from = west, .cell = rg.items[gold].cell, .touched = std::uint64_t{1} << gold}, 2,
                  chance);
    const int after = RgRules::step(model, state, {.from = home, .cell = west}, 3, chance).state;
    if (e == StateEncoding::kPaper) {
      EXPECT_EQ(before, west * 8);  // <X, Y, G, Gem, E> with no flag set
      EXPECT_EQ(after, before);
    } else {
      EXPECT_EQ(after, before + 2);  // carrying the gold
    }
  }
  // SAR: the same bump before and after a rescue.
  const Layout sar = canonical_layout("sar");
  std::size_t victim = 0;
  while (sar.items[victim].kind != ItemKind::kVictim) ++victim;
  for (StateEncoding e : {StateEncoding::kPaper, StateEncoding::kMarkov}) {
    const SarRules::Model model = SarRules::model(sar, e);
    Rng rng(0);
    WorldChance chance(rng);
    SarRules::State state = SarRules::begin(model, rng);
    const int c = sar.items[victim].cell;
    const int before = SarRules::step(model, state, {.from = sar.start, .cell = sar.start}, 1, chance).state;
    SarRules::step(model, state, {.from = c, .cell = c, .touched = std::uint64_t{1} << victim}, 2, chance);
    const int after = SarRules::step(model, state, {.from = sar.start, .cell = sar.start}, 3, chance).state;
    if (e == StateEncoding::kPaper) {
      EXPECT_EQ(before, sar.start * 8 + 2);  // <X, Y, F = 0, O = 1 (blocked), H = 0>
      EXPECT_EQ(after, before);
    } else {
      EXPECT_NE(after, before);  // one victim fewer waiting
    }
  }
}

}  // namespace
}  // namespace rpb
