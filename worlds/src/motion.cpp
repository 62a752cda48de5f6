#include "motion.h"

#include <algorithm>
#include <cmath>

namespace rpb {

namespace {

// The longest patrol cycle (actions) that GridMotion keeps as a table; a longer one (a long path
// or a slow period) is computed at each move.
constexpr std::int64_t kPatrolTableCells = 1024;

}  // namespace

void GridMotion::load(const Layout& layout) {
  layout_ = &layout;
  std::vector<std::uint64_t> fixed(static_cast<std::size_t>(layout.cell_count()), 0);
  patrols_.clear();
  for (std::size_t i = 0; i < layout.items.size(); ++i) {
    const Item& item = layout.items[i];
    if (!item.moves()) {
      fixed[static_cast<std::size_t>(item.cell)] |= std::uint64_t{1} << i;
      continue;
    }
    const std::int64_t cycle =
        std::int64_t{item.period} * 2 * (static_cast<std::int64_t>(item.path.size()) - 1);
    const int length = cycle <= kPatrolTableCells ? static_cast<int>(cycle) : 0;
    patrols_.push_back(static_cast<int>(i));
    patrols_.push_back(length);
    for (int t = 0; t < length; ++t) patrols_.push_back(item_cell_at(item, t));
  }
  moves_.assign(static_cast<std::size_t>(layout.cell_count()) * kActionCount, {});
  for (int c = 0; c < layout.cell_count(); ++c) {
    for (int a = 0; a < kActionCount; ++a) {
      const int to = grid_move(layout, c, a, 0).cell;
      moves_[static_cast<std::size_t>(c) * kActionCount + static_cast<std::size_t>(a)] = {
          .fixed = fixed[static_cast<std::size_t>(to)], .cell = to};
    }
  }
}

void GridMotion::place(int cell, std::int64_t) { cell_ = cell; }

Move GridMotion::move(int action, std::int64_t step, const TickObserver* observer) {
  // grid_move, from the cache: the cell never depends on time, fixed items never move.
  const int from = cell_;
  const Next& next = moves_[static_cast<std::size_t>(from) * kActionCount + static_cast<std::size_t>(action)];
  cell_ = next.cell;
  if (observer) (*observer)(1.0, agent_position());
  std::uint64_t touched = next.fixed;
  const auto t = static_cast<std::uint64_t>(step + 1);
  for (std::size_t k = 0; k < patrols_.size();) {
    const int item = patrols_[k];
    const auto length = static_cast<std::uint64_t>(patrols_[k + 1]);
    const int at = length > 0 ? patrols_[k + 2 + t % length]
                              : item_cell_at(layout_->items[static_cast<std::size_t>(item)], step + 1);
    if (at == cell_) touched |= std::uint64_t{1} << item;
    k += 2 + length;
  }
  return {.from = from, .cell = cell_, .touched = touched};
}

namespace {

// Height of walls and obstacles, metres.
constexpr double kSolidHeight = 1.0;

physics::Vec3 at_height(Point p, double z) { return {p.x, p.y, z}; }

}  // namespace

void BulletMotion::load(const Layout& layout) {
  layout_ = &layout;
  const PhysicsSettings& s = settings_;
  scene_.emplace(physics::SceneSettings{.tick_seconds = s.action_seconds / s.ticks_per_action,
                                        .agent_radius = s.agent_radius,
                                        .agent_mass = s.agent_mass,
                                        .sensor_radius = s.sensor_radius});
  // The outer wall: four slabs one cell thick around the grid.
  const double w = layout.cols, h = layout.rows, z = kSolidHeight / 2;
  const double cx = (w - 1) / 2, cy = (h - 1) / 2;
  scene_->add_solid_box({cx, h, z}, {w / 2 + 1, 0.5, z});
  scene_->add_solid_box({cx, -1, z}, {w / 2 + 1, 0.5, z});
  scene_->add_solid_box({w, cy, z}, {0.5, h / 2, z});
  scene_->add_solid_box({-1, cy, z}, {0.5, h / 2, z});
  for (int c = 0; c < layout.cell_count(); ++c)
    if (layout.is_solid(c)) scene_->add_solid_box(at_height(cell_center(layout, c), z), {0.5, 0.5, z});
  moving_.clear();
  for (std::size_t i = 0; i < layout.items.size(); ++i) {
    const Item& item = layout.items[i];
    scene_->add_sensor(at_height(cell_center(layout, item.cell), s.agent_radius), item.moves());
    if (item.moves()) moving_.push_back(static_cast<int>(i));
  }
}

void BulletMotion::move_hazards(double time) {
  for (const int i : moving_) {
    const Point p = item_position_at(*layout_, layout_->items[static_cast<std::size_t>(i)], time);
    scene_->move_sensor(i, at_height(p, settings_.agent_radius));
  }
}

void BulletMotion::place(int cell, std::int64_t step) {
  cell_ = cell;
  scene_->place_agent(at_height(cell_center(*layout_, cell), settings_.agent_radius));
  move_hazards(static_cast<double>(step));
}

Move BulletMotion::move(int action, std::int64_t step, const TickObserver* observer) {
  static constexpr double kDirection[kActionCount][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  const int from = cell_;
  const Point origin = cell_center(*layout_, from);
  const Point target{origin.x + kDirection[action][0], origin.y + kDirection[action][1]};
  const int ticks = settings_.ticks_per_action;
  const double dt = settings_.action_seconds / ticks;
  const double max_speed = settings_.max_speed_factor / settings_.action_seconds;
  std::uint64_t initial = 0, during = 0;
  for (int i = 0; i < ticks; ++i) {
    move_hazards(static_cast<double>(step) + static_cast<double>(i) / ticks);
    const physics::Vec3 p = scene_->agent_position();
    const double remaining = (ticks - i) * dt;
    double vx = (target.x - p.x) / remaining, vy = (target.y - p.y) / remaining;
    const double speed = std::hypot(vx, vy);
    if (speed > max_speed) vx *= max_speed / speed, vy *= max_speed / speed;
    scene_->set_agent_velocity({vx, vy, 0});
    const std::uint64_t contacts = scene_->step().sensors;
    (i == 0 ? initial : during) |= contacts;
    if (observer) (*observer)(static_cast<double>(i + 1) / ticks, agent_position());
  }
  move_hazards(static_cast<double>(step + 1));
  const std::uint64_t final_contacts = scene_->touching().sensors;
  cell_ = cell_at(*layout_, agent_position());
  return {.from = from, .cell = cell_, .touched = final_contacts | (during & ~initial)};
}

Point BulletMotion::agent_position() const {
  const physics::Vec3 p = scene_->agent_position();
  return {p.x, p.y};
}

}  // namespace rpb

namespace rpb {

namespace {

// How far walls and obstacles reach below the lowest floor, metres.
constexpr double kWallDepth = 0.5;
// The floor's surface: friction 1 and no rolling friction, so that a contact takes the moving
// body's own (Bullet combines friction f0 f1 and rolling friction r0 f1 + f0 r1); the agent has none
// (it slides; its drag is its friction, docs/physics.md), debris have their grip. No rebound.
constexpr physics::Material kFloor{.friction = 1.0, .rolling_friction = 0.0, .restitution = 0.0};
// Walls, obstacles and pursuers rebound fully and have no friction, so that a contact's
// restitution is the moving body's own (Bullet multiplies the two).
constexpr physics::Material kWall{.friction = 0.0, .rolling_friction = 0.0, .restitution = 1.0};

}  // namespace

physics::Material ForceMotion::agent_material() const {
  return {.friction = 0.0, .rolling_friction = 0.0, .restitution = settings_.force.restitution};
}

physics::BallSettings ForceMotion::debris_ball(const Debris& d) const {
  return {
      .radius = d.radius,
      .mass = d.mass,
      .material = {.friction = d.grip, .rolling_friction = d.rolling_friction, .restitution = d.restitution},
      .drag = d.friction};
}

namespace {

// Whether the agent needs continuous collision detection (docs/physics.md, "Force dynamics"): when
// one step at the terminal speed of its strongest thrust (with the magnitude noise, the current at
// the deepest row and the pull of the steepest slope) could carry it farther than its diameter.
// Below that, the deepest a step sinks it into a wall or obstacle (one cell, 1 m thick) leaves its
// centre on the near side of the wall's middle, and the contact pushes it back out; above, it
// could come out on the far side.
bool needs_continuous(const PhysicsSettings& s, const Layout& layout) {
  const ForceSettings& f = s.force;
  if (f.continuous || !(f.friction > 0)) return true;
  const double thruster = *std::max_element(f.thruster.begin(), f.thruster.end());
  double sine = 0;
  for (const Floor& floor : layout.floor) {
    const double rise = std::hypot(floor.rise_x, floor.rise_y);
    sine = std::max(sine, rise / std::hypot(1.0, rise));
  }
  const double speed = f.thrust * (1 + f.magnitude_noise) * thruster / (s.agent_mass * f.friction) +
                       f.gravity * sine / f.friction + std::abs(f.current_per_depth) * layout.rows;
  const double h = s.action_seconds / (s.ticks_per_action * f.steps_per_tick);
  return speed * h > 2 * s.agent_radius;
}

}  // namespace

void ForceMotion::set_physics(const PhysicsSettings& settings) {
  settings_ = settings;
  if (!scene_) return;
  scene_->set_agent(settings.agent_mass, agent_material(), settings.force.friction);
  scene_->set_agent_continuous(needs_continuous(settings, *layout_));
  const std::vector<Debris>& debris = settings.force.debris;
  for (std::size_t i = 0; i < debris.size(); ++i)
    scene_->set_ball(static_cast<int>(i), debris_ball(debris[i]));
}

void ForceMotion::load(const Layout& layout) {
  layout_ = &layout;
  const PhysicsSettings& s = settings_;
  const ForceSettings& f = s.force;
  scene_.emplace(
      physics::SceneSettings{.tick_seconds = s.action_seconds / (s.ticks_per_action * f.steps_per_tick),
                             .agent_radius = s.agent_radius,
                             .agent_mass = s.agent_mass,
                             .sensor_radius = s.sensor_radius,
                             .free_agent = true,
                             .gravity = f.gravity,
                             .agent_material = agent_material(),
                             .agent_drag = f.friction,
                             .continuous = needs_continuous(s, layout)});
  // The floor, the outer wall (four slabs one cell thick, as the servo scene) and the solid cells,
  // reaching from below the lowest floor to a metre above the highest.
  const auto [low, high] = add_floor(layout);
  const double w = layout.cols, h = layout.rows, z = (low + high) / 2, half = (high - low) / 2;
  const double cx = (w - 1) / 2, cy = (h - 1) / 2;
  scene_->add_solid_box({cx, h, z}, {w / 2 + 1, 0.5, half}, kWall);
  scene_->add_solid_box({cx, -1, z}, {w / 2 + 1, 0.5, half}, kWall);
  scene_->add_solid_box({w, cy, z}, {0.5, h / 2, half}, kWall);
  scene_->add_solid_box({-1, cy, z}, {0.5, h / 2, half}, kWall);
  for (int c = 0; c < layout.cell_count(); ++c) {
    if (!layout.is_solid(c)) continue;
    const Point p = cell_center(layout, c);
    scene_->add_solid_box({p.x, p.y, z}, {0.5, 0.5, half}, kWall);
  }
  centres_.clear();
  for (const Item& item : layout.items) centres_.push_back(cell_center(layout, item.cell));
  // Balls: the debris first, then the pursuers.
  for (const Debris& d : f.debris) scene_->add_ball(debris_ball(d));
  slot_.clear();
  pursuer_items_.clear();
  pursuer_balls_ = 0;
  if (f.pursuit.zone > 0) {
    slot_.assign(layout.items.size(), -1);
    for (std::size_t i = 0; i < layout.items.size(); ++i) {
      if (layout.items[i].kind != f.pursuit.kind) continue;
      slot_[i] = static_cast<int>(pursuer_items_.size());
      pursuer_items_.push_back(static_cast<int>(i));
      const int ball =
          scene_->add_ball({.radius = s.sensor_radius, .mass = f.pursuit.mass, .material = kWall});
      pursuer_balls_ |= std::uint64_t{1} << ball;
    }
  }
  chase_.assign(pursuer_items_.size(), {});
}

std::pair<double, double> ForceMotion::add_floor(const Layout& layout) {
  if (layout.floor.empty()) {
    scene_->add_floor_plane(0.0, kFloor);
    return {-kWallDepth, 1.0};
  }
  // Each cell's plane as two triangles over its square, and upright faces where two neighbours'
  // planes part along their common edge (a step up or down).
  std::vector<physics::Vec3> vertices;
  std::vector<int> indices;
  auto corner = [&](int cell, double dx, double dy) {
    const Point c = cell_center(layout, cell);
    const Floor& f = layout.floor[static_cast<std::size_t>(cell)];
    return physics::Vec3{c.x + dx, c.y + dy, f.height + f.rise_x * dx + f.rise_y * dy};
  };
  auto quad = [&](physics::Vec3 a, physics::Vec3 b, physics::Vec3 c, physics::Vec3 d) {
    const int first = static_cast<int>(vertices.size());
    vertices.insert(vertices.end(), {a, b, c, d});
    indices.insert(indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
  };
  double low = 0.0, high = 0.0;
  for (int cell = 0; cell < layout.cell_count(); ++cell) {
    const physics::Vec3 sw = corner(cell, -0.5, -0.5), se = corner(cell, 0.5, -0.5);
    const physics::Vec3 ne = corner(cell, 0.5, 0.5), nw = corner(cell, -0.5, 0.5);
    quad(sw, se, ne, nw);
    for (const physics::Vec3& v : {sw, se, ne, nw}) low = std::min(low, v.z), high = std::max(high, v.z);
    // The east and north neighbours' edges (the west and south ones are theirs to draw).
    const int east = neighbour(layout, cell, kEast), north = neighbour(layout, cell, kNorth);
    if (east >= 0) {
      const physics::Vec3 a = corner(east, -0.5, -0.5), b = corner(east, -0.5, 0.5);
      if (a.z != se.z || b.z != ne.z) quad(se, a, b, ne);
    }
    if (north >= 0) {
      const physics::Vec3 a = corner(north, -0.5, -0.5), b = corner(north, 0.5, -0.5);
      if (a.z != nw.z || b.z != ne.z) quad(nw, ne, b, a);
    }
  }
  scene_->add_floor_mesh(vertices, indices, kFloor);
  return {low - kWallDepth, high + 1.0};
}

double ForceMotion::rest_height(Point p, double radius) const {
  // A sphere resting on a plane of gradient (gx, gy) has its centre r along the plane's normal
  // above the contact: r sqrt(1 + gx^2 + gy^2) above the plane at its own x, y.
  if (layout_->floor.empty()) return radius;
  const Floor& f = layout_->floor[static_cast<std::size_t>(cell_at(*layout_, p))];
  return floor_height(*layout_, p) + radius * std::sqrt(1 + f.rise_x * f.rise_x + f.rise_y * f.rise_y);
}

void ForceMotion::pursue(double time, double dt) {
  const Pursuit& p = settings_.force.pursuit;
  const int first = static_cast<int>(settings_.force.debris.size());
  for (std::size_t j = 0; j < chase_.size(); ++j) {
    const Item& item = layout_->items[static_cast<std::size_t>(pursuer_items_[j])];
    const Point post = item_position_at(*layout_, item, time);
    const bool inside = std::hypot(agent_.x - post.x, agent_.y - post.y) <= p.zone;
    const Point target = inside ? agent_ : post;
    const Point at = chase_[j];
    const double dx = target.x - at.x, dy = target.y - at.y, gap = std::hypot(dx, dy);
    // At the speed, or slower on the last step so as to stop on the target (a post, or the agent's
    // centre, which the agent's body keeps it from: it stops at the agent's surface).
    const double speed = gap > 0 ? std::min(p.speed, gap / dt) / gap : 0.0;
    scene_->set_ball_horizontal_velocity(first + static_cast<int>(j), dx * speed, dy * speed);
  }
}

void ForceMotion::read_back(bool turns) {
  const physics::Vec3 a = scene_->agent_position();
  agent_ = {a.x, a.y};
  for (std::size_t i = 0; i < debris_ball_.size(); ++i) {
    const physics::Vec3 p = scene_->ball_position(debris_ball_[i]);
    debris_[i].at = {p.x, p.y};
    if (turns) debris_[i].turn = scene_->ball(debris_ball_[i]).orientation;
  }
  const int first = static_cast<int>(settings_.force.debris.size());
  for (std::size_t j = 0; j < chase_.size(); ++j) {
    const physics::Vec3 p = scene_->ball_position(first + static_cast<int>(j));
    chase_[j] = {p.x, p.y};
  }
}

void ForceMotion::place(int cell, std::int64_t step) {
  cell_ = cell;
  const Point p = cell_center(*layout_, cell);
  scene_->place_agent({p.x, p.y, rest_height(p, settings_.agent_radius)});
  if (step == 0) {
    const std::vector<Debris>& debris = settings_.force.debris;
    debris_.clear();
    debris_ball_.clear();
    for (std::size_t i = 0; i < debris.size(); ++i) {
      const Debris& d = debris[i];
      const bool inside = d.row >= 0 && d.row < layout_->rows && d.col >= 0 && d.col < layout_->cols;
      const int home = inside ? layout_->cell(d.row, d.col) : -1;
      const bool present = inside && !layout_->is_solid(home) && home != cell;
      const Point at = present ? cell_center(*layout_, home) : Point{};
      scene_->place_ball(static_cast<int>(i), {at.x, at.y, present ? rest_height(at, d.radius) : 0.0},
                         present);
      if (!present) continue;
      debris_.push_back({.at = at, .radius = d.radius});
      debris_ball_.push_back(static_cast<int>(i));
    }
    const int first = static_cast<int>(debris.size());
    for (std::size_t j = 0; j < chase_.size(); ++j) {
      const Item& item = layout_->items[static_cast<std::size_t>(pursuer_items_[j])];
      chase_[j] = item_position_at(*layout_, item, 0.0);
      scene_->place_ball(first + static_cast<int>(j),
                         {chase_[j].x, chase_[j].y, rest_height(chase_[j], settings_.sensor_radius)});
    }
  }
  agent_ = p;
}

double ForceMotion::current_at(double y) const {
  // The current flows east, its speed growing with the depth below the top row's centre.
  const double depth = std::max(0.0, static_cast<double>(layout_->rows - 1) - y);
  return settings_.force.current_per_depth * depth;
}

int ForceMotion::velocity_class() const {
  if (!settings_.force.velocity_state) return 0;
  const physics::Vec3 v = scene_->agent_velocity();
  if (std::hypot(v.x, v.y) < settings_.force.still_speed) return 0;
  if (std::abs(v.x) >= std::abs(v.y)) return v.x > 0 ? 1 + kEast : 1 + kWest;
  return v.y > 0 ? 1 + kNorth : 1 + kSouth;
}

std::uint64_t ForceMotion::overlaps(double time) const {
  const double reach = settings_.agent_radius + settings_.sensor_radius;
  std::uint64_t mask = 0;
  for (std::size_t i = 0; i < centres_.size(); ++i) {
    const Item& item = layout_->items[i];
    if (!slot_.empty() && slot_[i] >= 0) continue;
    const Point p = item.moves() ? item_position_at(*layout_, item, time) : centres_[i];
    const double dx = agent_.x - p.x, dy = agent_.y - p.y;
    if (dx * dx + dy * dy < reach * reach) mask |= std::uint64_t{1} << i;
  }
  return mask;
}

Move ForceMotion::move(int action, std::int64_t step, const TickObserver* observer) {
  static constexpr double kAngle[kActionCount] = {0.0, 3.141592653589793, 1.5707963267948966,
                                                  -1.5707963267948966};
  const ForceSettings& f = settings_.force;
  // Two draws per action, always in this order: the direction error, then the magnitude error.
  const double angle = kAngle[action] + f.direction_noise * (2 * noise_.uniform() - 1);
  const double thrust = f.thrust * f.thruster[static_cast<std::size_t>(action)] *
                        (1 + f.magnitude_noise * (2 * noise_.uniform() - 1));
  const double fx = thrust * std::cos(angle), fy = thrust * std::sin(angle);
  const int from = cell_;
  const int ticks = settings_.ticks_per_action;
  const int steps = ticks * f.steps_per_tick;
  const double dt = settings_.action_seconds / steps;
  const double drag = settings_.agent_mass * f.friction;  // N per m/s of velocity relative to the water
  const std::uint64_t initial = overlaps(static_cast<double>(step));
  std::uint64_t during = 0, caught = 0;
  bool collided = false;
  // The poses are read back at each tick's end, and after every step where the next one needs
  // them: the current where each body is, the pursuers' chase.
  const bool every_step = f.current_per_depth != 0 || !chase_.empty();
  for (int i = 0; i < steps; ++i) {
    // The water's drag -m k (v - c) is Bullet's damping -m k v plus the force m k c.
    scene_->set_agent_force({fx + drag * current_at(agent_.y), fy, 0});
    if (f.current_per_depth != 0)
      for (std::size_t d = 0; d < debris_ball_.size(); ++d) {
        const Debris& body = f.debris[static_cast<std::size_t>(debris_ball_[d])];
        scene_->set_ball_force(debris_ball_[d],
                               {body.mass * body.friction * current_at(debris_[d].at.y), 0, 0});
      }
    if (!chase_.empty()) pursue(static_cast<double>(step) + static_cast<double>(i + 1) / steps, dt);
    // Bullet finds contacts at a step's starting poses: the action's contacts are those at the
    // start of each of its steps (the end of the last one is the next action's start).
    const physics::Contacts contacts = scene_->step();
    collided |= contacts.solid || (contacts.balls & ~pursuer_balls_) != 0;
    caught |= contacts.balls & pursuer_balls_;
    const bool tick_ends = (i + 1) % f.steps_per_tick == 0;
    if (tick_ends || every_step) read_back(tick_ends && !debris_ball_.empty());
    if (!tick_ends) continue;
    const int tick = (i + 1) / f.steps_per_tick;
    if (tick < ticks) during |= overlaps(static_cast<double>(step) + static_cast<double>(tick) / ticks);
    if (observer) (*observer)(static_cast<double>(tick) / ticks, agent_);
  }
  std::uint64_t touched = overlaps(static_cast<double>(step + 1)) | (during & ~initial);
  for (std::size_t j = 0; j < pursuer_items_.size(); ++j) {
    const int ball = static_cast<int>(f.debris.size() + j);
    if (caught & (std::uint64_t{1} << ball)) touched |= std::uint64_t{1} << pursuer_items_[j];
  }
  cell_ = cell_at(*layout_, agent_);
  return {.from = from, .cell = cell_, .touched = touched, .free = true, .collided = collided};
}

}  // namespace rpb
