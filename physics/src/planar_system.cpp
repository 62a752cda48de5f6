// The system of discs of planar_system.h.
#include "rpb/physics/planar_system.h"

#include <algorithm>
#include <cmath>

#include "planar_geometry.h"

namespace rpb::physics {
using internal::add;
using internal::corner;
using internal::dot;
using internal::Hit;
using internal::integrate;
using internal::kSkin;
using internal::sweep_boxes;
using internal::touch_box;

int PlanarSystem::add_body(const DiscSettings& settings, Vec2 position) {
  bodies_.push_back({.settings = settings, .position = position, .velocity = {}});
  contacts_.push_back(0);
  return size() - 1;
}

int PlanarSystem::advance(std::span<const Vec2> forces, double seconds, std::span<const Vec2> currents) {
  const std::size_t n = bodies_.size();
  accel_.resize(n);
  shift_.resize(n);
  contacts_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const DiscSettings& s = bodies_[i].settings;
    const Vec2 f = i < forces.size() ? forces[i] : Vec2{};
    const Vec2 c = i < currents.size() ? currents[i] : Vec2{};
    // Friction acts on the velocity relative to the floor's drift: dv/dt = F/m + k c - k v.
    accel_[i] = {f.x / s.mass + s.friction * c.x, f.y / s.mass + s.friction * c.y};
  }
  const int cap = kMaxContactsPerAdvance * static_cast<int>(n);
  int events = 0;
  double left = seconds;
  while (left > 0) {
    for (std::size_t i = 0; i < n; ++i)
      shift_[i] = integrate(bodies_[i].velocity, accel_[i], bodies_[i].settings.friction, left).displacement;
    Hit best;
    int who = -1, other = -1;
    for (std::size_t i = 0; i < n; ++i) {
      if (shift_[i] == Vec2{}) continue;
      Hit hit = best;
      sweep_boxes(boxes_, bodies_[i].position, shift_[i], bodies_[i].settings.radius, hit);
      if (hit.t < best.t) best = hit, who = static_cast<int>(i), other = -1;
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        // The relative chord of i seen from j against the circle of both radii around j.
        Hit hit = best;
        corner(bodies_[i].position, add(shift_[i], shift_[j], -1), bodies_[j].position,
               bodies_[i].settings.radius + bodies_[j].settings.radius, hit);
        if (hit.t < best.t) best = hit, who = static_cast<int>(i), other = static_cast<int>(j);
      }
    if (who < 0) {
      for (std::size_t i = 0; i < n; ++i) {
        DiscBody& b = bodies_[i];
        b.velocity = integrate(b.velocity, accel_[i], b.settings.friction, left).velocity;
        b.position = add(b.position, shift_[i]);
      }
      break;
    }
    const double elapsed = best.t * left;
    for (std::size_t i = 0; i < n; ++i) {
      DiscBody& b = bodies_[i];
      b.velocity = integrate(b.velocity, accel_[i], b.settings.friction, elapsed).velocity;
      b.position = add(b.position, shift_[i], best.t);
    }
    const Vec2 normal = best.normal;
    DiscBody& w = bodies_[static_cast<std::size_t>(who)];
    Vec2& aw = accel_[static_cast<std::size_t>(who)];
    if (other < 0) {  // a box: as PlanarDisc
      touch_box(w.position, w.velocity, aw, normal, w.settings.restitution);
    } else {  // two discs; `normal` points from `other` to `who`
      DiscBody& o = bodies_[static_cast<std::size_t>(other)];
      Vec2& ao = accel_[static_cast<std::size_t>(other)];
      w.position = add(w.position, normal, kSkin);
      o.position = add(o.position, normal, -kSkin);
      const double mw = w.settings.mass, mo = o.settings.mass;
      const double vr = dot(w.velocity, normal) - dot(o.velocity, normal);
      if (vr < 0) {
        const double e = -vr < kRestingSpeed ? 0.0 : std::min(w.settings.restitution, o.settings.restitution);
        const double impulse = -(1 + e) * vr / (1 / mw + 1 / mo);
        w.velocity = add(w.velocity, normal, impulse / mw);
        o.velocity = add(o.velocity, normal, -impulse / mo);
      }
      const double anw = dot(aw, normal), ano = dot(ao, normal);
      if (anw < ano) {  // pressing together: the push moves both
        const double common = (mw * anw + mo * ano) / (mw + mo);
        aw = add(aw, normal, common - anw);
        ao = add(ao, normal, common - ano);
      }
      ++contacts_[static_cast<std::size_t>(other)];
    }
    ++contacts_[static_cast<std::size_t>(who)];
    left -= elapsed;
    if (++events >= cap) break;
  }
  for (std::size_t i = 0; i < n; ++i) {
    DiscBody& b = bodies_[i];
    const Vec2 f = i < forces.size() ? forces[i] : Vec2{};
    const Vec2 c = i < currents.size() ? currents[i] : Vec2{};
    if (f == Vec2{} && c == Vec2{} && std::hypot(b.velocity.x, b.velocity.y) < kSleepSpeed) b.velocity = {};
  }
  return events;
}

}  // namespace rpb::physics
