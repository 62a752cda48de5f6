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
    const std::uint64_t contacts = scene_->step();
    (i == 0 ? initial : during) |= contacts;
    if (observer) (*observer)(static_cast<double>(i + 1) / ticks, agent_position());
  }
  move_hazards(static_cast<double>(step + 1));
  const std::uint64_t final_contacts = scene_->touching();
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

physics::DiscSettings disc_settings(const PhysicsSettings& s) {
  return {.radius = s.agent_radius,
          .mass = s.agent_mass,
          .friction = s.force.friction,
          .restitution = s.force.restitution};
}

}  // namespace

ForceMotion::ForceMotion(const PhysicsSettings& settings)
    : settings_(settings), disc_(disc_settings(settings)) {}

void ForceMotion::set_physics(const PhysicsSettings& settings) {
  settings_ = settings;
  disc_.set_settings(disc_settings(settings));
}

void ForceMotion::load(const Layout& layout) {
  layout_ = &layout;
  // The outer wall as BulletMotion builds it (four slabs one cell thick), and the solid cells.
  const double w = layout.cols, h = layout.rows;
  std::vector<physics::Box2> boxes{{-1.5, -1.5, w + 0.5, -0.5},
                                   {-1.5, h - 0.5, w + 0.5, h + 0.5},
                                   {-1.5, -0.5, -0.5, h - 0.5},
                                   {w - 0.5, -0.5, w + 0.5, h - 0.5}};
  for (int c = 0; c < layout.cell_count(); ++c) {
    if (!layout.is_solid(c)) continue;
    const Point p = cell_center(layout, c);
    boxes.push_back({p.x - 0.5, p.y - 0.5, p.x + 0.5, p.y + 0.5});
  }
  system_.set_boxes(boxes);
  disc_.set_boxes(std::move(boxes));
  centres_.clear();
  moving_.clear();
  for (std::size_t i = 0; i < layout.items.size(); ++i) {
    centres_.push_back(cell_center(layout, layout.items[i].cell));
    if (layout.items[i].moves()) moving_.push_back(static_cast<int>(i));
  }
  slot_.clear();
  pursuer_items_.clear();
  if (settings_.force.pursuit.zone > 0) {
    slot_.assign(layout.items.size(), -1);
    for (std::size_t i = 0; i < layout.items.size(); ++i)
      if (layout.items[i].kind == settings_.force.pursuit.kind) {
        slot_[i] = static_cast<int>(pursuer_items_.size());
        pursuer_items_.push_back(static_cast<int>(i));
      }
  }
  chase_.assign(pursuer_items_.size(), {});
}

void ForceMotion::pursue(double time, double dt) {
  const Pursuit& p = settings_.force.pursuit;
  const Point agent = agent_position();
  for (std::size_t j = 0; j < chase_.size(); ++j) {
    const Item& item = layout_->items[static_cast<std::size_t>(pursuer_items_[j])];
    const Point post = item_position_at(*layout_, item, time);
    const bool inside = std::hypot(agent.x - post.x, agent.y - post.y) <= p.zone;
    const Point target = inside ? agent : post;
    Point& at = chase_[j];
    const double dx = target.x - at.x, dy = target.y - at.y, gap = std::hypot(dx, dy);
    const double step = p.speed * dt;
    if (gap <= step) {
      at = target;
    } else {
      at = {at.x + dx * (step / gap), at.y + dy * (step / gap)};
    }
  }
}

void ForceMotion::place(int cell, std::int64_t step) {
  cell_ = cell;
  const Point p = cell_center(*layout_, cell);
  disc_.place({p.x, p.y});
  if (step == 0)
    for (std::size_t j = 0; j < chase_.size(); ++j)
      chase_[j] =
          item_position_at(*layout_, layout_->items[static_cast<std::size_t>(pursuer_items_[j])], 0.0);
  const std::vector<Debris>& debris = settings_.force.debris;
  if (debris.empty()) return;
  if (step == 0) {
    system_.clear_bodies();
    system_.add_body(disc_.settings(), disc_.position());
    debris_.clear();
    for (const Debris& d : debris) {
      if (d.row < 0 || d.row >= layout_->rows || d.col < 0 || d.col >= layout_->cols) continue;
      const int home = layout_->cell(d.row, d.col);
      if (layout_->is_solid(home) || home == cell) continue;
      const Point at = cell_center(*layout_, home);
      system_.add_body({.radius = d.radius,
                        .mass = d.mass,
                        .friction = d.friction,
                        .restitution = settings_.force.restitution},
                       {at.x, at.y});
      debris_.push_back({.at = at, .radius = d.radius});
    }
    currents_.assign(static_cast<std::size_t>(system_.size()), {});
  } else {
    system_.body(0).position = disc_.position();
    system_.body(0).velocity = {};
  }
}

