// The closed-form disc of planar.h.
#include "rpb/physics/planar.h"

#include "planar_geometry.h"

namespace rpb::physics {
using internal::add;
using internal::Hit;
using internal::integrate;
using internal::Motion;
using internal::sweep_boxes;
using internal::touch_box;

int PlanarDisc::advance(Vec2 force, double seconds, Vec2 current) {
  const double k = settings_.friction, r = settings_.radius;
  // Friction acts on the velocity relative to the floor's drift: dv/dt = F/m + k c - k v.
  Vec2 a{force.x / settings_.mass + k * current.x, force.y / settings_.mass + k * current.y};
  int contacts = 0;
  double left = seconds;
  while (left > 0) {
    const Motion m = integrate(velocity_, a, k, left);
    Hit hit;
    sweep_boxes(boxes_, position_, m.displacement, r, hit);
    if (hit.t > 1) {
      position_ = add(position_, m.displacement);
      velocity_ = m.velocity;
      break;
    }
    // The chord reaches the contact at fraction t of the sweep: taken as fraction t of the time.
    const double elapsed = hit.t * left;
    velocity_ = integrate(velocity_, a, k, elapsed).velocity;
    position_ = add(position_, m.displacement, hit.t);
    touch_box(position_, velocity_, a, hit.normal, settings_.restitution);
    left -= elapsed;
    if (++contacts >= kMaxContactsPerAdvance) break;
  }
  return contacts;
}

}  // namespace rpb::physics
