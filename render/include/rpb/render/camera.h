// The cameras: the oblique view (from the south, 55 degrees above the horizon) framed so that the
// world and its wall fill the frame, a top-down orthographic view, and a follow camera that keeps
// a few cells around the agent in view. Each projects scene points to pixels. Pure math, tested on
// its own (docs/rendering.md, "Views").
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace rpb::render {

/// A camera for an image of width x height pixels.
struct Camera {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();  ///< Where it stands (metres); far above for `top`.
  int width = 0;
  int height = 0;

  /// The pixel (x right, y down, from the top-left corner) where scene point (x, y, z) lands.
  Eigen::Vector2d project(double x, double y, double z) const;
};

/// The view matrix of an eye at `eye` looking at `target` with `up` upwards (OpenGL's convention:
/// the eye looks down its -z axis).
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up);

/// The kinds of view `rpb render --view` offers.
enum class View { kOblique, kTop, kFollow };

/// The view named `name` ("oblique", "top", "follow"), or nothing.
std::optional<View> parse_view(const std::string& name);

/// A perspective camera from the south, 55 degrees up, that shows every cell of a rows x cols
/// world and its outer wall (1 m high) as large as the frame allows, leaving the top `top_margin`
/// fraction of the frame (the HUD's band) free.
Camera frame_world(int rows, int cols, int width, int height, double top_margin = 0);

/// An orthographic camera looking straight down on the whole world and its wall, north up.
Camera top_view(int rows, int cols, int width, int height, double top_margin = 0);

/// A perspective camera from the south, 60 degrees up, centred on (x, y): about seven cells
/// across, the view kept inside the world's wall.
Camera follow_view(int rows, int cols, int width, int height, double x, double y, double top_margin = 0);

}  // namespace rpb::render
