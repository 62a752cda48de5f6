// The episode loop that SQ-L and TLO share (internal to the learning module): act (epsilon-greedy
// when exploring), step, hand the transition to the learning rule, until the episode ends.
#pragma once

#include "rpb/learning/sql.h"

namespace rpb {

/// Runs one episode from `start`. `choose(s)` is the greedy action; `learn(s, a, result)` sees
/// every transition. With `explore`, each action is uniformly random with probability `epsilon`
/// (one draw per action, also when epsilon is 0, so that a seed's stream does not depend on it).
template <class Choose, class Learn>
Episode episode_loop(World& world, int start, int actions, int objectives, bool explore, double epsilon,
                     Rng& rng, Choose choose, Learn learn) {
  Episode ep{.returns = Vector::Zero(objectives)};
  int s = start;
  for (;;) {
    const int a = (explore && rng.chance(epsilon))
                      ? static_cast<int>(rng.below(static_cast<std::uint32_t>(actions)))
                      : choose(s);
    const StepResult r = world.step(a);
    ep.returns += r.reward;
    ++ep.steps;
    learn(s, a, r);
    s = r.state;
    if (r.terminated || r.truncated) {
      ep.terminated = r.terminated;
      return ep;
    }
  }
}

}  // namespace rpb
