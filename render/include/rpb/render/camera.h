// The camera: it frames the whole world from above at an angle (from the south, 55 degrees
// above the horizon), and projects scene points to pixels. Pure math, tested on its own.
#pragma once

#include <Eigen/Core>

namespace rpb::render {

/// A perspective camera for an image of width x height pixels.
struct Camera {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  int width = 0;
  int height = 0;

  /// The pixel (x right, y down, from the top-left corner) where scene point (x, y, z) lands.
  Eigen::Vector2d project(double x, double y, double z) const;
};

/// A camera that shows every cell of a rows x cols world and its outer wall.
Camera frame_world(int rows, int cols, int width, int height);

}  // namespace rpb::render
