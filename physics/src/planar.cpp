// The closed-form disc of planar.h.
#include "rpb/physics/planar.h"

#include "planar_geometry.h"

namespace rpb::physics {
using internal::add;
using internal::corner;
using internal::dot;
using internal::face;
using internal::Hit;
using internal::integrate;
using internal::kSkin;
using internal::Motion;

int PlanarDisc::advance(Vec2 force, double seconds, Vec2 current) {
  const double k = settings_.friction, r = settings_.radius;
  // Friction acts on the velocity relative to the floor's drift: dv/dt = F/m + k c - k v.
  Vec2 a{force.x / settings_.mass + k * current.x, force.y / settings_.mass + k * current.y};
  int contacts = 0;
  double left = seconds;
  while (left > 0) {
    const Motion m = integrate(velocity_, a, k, left);
    Hit hit;
    for (const Box2& b : boxes_) {
      face(position_, m.displacement, 0, b.min_x - r, -1, b.min_y, b.max_y, hit);
      face(position_, m.displacement, 0, b.max_x + r, 1, b.min_y, b.max_y, hit);
      face(position_, m.displacement, 1, b.min_y - r, -1, b.min_x, b.max_x, hit);
      face(position_, m.displacement, 1, b.max_y + r, 1, b.min_x, b.max_x, hit);
      corner(position_, m.displacement, {b.min_x, b.min_y}, r, hit);
      corner(position_, m.displacement, {b.max_x, b.min_y}, r, hit);
      corner(position_, m.displacement, {b.min_x, b.max_y}, r, hit);
      corner(position_, m.displacement, {b.max_x, b.max_y}, r, hit);
    }
    if (hit.t > 1) {
      position_ = add(position_, m.displacement);
      velocity_ = m.velocity;
      break;
    }
    // The chord reaches the contact at fraction t of the sweep: taken as fraction t of the time.
    const double elapsed = hit.t * left;
    velocity_ = integrate(velocity_, a, k, elapsed).velocity;
    position_ = add(add(position_, m.displacement, hit.t), hit.normal, kSkin);
    const double vn = dot(velocity_, hit.normal);
    if (vn < 0) velocity_ = add(velocity_, hit.normal, -(1 + settings_.restitution) * vn);
    const double an = dot(a, hit.normal);
    if (an < 0) a = add(a, hit.normal, -an);  // the contact's reaction
    left -= elapsed;
    if (++contacts >= kMaxContactsPerAdvance) break;
  }
  return contacts;
}

}  // namespace rpb::physics
