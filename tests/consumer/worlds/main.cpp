// Deep Sea Treasure on the Bullet backend, from an installed rpb: one step east from the start
// costs a time step and finds no treasure, so it prints "reward -1 0 terminated 0".
#include <iostream>

#include "rpb/worlds/world.h"

int main() {
  const auto world = rpb::make_world({.name = "dst", .backend = rpb::Backend::kBullet});
  world->reset(0);
  const rpb::StepResult step = world->step(rpb::kEast);
  std::cout << "reward " << step.reward[0] << " " << step.reward[1] << " terminated " << step.terminated
            << "\n";
}
