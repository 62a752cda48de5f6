#include "rpb/render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace rpb::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kElevation = 55.0 * kPi / 180.0;  // above the horizon
constexpr double kFovY = 40.0 * kPi / 180.0;       // vertical field of view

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

}  // namespace

Eigen::Vector2d Camera::project(double x, double y, double z) const {
  const Eigen::Vector4d clip = projection * view * Eigen::Vector4d(x, y, z, 1);
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return {(nx + 1) / 2 * width, (1 - ny) / 2 * height};
}

Camera frame_world(int rows, int cols, int width, int height) {
  Camera cam{.width = width, .height = height};
  const double aspect = static_cast<double>(width) / height;
  // A sphere around the grid and its wall; the distance makes it fit the narrower field of view.
  const double radius = 0.5 * std::hypot(cols + 2.0, rows + 2.0);
  const double fov = std::min(kFovY, 2 * std::atan(std::tan(kFovY / 2) * aspect));
  const double distance = 0.8 * radius / std::sin(fov / 2);  // the sphere is generous: the grid is flat
  const Eigen::Vector3d target((cols - 1) / 2.0, (rows - 1) / 2.0, 0.0);
  const Eigen::Vector3d eye =
      target + distance * Eigen::Vector3d(0, -std::cos(kElevation), std::sin(kElevation));
  cam.view = look_at(eye, target, Eigen::Vector3d(0, 0, 1));
  cam.projection = perspective(kFovY, aspect, 0.1, distance * 3);
  return cam;
}

}  // namespace rpb::render
