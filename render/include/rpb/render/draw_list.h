// Scene extraction: a world's snapshot turned into plain draw data (shapes, poses, sizes,
// colours). No GL here: it is tested anywhere, and the GL backend only draws what it is given.
//
// Each kind of body looks as the kinds table says (rpb/worlds/kinds.h, docs/rendering.md), and
// each world's walls and ground as its registry entry says: walls grey boxes, obstacles brown
// boxes, rock dark boxes, fires orange-red cylinders, victims purple cylinders (green and small
// when rescued, dark and lying down when dead), treasures golden chests with their value as a
// label, gold a yellow sphere, the gem a cyan sphere (hidden once carried), enemy zones red discs
// with a dark red enemy on them, home a green pad, the agent a blue sphere. The parts, top colours
// and heights of the looks come from the same table.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "rpb/worlds/world.h"

namespace rpb::render {

/// A colour, each channel in [0, 1].
struct Colour {
  float r = 0, g = 0, b = 0;
  bool operator==(const Colour&) const = default;
};

/// The shapes the GL backend can draw, each of unit size centred at the origin (kinds.h).
using ::rpb::Shape;

/// One thing to draw; position is the centre and size the full extent along x, y, z, in metres,
/// before the turn: tipped `tilt` degrees about its own x axis, then turned `yaw` degrees about the
/// vertical. `top` colours its upward faces; `glow` mixes its own unlit colour in (0: lit, 1:
/// unlit); `alpha` < 1 draws it see-through (a body that hides the agent, mark_occluders).
struct DrawItem {
  Shape shape = Shape::kBox;
  BodyKind kind = BodyKind::kWall;
  double x = 0, y = 0, z = 0;
  double sx = 1, sy = 1, sz = 1;
  double yaw = 0, tilt = 0;
  std::array<double, 4> turn = {1, 0, 0,
                                0};  ///< A rotation (w, x, y, z) after yaw and tilt: a rolling ball's.
  Colour colour;
  Colour top;
  float glow = 0;
  float alpha = 1;
  bool agent = false;        ///< The agent's own body (outlined through whatever hides it).
  bool rides_agent = false;  ///< Carried on the agent's back: drawn after its outline, never see-through.
  /// Moves during the episode (the agent and what it carries, moving hazards, debris, pursuers):
  /// the renderer keeps the shadows of the other items from frame to frame (docs/rendering.md).
  bool moving = false;
  bool operator==(const DrawItem&) const = default;
};

/// A text label anchored at a point of the scene (treasure values).
struct SceneLabel {
  std::string text;
  double x = 0, y = 0, z = 0;
};

/// Everything one frame draws.
struct DrawList {
  int rows = 0;
  int cols = 0;
  Colour ground;
  Colour grid_lines;
  std::vector<DrawItem> items;
  std::vector<SceneLabel> labels;
  std::vector<Floor> floor;  ///< The snapshot's floors: the ground follows them (none: flat at 0).
};

/// The colour of a kind of body in a given status.
Colour colour_of(BodyKind kind, BodyStatus status, const std::string& world);

/// Turns a snapshot into draw data: each body's main shape, then its parts (kinds.h), carried
/// resources riding on the agent.
DrawList extract_draw_list(const Snapshot& snapshot);

/// The agent's item in a list, or nullptr.
const DrawItem* find_agent(const DrawList& list);

/// Makes see-through (alpha `alpha`) every raised item that stands between `eye` and the agent
/// on the screen: its projected box overlaps the agent's and its centre is nearer the eye. `project`
/// maps a scene point to a pixel; `eye` is the camera's position (for a top view, high above).
/// Returns how many items were changed.
int mark_occluders(DrawList& list, const std::function<Eigen::Vector2d(double, double, double)>& project,
                   const Eigen::Vector3d& eye, float alpha = 0.35f);

}  // namespace rpb::render
