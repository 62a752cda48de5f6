#include "rpb/render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace rpb::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kElevation = 55.0 * kPi / 180.0;        // above the horizon
constexpr double kFollowElevation = 60.0 * kPi / 180.0;  // the follow camera's
constexpr double kFovY = 40.0 * kPi / 180.0;             // vertical field of view
constexpr double kWallHeight = 1.0;                      // the outer wall's body, metres
constexpr double kFill = 0.96;                           // the share of the frame the world spans
constexpr double kFollowCells = 7.0;                     // cells across the follow view

Eigen::Matrix4d perspective(double fovy, double aspect, double near, double far) {
  const double t = 1.0 / std::tan(fovy / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2 * far * near / (near - far);
  m(3, 2) = -1;
  return m;
}

Eigen::Matrix4d orthographic(double left, double right, double bottom, double top, double near, double far) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2 / (right - left);
  m(1, 1) = 2 / (top - bottom);
  m(2, 2) = -2 / (far - near);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

// Shifts and scales the projection's output so that the normalised box [x0, x1] x [y0, y1] fills
// the part of the frame below the top margin (kFill of it), keeping the pixels square.
Eigen::Matrix4d fit(const Eigen::Matrix4d& projection, double x0, double x1, double y0, double y1,
                    double top_margin) {
  const double avail_y = 2 * (1 - top_margin);  // normalised height below the margin
  const double scale = kFill * std::min(2 / (x1 - x0), avail_y / (y1 - y0));
  const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  const double target_y = 1 - 2 * top_margin - avail_y / 2;  // centre of the free part
  // In clip space: x' = scale * (x - cx * w), y' = scale * (y - cy * w) + target_y * w.
  Eigen::Matrix4d m = projection;
  m.row(0) = scale * projection.row(0) - scale * cx * projection.row(3);
  m.row(1) = scale * projection.row(1) + (target_y - scale * cy) * projection.row(3);
  return m;
}

// The normalised-device box of the world's bounding box (the floor and the wall's top).
void ndc_box(const Eigen::Matrix4d& pv, int rows, int cols, double& x0, double& x1, double& y0, double& y1) {
  x0 = y0 = 1e30, x1 = y1 = -1e30;
  for (double x : {-1.5, cols + 0.5})
    for (double y : {-1.5, rows + 0.5})
      for (double z : {0.0, kWallHeight}) {
        const Eigen::Vector4d c = pv * Eigen::Vector4d(x, y, z, 1);
        const double nx = c.x() / c.w(), ny = c.y() / c.w();
        x0 = std::min(x0, nx), x1 = std::max(x1, nx), y0 = std::min(y0, ny), y1 = std::max(y1, ny);
      }
}

}  // namespace

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Vector2d Camera::project(double x, double y, double z) const {
  const Eigen::Vector4d clip = projection * view * Eigen::Vector4d(x, y, z, 1);
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return {(nx + 1) / 2 * width, (1 - ny) / 2 * height};
}

std::optional<View> parse_view(const std::string& name) {
  if (name == "oblique") return View::kOblique;
  if (name == "top") return View::kTop;
  if (name == "follow") return View::kFollow;
  return std::nullopt;
}

Camera frame_world(int rows, int cols, int width, int height, double top_margin) {
  Camera cam{.width = width, .height = height};
  const double aspect = static_cast<double>(width) / height;
  const double radius = 0.5 * std::hypot(cols + 2.0, rows + 2.0);
  const double distance = 1.2 * radius / std::sin(kFovY / 2);  // far enough for the whole world in view
  const Eigen::Vector3d target((cols - 1) / 2.0, (rows - 1) / 2.0, 0.0);
  cam.eye = target + distance * Eigen::Vector3d(0, -std::cos(kElevation), std::sin(kElevation));
  cam.view = look_at(cam.eye, target, Eigen::Vector3d(0, 0, 1));
  const Eigen::Matrix4d p = perspective(kFovY, aspect, 0.1, distance * 3);
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  ndc_box(p * cam.view, rows, cols, x0, x1, y0, y1);
  // Zooming the projected image keeps straight lines straight: a narrower field of view.
  cam.projection = fit(p, x0, x1, y0, y1, top_margin);
  return cam;
}

Camera top_view(int rows, int cols, int width, int height, double top_margin) {
  Camera cam{.width = width, .height = height};
  const Eigen::Vector3d target((cols - 1) / 2.0, (rows - 1) / 2.0, 0.0);
  cam.eye = target + Eigen::Vector3d(0, 0, 50);
  cam.view = look_at(cam.eye, target, Eigen::Vector3d(0, 1, 0));
  const double aspect = static_cast<double>(width) / height;
  const Eigen::Matrix4d p = orthographic(-aspect, aspect, -1, 1, 1, 100);
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  ndc_box(p * cam.view, rows, cols, x0, x1, y0, y1);
  cam.projection = fit(p, x0, x1, y0, y1, top_margin);
  return cam;
}

Camera follow_view(int rows, int cols, int width, int height, double x, double y, double top_margin) {
  Camera cam{.width = width, .height = height};
  const double aspect = static_cast<double>(width) / height;
  // Keep the centre far enough inside the wall that the view does not run off the world.
  const double half = kFollowCells / 2;
  const double cx = cols <= kFollowCells ? (cols - 1) / 2.0 : std::clamp(x, half - 1.5, cols + 0.5 - half);
  const double cy = rows <= kFollowCells ? (rows - 1) / 2.0 : std::clamp(y, half - 1.5, rows + 0.5 - half);
  const Eigen::Vector3d target(cx, cy, 0.0);
  const double distance = kFollowCells / 2 / std::tan(kFovY / 2) / std::min(aspect, 1.0);
  cam.eye = target + distance * Eigen::Vector3d(0, -std::cos(kFollowElevation), std::sin(kFollowElevation));
  cam.view = look_at(cam.eye, target, Eigen::Vector3d(0, 0, 1));
  const Eigen::Matrix4d p = perspective(kFovY, aspect, 0.1, distance * 3);
  cam.projection = fit(p, -1, 1, -1, 1, top_margin);  // below the margin
  return cam;
}

}  // namespace rpb::render