physics::Vec2 ForceMotion::current_at(double y) const {
  // The current flows east, its speed growing with the depth below the top row's centre.
  const double depth = std::max(0.0, static_cast<double>(layout_->rows - 1) - y);
  return {settings_.force.current_per_depth * depth, 0.0};
}

int ForceMotion::advance_with_debris(physics::Vec2 force, double dt) {
  physics::DiscBody& agent = system_.body(0);
  agent.settings = disc_.settings();  // drift may have changed them
  for (int i = 0; i < system_.size(); ++i)
    currents_[static_cast<std::size_t>(i)] = current_at(system_.body(i).position.y);
  system_.advance({&force, 1}, dt, currents_);
  disc_.place(agent.position);
  disc_.set_velocity(agent.velocity);
  for (int i = 1; i < system_.size(); ++i)
    debris_[static_cast<std::size_t>(i - 1)].at = {system_.body(i).position.x, system_.body(i).position.y};
  return system_.contacts(0);
}

int ForceMotion::velocity_class() const {
  if (!settings_.force.velocity_state) return 0;
  const physics::Vec2 v = disc_.velocity();
  if (std::hypot(v.x, v.y) < settings_.force.still_speed) return 0;
  if (std::abs(v.x) >= std::abs(v.y)) return v.x > 0 ? 1 + kEast : 1 + kWest;
  return v.y > 0 ? 1 + kNorth : 1 + kSouth;
}

std::uint64_t ForceMotion::overlaps(double time) const {
  const double reach = settings_.agent_radius + settings_.sensor_radius;
  const physics::Vec2 a = disc_.position();
  std::uint64_t mask = 0;
  for (std::size_t i = 0; i < centres_.size(); ++i) {
    const Item& item = layout_->items[i];
    const int slot = slot_.empty() ? -1 : slot_[i];
    const Point p = slot >= 0      ? chase_[static_cast<std::size_t>(slot)]
                    : item.moves() ? item_position_at(*layout_, item, time)
                                   : centres_[i];
    const double dx = a.x - p.x, dy = a.y - p.y;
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
  const physics::Vec2 force{thrust * std::cos(angle), thrust * std::sin(angle)};
  const int from = cell_;
  const int ticks = settings_.ticks_per_action;
  const double dt = settings_.action_seconds / ticks;
  const std::uint64_t initial = overlaps(static_cast<double>(step));
  std::uint64_t during = 0;
  int contacts = 0;
  for (int i = 0; i < ticks; ++i) {
    if (f.debris.empty()) {
      // The current flows east, its speed growing with the depth below the top row's centre.
      const double depth = std::max(0.0, static_cast<double>(layout_->rows - 1) - disc_.position().y);
      contacts += disc_.advance(force, dt, {f.current_per_depth * depth, 0.0});
    } else {
      contacts += advance_with_debris(force, dt);
    }
    if (!chase_.empty()) pursue(static_cast<double>(step) + static_cast<double>(i + 1) / ticks, dt);
    if (i + 1 < ticks) during |= overlaps(static_cast<double>(step) + static_cast<double>(i + 1) / ticks);
    if (observer) (*observer)(static_cast<double>(i + 1) / ticks, agent_position());
  }
  const std::uint64_t final_contacts = overlaps(static_cast<double>(step + 1));
  cell_ = cell_at(*layout_, agent_position());
  return {.from = from,
          .cell = cell_,
          .touched = final_contacts | (during & ~initial),
          .free = true,
          .collided = contacts > 0};
}

}  // namespace rpb
