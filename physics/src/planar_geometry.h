// Pieces of the closed-form planar motion shared by the disc (planar.h) and the system of discs
// (planar_system.h): the integration of v' = a - k v over a time, and the sweep of a chord against
// a box grown by a radius (faces and rounded corners), and a disc's contact with a box. Internal to the
// physics module.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "rpb/physics/planar.h"

namespace rpb::physics::internal {

// Distance the disc is left from a box after a contact, metres, so that the next sweep starts
// outside it.
inline constexpr double kSkin = 1e-9;
// Tolerance on "outside a face" for a sweep that starts at the skin, metres.
inline constexpr double kSlop = 1e-7;

inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline Vec2 add(Vec2 a, Vec2 b, double s = 1.0) { return {a.x + s * b.x, a.y + s * b.y}; }

// The motion over `t` seconds from velocity `v` under acceleration `a` and friction rate `k`.
struct Motion {
  Vec2 velocity;
  Vec2 displacement;
};

inline Motion integrate(Vec2 v, Vec2 a, double k, double t) {
  if (k == 0.0) return {add(v, a, t), {v.x * t + 0.5 * a.x * t * t, v.y * t + 0.5 * a.y * t * t}};
  const double decay = -std::expm1(-k * t);  // 1 - e^{-kt}, accurate for small kt
  const Vec2 terminal{a.x / k, a.y / k};
  return {{v.x * (1 - decay) + terminal.x * decay, v.y * (1 - decay) + terminal.y * decay},
          {terminal.x * t + (v.x - terminal.x) * decay / k, terminal.y * t + (v.y - terminal.y) * decay / k}};
}

struct Hit {
  double t = std::numeric_limits<double>::infinity();  // fraction of the sweep
  Vec2 normal;
};

// A face of the grown box: the sweep crosses the line coordinate `plane` of axis `axis` while
// the other coordinate lies in [lo, hi].
inline void face(Vec2 p, Vec2 d, int axis, double plane, double sign, double lo, double hi, Hit& best) {
  const double pa = axis == 0 ? p.x : p.y, da = axis == 0 ? d.x : d.y;
  const double pb = axis == 0 ? p.y : p.x, db = axis == 0 ? d.y : d.x;
  // Moving towards the face (against its outward normal `sign`) from outside it.
  if (!(da * sign < 0) || (pa - plane) * sign < -kSlop) return;
  const double t = std::max(0.0, (plane - pa) / da);
  if (t > 1 || t >= best.t) return;
  const double b = pb + t * db;
  if (b < lo || b > hi) return;
  best.t = t;
  best.normal = axis == 0 ? Vec2{sign, 0} : Vec2{0, sign};
}

// A rounded corner of the grown box: the circle of radius `r` around `c`.
inline void corner(Vec2 p, Vec2 d, Vec2 c, double r, Hit& best) {
  const Vec2 m{p.x - c.x, p.y - c.y};
  const double b = dot(m, d), cc = dot(m, m) - r * r, dd = dot(d, d);
  if (b >= 0 || cc < -kSlop || dd == 0) return;
  const double disc = b * b - dd * cc;
  if (disc < 0) return;
  const double t = std::max(0.0, (-b - std::sqrt(disc)) / dd);
  if (t > 1 || t >= best.t) return;
  const Vec2 at = add(p, d, t);
  const double len = std::hypot(at.x - c.x, at.y - c.y);
  if (len == 0) return;
  best.t = t;
  best.normal = {(at.x - c.x) / len, (at.y - c.y) / len};
}

// The earliest contact of the chord `d` from `p` of a disc of radius `r` with the boxes.
inline void sweep_boxes(const std::vector<Box2>& boxes, Vec2 p, Vec2 d, double r, Hit& hit) {
  for (const Box2& b : boxes) {
    face(p, d, 0, b.min_x - r, -1, b.min_y, b.max_y, hit);
    face(p, d, 0, b.max_x + r, 1, b.min_y, b.max_y, hit);
    face(p, d, 1, b.min_y - r, -1, b.min_x, b.max_x, hit);
    face(p, d, 1, b.max_y + r, 1, b.min_x, b.max_x, hit);
    corner(p, d, {b.min_x, b.min_y}, r, hit);
    corner(p, d, {b.max_x, b.min_y}, r, hit);
    corner(p, d, {b.min_x, b.max_y}, r, hit);
    corner(p, d, {b.max_x, b.max_y}, r, hit);
  }
}

// A disc at a box's face or corner with outward `normal`: set off it by kSkin, its velocity into
// the box reflected with `restitution`, its acceleration into the box taken by the box's reaction.
inline void touch_box(Vec2& position, Vec2& velocity, Vec2& accel, Vec2 normal, double restitution) {
  position = add(position, normal, kSkin);
  const double vn = dot(velocity, normal);
  if (vn < 0) velocity = add(velocity, normal, -(1 + restitution) * vn);
  const double an = dot(accel, normal);
  if (an < 0) accel = add(accel, normal, -an);
}

}  // namespace rpb::physics::internal
