// A scenario read through an installed rpb (rpb::runs), then played: dst-still.json is Deep Sea
// Treasure in the force dynamics with no thrust, so a step east leaves the agent at the start,
// costing a time step and finding no treasure ("reward -1 0"). Then a run set of that scenario
// is checked (the paper's schedule of DST: 9 preferences, docs/experiments.md), and a scenario with a thrust
// below 0 is refused with its file and line.
#include <iostream>
#include <stdexcept>

#include "rpb/runs/run_config.h"
#include "rpb/runs/scenario.h"

int main() {
  const rpb::Scenario scenario = rpb::read_scenario(SCENARIO);
  std::cout << "world " << scenario.world.world << " dynamics " << scenario.world.dynamics << " seed "
            << scenario.seed.value_or(0) << "\n";
  const auto world = rpb::make_world(rpb::world_options(scenario.world));
  world->reset(*scenario.seed);
  const rpb::StepResult step = world->step(rpb::kEast);
  std::cout << "reward " << step.reward[0] << " " << step.reward[1] << "\n";

  rpb::RunArgs run;
  run.world = scenario.world;
  run.prefs = "paper";
  const rpb::CheckedRun checked = rpb::checked_run_config(run);
  std::cout << "preferences " << checked.config.preferences.size() << "\n";

  try {
    rpb::parse_scenario(
        "{\n  \"world\": \"dst\",\n  \"dynamics\": \"force\",\n  \"physics\": {\"thrust\": -1}\n}\n",
        "bad.json");
  } catch (const std::exception& e) {
    std::cout << e.what() << "\n";
  }
}
