// OSMesa + OpenGL 3.3 implementation of rpb::render::Renderer: the only file that includes OSMesa.
// Each frame: a depth pass from the light into the shadow map (the still casters' depth kept from
// frame to frame, the moving ones drawn over a copy of it), then the scene into a 4x multisampled
// framebuffer (ground, solid items, see-through items back to front, the agent's outline and its
// x-ray through occluders), resolved into OSMesa's buffer. Round shapes are drawn with as many
// sides as their size in pixels needs (docs/rendering.md, "Speed").
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <fmt/format.h>
#include <malloc.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "rpb/render/camera.h"
#include "rpb/render/renderer.h"

namespace rpb::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kOutlineScale = 1.32f;  // the outline's sphere against the agent's
constexpr float kXrayAlpha = 0.6f;      // the agent's opacity where something hides it

// Round shapes are tessellated at these numbers of sides; an item takes the fewest whose outline
// stays within kOutlineError pixels (or shadow-map texels) of the true circle at its size there.
constexpr std::array<int, 7> kSides = {8, 12, 16, 24, 32, 48, 64};
constexpr int kLevels = static_cast<int>(kSides.size());
constexpr double kOutlineError = 0.5;
constexpr float kLineWidth = 0.03f;  // the cell lines' width, metres

// The level for a circle of `radius` pixels: the chord of a side of 2π/n falls short of the circle
// by radius (1 - cos(π/n)).
int level_for(double radius) {
  for (int i = 0; i < kLevels; ++i)
    if (radius * (1 - std::cos(kPi / kSides[static_cast<std::size_t>(i)])) <= kOutlineError) return i;
  return kLevels - 1;
}

// An item's radius across its round section, metres (scaled by `scale`).
double round_radius(const DrawItem& item, float scale) {
  const double across = std::max(item.sx, item.sy);
  return 0.5 * scale * (item.shape == Shape::kSphere ? std::max(across, item.sz) : across);
}

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
uniform mat4 model;
uniform mat3 normal_matrix;
uniform mat4 light_vp;
out vec3 world_normal;
out vec4 light_position;
void main() {
  world_normal = normal_matrix * normal;
  light_position = light_vp * (model * vec4(position, 1.0));
  gl_Position = mvp * vec4(position, 1.0);
})";

// Hemisphere ambient plus one directional light, shadowed through the shadow map (its linear
// filter on a depth comparison gives 2x2 percentage-closer filtering); upward
// faces take the top colour; glow mixes in the unlit colour.
constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 world_normal;
in vec4 light_position;
uniform vec3 colour;
uniform vec3 top_colour;
uniform float glow;
uniform float alpha;
uniform vec3 light_direction;
uniform sampler2DShadow shadow_map;
uniform float use_shadow;
out vec4 fragment;
void main() {
  vec3 n = normalize(world_normal);
  vec3 base = n.z > 0.7 ? top_colour : colour;
  float diffuse = max(dot(n, light_direction), 0.0);
  float light = 1.0;
  if (use_shadow > 0.5 && diffuse > 0.0) {
    vec3 p = light_position.xyz / light_position.w * 0.5 + 0.5;
    light = texture(shadow_map, vec3(p.xy, p.z - 0.003));  // 2x2 PCF by the linear filter
  }
  float shade = 0.34 + 0.14 * n.z + 0.58 * diffuse * light;
  fragment = vec4(mix(base * shade, base, glow), alpha);
})";

constexpr const char* kDepthVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(position, 1.0); })";

constexpr const char* kDepthFragmentShader = R"(#version 330 core
void main() {})";

// Interleaved position + normal triangles of the unit shapes, centred at the origin.
std::vector<float> box_mesh() {
  std::vector<float> v;
  const int axes[3][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};
  for (const auto& ax : axes) {
    for (float sign : {-1.0f, 1.0f}) {
      // Face perpendicular to axis ax[0] at sign * 0.5.
      const float corners[4][2] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}};
      const int order[6] = {0, 1, 2, 0, 2, 3};
      for (int k : order) {
        float p[3], n[3] = {0, 0, 0};
        p[ax[0]] = 0.5f * sign;
        p[ax[1]] = corners[k][0] * sign;
        p[ax[2]] = corners[k][1];
        n[ax[0]] = sign;
        v.insert(v.end(), {p[0], p[1], p[2], n[0], n[1], n[2]});
      }
    }
  }
  return v;
}

std::vector<float> sphere_mesh(int slices, int stacks) {
  std::vector<float> v;
  auto point = [&](int i, int j) {
    const double theta = kPi * j / stacks, phi = 2 * kPi * i / slices;
    const float x = static_cast<float>(std::sin(theta) * std::cos(phi)),
                y = static_cast<float>(std::sin(theta) * std::sin(phi)),
                z = static_cast<float>(std::cos(theta));
    v.insert(v.end(), {0.5f * x, 0.5f * y, 0.5f * z, x, y, z});
  };
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      point(i, j), point(i + 1, j), point(i + 1, j + 1);
      point(i, j), point(i + 1, j + 1), point(i, j + 1);
    }
  return v;
}

std::vector<float> cylinder_mesh(int slices) {
  std::vector<float> v;
  for (int i = 0; i < slices; ++i) {
    const double a = 2 * kPi * i / slices, b = 2 * kPi * (i + 1) / slices;
    const float ca = static_cast<float>(std::cos(a)), sa = static_cast<float>(std::sin(a));
    const float cb = static_cast<float>(std::cos(b)), sb = static_cast<float>(std::sin(b));
    // Side.
    v.insert(v.end(), {0.5f * ca, 0.5f * sa, -0.5f, ca, sa, 0, 0.5f * cb, 0.5f * sb, -0.5f, cb, sb, 0,
                       0.5f * cb, 0.5f * sb, 0.5f,  cb, sb, 0, 0.5f * ca, 0.5f * sa, -0.5f, ca, sa, 0,
                       0.5f * cb, 0.5f * sb, 0.5f,  cb, sb, 0, 0.5f * ca, 0.5f * sa, 0.5f,  ca, sa, 0});
    // Caps.
    v.insert(v.end(),
             {0, 0, 0.5f, 0, 0, 1, 0.5f * ca, 0.5f * sa, 0.5f, 0, 0, 1, 0.5f * cb, 0.5f * sb, 0.5f, 0, 0, 1});
    v.insert(v.end(), {0, 0, -0.5f, 0, 0, -1, 0.5f * cb, 0.5f * sb, -0.5f, 0, 0, -1, 0.5f * ca, 0.5f * sa,
                       -0.5f, 0, 0, -1});
  }
  return v;
}

// A cone of unit height and base diameter, its apex up (at z = 0.5).
std::vector<float> cone_mesh(int slices) {
  std::vector<float> v;
  for (int i = 0; i < slices; ++i) {
    const double a = 2 * kPi * i / slices, b = 2 * kPi * (i + 1) / slices, m = (a + b) / 2;
    const float ca = static_cast<float>(std::cos(a)), sa = static_cast<float>(std::sin(a));
    const float cb = static_cast<float>(std::cos(b)), sb = static_cast<float>(std::sin(b));
    // The side's normal leans out by the slope (radius 0.5 over height 1).
    const float k = 1.0f / std::sqrt(1.25f);
    const float na[3] = {ca * k, sa * k, 0.5f * k}, nb[3] = {cb * k, sb * k, 0.5f * k};
    const float nm[3] = {static_cast<float>(std::cos(m)) * k, static_cast<float>(std::sin(m)) * k, 0.5f * k};
    v.insert(v.end(), {0.5f * ca, 0.5f * sa, -0.5f, na[0], na[1], na[2], 0.5f * cb, 0.5f * sb, -0.5f, nb[0],
                       nb[1], nb[2], 0, 0, 0.5f, nm[0], nm[1], nm[2]});
    v.insert(v.end(), {0, 0, -0.5f, 0, 0, -1, 0.5f * cb, 0.5f * sb, -0.5f, 0, 0, -1, 0.5f * ca, 0.5f * sa,
                       -0.5f, 0, 0, -1});
  }
  return v;
}

// The ground: one quad under the grid (z = 0), or with floors (docs/physics.md, "Floors and
// slopes") each cell's plane and the upright faces of the steps between neighbours.
std::vector<float> ground_mesh(int rows, int cols, const std::vector<Floor>& floor) {
  if (floor.empty()) {
    const float x0 = -0.5f, x1 = cols - 0.5f, y0 = -0.5f, y1 = rows - 0.5f;
    return {x0, y0, 0, 0, 0, 1, x1, y0, 0, 0, 0, 1, x1, y1, 0, 0, 0, 1,
            x0, y0, 0, 0, 0, 1, x1, y1, 0, 0, 0, 1, x0, y1, 0, 0, 0, 1};
  }
  std::vector<float> v;
  auto vertex = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    v.insert(v.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                       static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())});
  };
  auto quad = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d, const Eigen::Vector3d& n) {
    for (const Eigen::Vector3d* p : {&a, &b, &c, &a, &c, &d}) vertex(*p, n);
  };
  // Cell (r, c)'s floor at offset (dx, dy) from its centre.
  auto at = [&](int r, int c, double dx, double dy) {
    const Floor& f = floor[(static_cast<std::size_t>(r) * cols) + c];
    const double x = c, y = rows - 1 - r;
    return Eigen::Vector3d(x + dx, y + dy, f.height + f.rise_x * dx + f.rise_y * dy);
  };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Floor& f = floor[(static_cast<std::size_t>(r) * cols) + c];
      quad(at(r, c, -0.5, -0.5), at(r, c, 0.5, -0.5), at(r, c, 0.5, 0.5), at(r, c, -0.5, 0.5),
           Eigen::Vector3d(-f.rise_x, -f.rise_y, 1).normalized());
      if (c + 1 < cols)  // the step to the east neighbour, facing west or east
        quad(at(r, c, 0.5, -0.5), at(r, c + 1, -0.5, -0.5), at(r, c + 1, -0.5, 0.5), at(r, c, 0.5, 0.5),
             Eigen::Vector3d(at(r, c, 0.5, 0).z() > at(r, c + 1, -0.5, 0).z() ? 1 : -1, 0, 0));
      if (r > 0)  // the step to the north neighbour
        quad(at(r, c, -0.5, 0.5), at(r, c, 0.5, 0.5), at(r - 1, c, 0.5, -0.5), at(r - 1, c, -0.5, -0.5),
             Eigen::Vector3d(0, at(r, c, 0, 0.5).z() > at(r - 1, c, 0, -0.5).z() ? 1 : -1, 0));
    }
  return v;
}

// The cell lines as thin strips (triangles: a clipped line may cover other pixels than the whole
// line does, triangles do not, so a part of the frame redrawn alone matches the whole frame);
// with floors, each cell's four edges on its own plane.
std::vector<float> grid_lines(int rows, int cols, const std::vector<Floor>& floor) {
  std::vector<float> v;
  const float z = 0.005f, half = kLineWidth / 2;
  if (floor.empty()) {
    auto strip = [&](float x0, float y0, float x1, float y1) {
      v.insert(v.end(), {x0, y0, z, 0, 0, 1, x1, y0, z, 0, 0, 1, x1, y1, z, 0, 0, 1,
                         x0, y0, z, 0, 0, 1, x1, y1, z, 0, 0, 1, x0, y1, z, 0, 0, 1});
    };
    for (int c = 0; c <= cols; ++c) strip(c - 0.5f - half, -0.5f - half, c - 0.5f + half, rows - 0.5f + half);
    for (int r = 0; r <= rows; ++r) strip(-0.5f - half, r - 0.5f - half, cols - 0.5f + half, r - 0.5f + half);
    return v;
  }
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Floor& f = floor[(static_cast<std::size_t>(r) * cols) + c];
      const double cx = c, cy = rows - 1 - r;
      auto point = [&](double dx, double dy) {
        v.insert(v.end(), {static_cast<float>(cx + dx), static_cast<float>(cy + dy),
                           static_cast<float>(f.height + f.rise_x * dx + f.rise_y * dy) + z, 0, 0, 1});
      };
      // Each edge a strip of the line's width inside the cell: x0..x1 by y0..y1 in the cell's offsets.
      auto strip = [&](double x0, double y0, double x1, double y1) {
        point(x0, y0), point(x1, y0), point(x1, y1), point(x0, y0), point(x1, y1), point(x0, y1);
      };
      strip(-0.5, -0.5, 0.5, -0.5 + half);
      strip(-0.5, 0.5 - half, 0.5, 0.5);
      strip(-0.5, -0.5, -0.5 + half, 0.5);
      strip(0.5 - half, -0.5, 0.5, 0.5);
    }
  return v;
}

struct Mesh {
  GLuint vao = 0, vbo = 0;
  GLsizei count = 0;
};

Mesh upload(const std::vector<float>& data) {
  Mesh m;
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(0);
  // OpenGL takes the attribute's byte offset in the bound buffer as a pointer.
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));  // NOLINT(performance-no-int-to-ptr)
  glEnableVertexAttribArray(1);
  m.count = static_cast<GLsizei>(data.size() / 6);
  return m;
}

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw RenderError(fmt::format("shader does not compile: {}", log));
  }
  return shader;
}

GLuint link(const char* vertex, const char* fragment) {
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, vertex));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, fragment));
  glLinkProgram(program);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw RenderError("shader program does not link");
  return program;
}

Eigen::Vector3d light_direction() {
  return Eigen::Vector3d(kLightDirection[0], kLightDirection[1], kLightDirection[2]).normalized();
}

// The light's view and orthographic projection, covering the world and its wall.
Eigen::Matrix4f light_matrix(int rows, int cols) {
  const Eigen::Vector3d centre((cols - 1) / 2.0, (rows - 1) / 2.0, 0.0);
  const double r = 0.5 * std::hypot(cols + 2.0, rows + 2.0) + 1.0;
  const Eigen::Vector3d eye = centre + light_direction() * (r + 5);
  const Eigen::Matrix4d view = look_at(eye, centre, Eigen::Vector3d(0, 0, 1));
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  const double near = 0.1, far = 2 * r + 10;
  ortho(0, 0) = 1 / r, ortho(1, 1) = 1 / r, ortho(2, 2) = -2 / (far - near);
  ortho(2, 3) = -(far + near) / (far - near);
  return (ortho * view).cast<float>();
}

Eigen::Matrix4f model_of(const DrawItem& item, float scale = 1.0f) {
  Eigen::Affine3f model = Eigen::Affine3f::Identity();
  model.translate(
      Eigen::Vector3f(static_cast<float>(item.x), static_cast<float>(item.y), static_cast<float>(item.z)));
  if (item.yaw != 0)
    model.rotate(Eigen::AngleAxisf(static_cast<float>(item.yaw * kPi / 180), Eigen::Vector3f::UnitZ()));
  if (item.tilt != 0)
    model.rotate(Eigen::AngleAxisf(static_cast<float>(item.tilt * kPi / 180), Eigen::Vector3f::UnitX()));
  if (item.turn[0] != 1)
    model.rotate(Eigen::Quaternionf(static_cast<float>(item.turn[0]), static_cast<float>(item.turn[1]),
                                    static_cast<float>(item.turn[2]), static_cast<float>(item.turn[3])));
  model.scale(
      Eigen::Vector3f(static_cast<float>(item.sx), static_cast<float>(item.sy), static_cast<float>(item.sz)) *
      scale);
  return model.matrix();
}

// A rectangle of the frame in window pixels (x0, y0 inclusive; x1, y1 exclusive; y up).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const PixelRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  void add(const PixelRect& o) {
    x0 = std::min(x0, o.x0), y0 = std::min(y0, o.y0), x1 = std::max(x1, o.x1), y1 = std::max(y1, o.y1);
  }
};

// The pixels of the frame where `item` (scaled by `scale`, its box grown by `pad` metres) can
// show, and with `shadow` also where its shadow can fall: everything between the item and its
// shadow on the ground, along the light; the whole frame when part of it lies behind the camera. A
// surface further from the light than the item along a light ray lies in that volume, since
// nothing is below the ground.
PixelRect footprint(const DrawItem& item, const Eigen::Matrix4f& vp, int width, int height, double pad,
                    bool shadow, float scale = 1.0f) {
  const Eigen::Vector3d light = light_direction();
  // The item's box as turned, bounded along the axes and grown by `pad`.
  const Eigen::Matrix4f model = model_of(item, scale);
  Eigen::AlignedBox3d box;
  for (int corner = 0; corner < 8; ++corner)
    box.extend((model * Eigen::Vector4f((corner & 1) ? 0.5f : -0.5f, (corner & 2) ? 0.5f : -0.5f,
                                        (corner & 4) ? 0.5f : -0.5f, 1.0f))
                   .head<3>()
                   .cast<double>());
  box.min().array() -= pad, box.max().array() += pad;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
    const Eigen::Vector3d ground = p - std::max(p.z(), 0.0) / light.z() * light;
    for (const Eigen::Vector3d& q : {p, ground}) {
      const Eigen::Vector4f clip = vp * Eigen::Vector4f(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                                        static_cast<float>(q.z()), 1.0f);
      if (clip.w() <= 1e-3f) return {0, 0, width, height};
      const double x = (clip.x() / clip.w() * 0.5 + 0.5) * width,
                   y = (clip.y() / clip.w() * 0.5 + 0.5) * height;
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      if (!shadow) break;
    }
  }
  constexpr int kMargin = 2;  // pixels, for the samples of the edge pixels
  auto clamp = [](double v, int hi) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(hi))); };
  return {clamp(std::floor(x0) - kMargin, width), clamp(std::floor(y0) - kMargin, height),
          clamp(std::ceil(x1) + kMargin, width), clamp(std::ceil(y1) + kMargin, height)};
}

// Adds `r` to a set of rectangles at least kGap pixels apart: the ones nearer to it and it become
// their bounding rectangle, until none is nearer to another. Drawing scissored to a rectangle may
// change pixels just outside it (llvmpipe with 4 samples: the column left of it), which must not
// be pixels of another rectangle (docs/rendering.md, "Speed").
void add_rect(std::vector<PixelRect>& rects, PixelRect r) {
  constexpr int kGap = 2;
  if (r.x1 <= r.x0 || r.y1 <= r.y0) return;
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < rects.size(); ++i)
      if (rects[i].overlaps(PixelRect{r.x0 - kGap, r.y0 - kGap, r.x1 + kGap, r.y1 + kGap})) {
        r.add(rects[i]);
        rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(i));
        merged = true;
        break;
      }
  }
  rects.push_back(r);
}

// Mesa's rasteriser allocates and frees blocks of megabytes for every frame; glibc hands such
// blocks back to the system when they are freed, and every frame then takes a page fault per 4 kB
// it touches again (a fifth of the CPU time of a film, docs/rendering.md "Speed"). Freed memory is
// kept in the process instead, for the whole process, from the first renderer on.
void keep_freed_memory() {
  static const bool kept = [] {
    mallopt(M_TRIM_THRESHOLD, 256 << 20);  // bytes free at the top of a heap before it is given back
    mallopt(M_MMAP_THRESHOLD, 32 << 20);   // blocks up to this size come from the heap, not mmap
    return true;
  }();
  (void)kept;
}

// A framebuffer of `samples` colour and depth-stencil samples per pixel (1: not multisampled).
GLuint frame_target(int samples, int width, int height) {
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  for (const auto& [format, attachment] : {std::pair<GLenum, GLenum>{GL_RGBA8, GL_COLOR_ATTACHMENT0},
                                           {GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL_ATTACHMENT}}) {
    GLuint buffer = 0;
    glGenRenderbuffers(1, &buffer);
    glBindRenderbuffer(GL_RENDERBUFFER, buffer);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, format, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, buffer);
  }
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError(fmt::format("cannot make a framebuffer of {} samples per pixel", samples));
  return fbo;
}

// What the background holds: the ground and the items that stay still, seen from one camera,
// shadowed by one drawing of the still casters. Two are the same whichever items are see-through.
struct Background {
  std::vector<DrawItem> items;  // opaque (alpha 1)
  std::vector<char> faded;      // per item: see-through in the frame (not compared)
  Eigen::Matrix4d view = Eigen::Matrix4d::Zero(), projection = Eigen::Matrix4d::Zero();
  Colour ground, lines;
  std::uint64_t still_shadows = 0;
  bool operator==(const Background& o) const {
    return items == o.items && view == o.view && projection == o.projection && ground == o.ground &&
           lines == o.lines && still_shadows == o.still_shadows;
  }
};

}  // namespace

struct Renderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> rgba;
  Image image;
  RenderSettings settings;
  int samples = 1;
  GLuint program = 0, depth_program = 0;
  GLint u_mvp = -1, u_model = -1, u_normal = -1, u_light_vp = -1, u_colour = -1, u_top = -1, u_glow = -1,
        u_alpha = -1, u_light_direction = -1, u_shadow_map = -1, u_use_shadow = -1;
  GLint u_depth_mvp = -1;
  std::array<std::array<Mesh, kLevels>, kShapeCount> shapes;  // by Shape, then level (boxes: all one)
  Mesh ground, lines;
  int rows = 0, cols = 0;
  std::vector<Floor> floor;  // the floors the ground and lines were built for
  GLuint scene_fbo = 0;      // the frame is drawn here, then resolved into OSMesa's buffer
  GLuint shadow_fbo = 0, shadow_texture = 0;
  GLuint still_fbo = 0, still_texture = 0;  // the still casters' depth alone
  Eigen::Matrix4f light_vp = Eigen::Matrix4f::Identity();
  double shadow_texels_per_metre = 1;  // the shadow map's resolution on the ground
  // The casters the shadow map holds: a frame whose casters are the same reuses it; one whose
  // still casters are the same copies their depth and draws only the moving ones over it.
  std::vector<DrawItem> casters, last_casters, still, last_still;
  bool shadow_valid = false, still_valid = false;
  std::uint64_t still_drawings = 0;      // how many times the still casters' depth was drawn
  std::vector<PixelRect> moving_texels;  // the shadow map's texels the moving casters drew into
  // The background (ground and still opaque items) drawn once into its own framebuffer with the
  // still casters' shadows, copied at the start of each frame whose background is the same.
  GLuint background_fbo = 0;
  Background background, last_background, kept_background;
  bool background_valid = false;
  std::vector<PixelRect> kept_rects;   // the frame's pixels each kept item can cover
  std::vector<std::uint8_t> kept_rgb;  // the kept background resolved, as the image's rows
  std::string gl_renderer;

  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }
};

Renderer::Renderer(int width, int height, int rows, int cols, const RenderSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192 || width % 2 || height % 2)
    throw RenderError(
        fmt::format("frame size {}x{} must be even and 16 to 8192 pixels per side", width, height));
  Impl& s = *impl_;
  s.settings = settings;
  keep_freed_memory();
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  s.context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!s.context) throw RenderError("cannot create an OSMesa OpenGL 3.3 context");
  s.rgba.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(s.context, s.rgba.data(), GL_UNSIGNED_BYTE, width, height))
    throw RenderError("cannot make the OSMesa context current");
  // A libGL linked ahead of libOSMesa turns every gl* call into a silent no-op (docs/platform.md).
  const auto* gl_name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (gl_name == nullptr) throw RenderError("OpenGL calls do not reach OSMesa (is libGL linked first?)");
  s.gl_renderer = gl_name;
  s.image = {.width = width,
             .height = height,
             .rgb = std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3)};

  s.program = link(kVertexShader, kFragmentShader);
  s.depth_program = link(kDepthVertexShader, kDepthFragmentShader);
  s.u_mvp = glGetUniformLocation(s.program, "mvp");
  s.u_model = glGetUniformLocation(s.program, "model");
  s.u_normal = glGetUniformLocation(s.program, "normal_matrix");
  s.u_light_vp = glGetUniformLocation(s.program, "light_vp");
  s.u_colour = glGetUniformLocation(s.program, "colour");
  s.u_top = glGetUniformLocation(s.program, "top_colour");
  s.u_glow = glGetUniformLocation(s.program, "glow");
  s.u_alpha = glGetUniformLocation(s.program, "alpha");
  s.u_light_direction = glGetUniformLocation(s.program, "light_direction");
  s.u_shadow_map = glGetUniformLocation(s.program, "shadow_map");
  s.u_use_shadow = glGetUniformLocation(s.program, "use_shadow");
  s.u_depth_mvp = glGetUniformLocation(s.depth_program, "mvp");
  s.shapes[static_cast<int>(Shape::kBox)].fill(upload(box_mesh()));
  for (int i = 0; i < kLevels; ++i) {
    const int n = kSides[static_cast<std::size_t>(i)];
    s.shapes[static_cast<int>(Shape::kSphere)][i] = upload(sphere_mesh(n, n / 2));
    s.shapes[static_cast<int>(Shape::kCylinder)][i] = upload(cylinder_mesh(n));
    s.shapes[static_cast<int>(Shape::kCone)][i] = upload(cone_mesh(n));
  }
  s.rows = rows, s.cols = cols;
  s.ground = upload(ground_mesh(rows, cols, {}));
  s.lines = upload(grid_lines(rows, cols, {}));
  s.light_vp = light_matrix(rows, cols);

  // The (multisampled) framebuffer of the scene, resolved into OSMesa's buffer after each frame.
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  s.samples = std::clamp(settings.samples, 1, std::max(1, max_samples));
  s.scene_fbo = frame_target(s.samples, width, height);
  if (settings.shadows) {
    const int n = std::clamp(settings.shadow_size, 64, 8192);
    // A depth texture of side n and a framebuffer drawing into it.
    auto depth_target = [n](GLuint& texture, GLuint& fbo) {
      glGenTextures(1, &texture);
      glBindTexture(GL_TEXTURE_2D, texture);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, n, n, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
      const float border[4] = {1, 1, 1, 1};
      glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
      glGenFramebuffers(1, &fbo);
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture, 0);
      glDrawBuffer(GL_NONE);
      glReadBuffer(GL_NONE);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw RenderError("cannot make the shadow map's framebuffer");
    };
    depth_target(s.shadow_texture, s.shadow_fbo);
    depth_target(s.still_texture, s.still_fbo);
    s.settings.shadow_size = n;
    s.shadow_texels_per_metre = s.light_vp.block<1, 3>(0, 0).norm() * n / 2;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glEnable(GL_DEPTH_TEST);
  // Released, so that the thread that draws (draw() makes it current) may be another one.
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

Renderer::~Renderer() = default;

std::string Renderer::gl_renderer() const { return impl_->gl_renderer; }

int Renderer::samples() const { return impl_->samples; }

const Image& Renderer::draw(const DrawList& list, const Camera& camera) {
  Impl& s = *impl_;
  OSMesaMakeCurrent(s.context, s.rgba.data(), GL_UNSIGNED_BYTE, s.image.width, s.image.height);
  const int w = s.image.width, h = s.image.height;
  if (list.floor != s.floor) {
    // Another floor: the ground and its lines built anew, nothing kept. The kept frames' redrawn
    // rectangles assume shadows fall on the flat ground, so a renderer that has drawn floors draws
    // every frame whole (docs/rendering.md).
    s.floor = list.floor;
    for (Mesh* m : {&s.ground, &s.lines}) {
      glDeleteBuffers(1, &m->vbo);
      glDeleteVertexArrays(1, &m->vao);
    }
    s.ground = upload(ground_mesh(s.rows, s.cols, s.floor));
    s.lines = upload(grid_lines(s.rows, s.cols, s.floor));
    s.settings.reuse = false;
    s.shadow_valid = s.still_valid = s.background_valid = false;
  }

  // 1. The shadow map: depth from the light, redrawn only when a caster moved or changed. A
  // texel keeps the nearest depth drawn into it whatever the order, so the still casters' depth,
  // drawn once, copied, and the moving casters drawn over it give the same map as all drawn at once.
  s.casters.clear();
  if (s.settings.shadows)
    for (const DrawItem& item : list.items)
      if (item.z + item.sz / 2 >= 0.05) {  // flat things cast no shadow worth the time
        s.casters.push_back(item);
        s.casters.back().alpha = 1.0f;  // a see-through item casts its shadow all the same
      }
  if (s.settings.shadows && !(s.shadow_valid && s.casters == s.last_casters)) {
    std::swap(s.casters, s.last_casters);
    s.shadow_valid = true;
    const int n = s.settings.shadow_size;
    glViewport(0, 0, n, n);
    glUseProgram(s.depth_program);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    // Without reuse every caster counts as moving: the still casters' map stays empty.
    auto still = [&](const DrawItem& item) { return s.settings.reuse && !item.moving; };
    auto draw_depth = [&](bool still_ones) {
      for (const DrawItem& item : s.last_casters) {
        if (still(item) != still_ones) continue;
        const Eigen::Matrix4f mvp = s.light_vp * model_of(item);
        glUniformMatrix4fv(s.u_depth_mvp, 1, GL_FALSE, mvp.data());
        const Mesh& mesh = s.shapes[static_cast<int>(item.shape)]
                                   [level_for(round_radius(item, 1.0f) * s.shadow_texels_per_metre)];
        glBindVertexArray(mesh.vao);
        glDrawArrays(GL_TRIANGLES, 0, mesh.count);
      }
    };
    s.still.clear();
    for (const DrawItem& item : s.last_casters)
      if (still(item)) s.still.push_back(item);
    if (!(s.still_valid && s.still == s.last_still)) {
      std::swap(s.still, s.last_still);
      s.still_valid = true;
      glBindFramebuffer(GL_FRAMEBUFFER, s.still_fbo);
      glClear(GL_DEPTH_BUFFER_BIT);
      draw_depth(true);
      ++s.still_drawings;
      s.moving_texels.assign(1, PixelRect{0, 0, n, n});
    }
    // The map holds the still casters' depth but where the moving casters of its last drawing
    // were: the still depth is copied back there (everywhere after the still casters changed).
    glBindFramebuffer(GL_READ_FRAMEBUFFER, s.still_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.shadow_fbo);
    for (const PixelRect& r : s.moving_texels)
      glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    s.moving_texels.clear();
    for (const DrawItem& item : s.last_casters)
      if (!still(item)) add_rect(s.moving_texels, footprint(item, s.light_vp, n, n, 0, false));
    glBindFramebuffer(GL_FRAMEBUFFER, s.shadow_fbo);
    draw_depth(false);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  // 2. The scene.
  glViewport(0, 0, w, h);
  glClearColor(0.12f, 0.13f, 0.16f, 1.0f);
  glClearStencil(0);
  glUseProgram(s.program);
  const Eigen::Vector3f light = light_direction().cast<float>();
  glUniform3f(s.u_light_direction, light.x(), light.y(), light.z());
  glUniformMatrix4fv(s.u_light_vp, 1, GL_FALSE, s.light_vp.data());
  glUniform1f(s.u_use_shadow, s.settings.shadows ? 1.0f : 0.0f);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(s.u_shadow_map, 0);
  const Eigen::Matrix4f vp = (camera.projection * camera.view).cast<float>();
  // Pixels per metre at unit distance along the view (for an orthographic view, everywhere).
  const double pixels_per_metre = std::abs(camera.projection(1, 1)) * h / 2;
  auto mesh_of = [&](const DrawItem& item, float scale) -> const Mesh& {
    const Eigen::Vector4f clip = vp * Eigen::Vector4f(static_cast<float>(item.x), static_cast<float>(item.y),
                                                      static_cast<float>(item.z), 1.0f);
    const double radius = clip.w() > 1e-3f ? round_radius(item, scale) * pixels_per_metre / clip.w() : 1e9;
    return s.shapes[static_cast<int>(item.shape)][level_for(radius)];
  };
  auto draw_mesh = [&](const Mesh& mesh, const Eigen::Matrix4f& model, const Colour& c, const Colour& top,
                       float glow, float alpha, GLenum mode) {
    const Eigen::Matrix4f mvp = vp * model;
    const Eigen::Matrix3f normal = model.block<3, 3>(0, 0).inverse().transpose();
    glUniformMatrix4fv(s.u_mvp, 1, GL_FALSE, mvp.data());
    glUniformMatrix4fv(s.u_model, 1, GL_FALSE, model.data());
    glUniformMatrix3fv(s.u_normal, 1, GL_FALSE, normal.data());
    glUniform3f(s.u_colour, c.r, c.g, c.b);
    glUniform3f(s.u_top, top.r, top.g, top.b);
    glUniform1f(s.u_glow, glow);
    glUniform1f(s.u_alpha, alpha);
    glBindVertexArray(mesh.vao);
    glDrawArrays(mode, 0, mesh.count);
  };
  auto draw_item = [&](const DrawItem& item, float scale = 1.0f) {
    draw_mesh(mesh_of(item, scale), model_of(item, scale), item.colour, item.top, item.glow, item.alpha,
              GL_TRIANGLES);
  };
  auto clear = [] { glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT); };
  auto draw_ground = [&] {
    draw_mesh(s.ground, Eigen::Matrix4f::Identity(), list.ground, list.ground, 0.0f, 1.0f, GL_TRIANGLES);
    draw_mesh(s.lines, Eigen::Matrix4f::Identity(), list.grid_lines, list.grid_lines, 1.0f, 1.0f,
              GL_TRIANGLES);
  };
  // The background: the ground and the items that stay still, the see-through ones among them
  // (`faded`: they hide the agent) blended over the rest (docs/rendering.md, "Speed").
  std::vector<const DrawItem*> see_through, riding;
  s.background.items.clear();
  s.background.faded.clear();
  for (const DrawItem& item : list.items) {
    if (item.rides_agent) {
      riding.push_back(&item);
      continue;
    }
    if (item.alpha < 1.0f) see_through.push_back(&item);
    if (!item.moving) {
      s.background.items.push_back(item);
      s.background.items.back().alpha = 1.0f;
      s.background.faded.push_back(item.alpha < 1.0f ? 1 : 0);
    }
  }
  if (!see_through.empty()) {  // back to front
    auto distance = [&](const DrawItem* it) {
      return (Eigen::Vector3d(it->x, it->y, it->z) - camera.eye).squaredNorm();
    };
    std::stable_sort(see_through.begin(), see_through.end(),
                     [&](const DrawItem* a, const DrawItem* b) { return distance(a) > distance(b); });
  }
  const DrawItem* agent = s.settings.agent_outline ? find_agent(list) : nullptr;
  s.background.view = camera.view, s.background.projection = camera.projection;
  s.background.ground = list.ground, s.background.lines = list.grid_lines;
  s.background.still_shadows = s.still_drawings;
  const PixelRect whole{0, 0, w, h};
  // Where each item drawn over the background (moving, see-through or carried) can show, the
  // agent's with its outline, computed once a frame; the other items reach the whole frame. An item
  // drawn in a rectangle it does not reach draws no pixel there, and is left out.
  std::vector<PixelRect> reach(list.items.size(), whole);
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const DrawItem& item = list.items[i];
    if (item.moving || item.alpha < 1.0f || item.rides_agent)
      reach[i] = footprint(item, vp, w, h, 0, false, &item == agent ? kOutlineScale : 1.0f);
  }
  auto reaches = [&](const DrawItem& item, const PixelRect& r) {
    return reach[static_cast<std::size_t>(&item - list.items.data())].overlaps(r);
  };
  glEnable(GL_SCISSOR_TEST);
  auto scissor = [](const PixelRect& r) { glScissor(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0); };
  // Convert the rectangles `rects` of OSMesa's buffer (rows from the bottom) into `rgb` (rows
  // from the top, three bytes a pixel).
  auto read_back = [&](const std::vector<PixelRect>& rects, std::vector<std::uint8_t>& rgb) {
    glFinish();
    for (const PixelRect& r : rects)
      for (int y = r.y0; y < r.y1; ++y) {
        const std::uint8_t* src = &s.rgba[(static_cast<std::size_t>(y) * w + r.x0) * 4];
        std::uint8_t* dst = &rgb[(static_cast<std::size_t>(h - 1 - y) * w + r.x0) * 3];
        for (int x = r.x0; x < r.x1; ++x, src += 4, dst += 3)
          dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
      }
  };
  // Copies the rectangles `rects` of one framebuffer into another: all buffers, or the colour
  // resolved into OSMesa's buffer.
  auto copy = [&](const std::vector<PixelRect>& rects, GLuint from, GLuint to, GLbitfield buffers) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    for (const PixelRect& r : rects) {
      scissor(r);
      glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, buffers, GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, to);
  };
  constexpr GLbitfield kAll = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT;
  // The ground and the opaque background items in the rectangles `rects` of the bound framebuffer.
  auto draw_opaque_background = [&](const std::vector<PixelRect>& rects) {
    for (const PixelRect& r : rects) {
      scissor(r);
      clear();
      draw_ground();
      for (std::size_t i = 0; i < s.kept_background.items.size(); ++i)
        if (!s.kept_background.faded[i] && s.kept_rects[i].overlaps(r)) draw_item(s.kept_background.items[i]);
    }
  };
  // See-through items back to front, blended, not hiding what lies behind them; `still_only`:
  // those of the background.
  auto blend = [&](const PixelRect& r, bool still_only) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (const DrawItem* item : see_through)
      if (!(still_only && item->moving) && reaches(*item, r)) draw_item(*item);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  };
  // The kept frame in `rects`: the opaque background with the still see-through items over it,
  // resolved and read back.
  auto compose_kept = [&](const std::vector<PixelRect>& rects) {
    copy(rects, s.background_fbo, s.scene_fbo, kAll);
    for (const PixelRect& r : rects) {
      scissor(r);
      blend(r, true);
    }
    copy(rects, s.scene_fbo, 0, GL_COLOR_BUFFER_BIT);
    read_back(rects, s.kept_rgb);
  };
  // The background is kept once two frames in a row share it (a moving camera never does): drawn
  // into a framebuffer of its own, and composed, resolved and read back as the kept frame. A
  // still item that turns see-through or opaque again changes them only where it is. A frame
  // with the kept background is drawn only in the rectangles where something moves or a moving
  // caster's shadow may fall; the rest of the frame is the kept frame.
  bool keep = s.background_valid && s.background == s.kept_background;
  glBindTexture(GL_TEXTURE_2D, s.still_texture);
  if (!keep && s.settings.reuse && s.background == s.last_background) {
    if (!s.background_fbo) s.background_fbo = frame_target(s.samples, w, h);
    s.kept_background = s.background;
    s.kept_rects.clear();
    for (const DrawItem& item : s.kept_background.items)
      s.kept_rects.push_back(footprint(item, vp, w, h, 0, false));
    glBindFramebuffer(GL_FRAMEBUFFER, s.background_fbo);
    draw_opaque_background({whole});
    s.kept_rgb.resize(s.image.rgb.size());
    compose_kept({whole});
    s.background_valid = keep = true;
  } else if (keep && s.background.faded != s.kept_background.faded) {
    std::vector<PixelRect> changed;
    for (std::size_t i = 0; i < s.background.faded.size(); ++i)
      if (s.background.faded[i] != s.kept_background.faded[i]) add_rect(changed, s.kept_rects[i]);
    s.kept_background.faded = s.background.faded;
    glBindFramebuffer(GL_FRAMEBUFFER, s.background_fbo);
    draw_opaque_background(changed);
    compose_kept(changed);
  }
  std::swap(s.background, s.last_background);
  glBindTexture(GL_TEXTURE_2D, s.shadow_texture);

  // The rectangles drawn: the whole frame, or with the kept background those where it is drawn
  // again (where a moving caster's shadow may fall, grown by three shadow-map texels for the
  // filter) and those where a moving item is drawn (the agent's with its outline).
  std::vector<PixelRect> redrawn, drawn;
  if (keep) {
    if (s.settings.shadows) {
      const double pad = 3 / s.shadow_texels_per_metre;
      for (const DrawItem& item : s.last_casters)
        if (item.moving) add_rect(redrawn, footprint(item, vp, w, h, pad, true));
    }
    drawn = redrawn;
    for (std::size_t i = 0; i < list.items.size(); ++i)
      if (list.items[i].moving) add_rect(drawn, reach[i]);
    copy(drawn, s.background_fbo, s.scene_fbo, kAll);
    draw_opaque_background(redrawn);
  } else {
    drawn.push_back(whole);
    glBindFramebuffer(GL_FRAMEBUFFER, s.scene_fbo);
    scissor(whole);
    clear();
    draw_ground();
  }
  for (const PixelRect& r : drawn) {
    scissor(r);
    for (const DrawItem& item : list.items)
      if (!item.rides_agent && item.alpha >= 1.0f && (!keep || item.moving) && reaches(item, r))
        draw_item(item);
    blend(r, false);
    // The agent: its outline on top of everything, and its body seen through what hides it.
    if (agent && reaches(*agent, r)) {
      const Colour outline{kOutlineColour[0], kOutlineColour[1], kOutlineColour[2]};
      glEnable(GL_STENCIL_TEST);
      glDisable(GL_DEPTH_TEST);
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glStencilFunc(GL_ALWAYS, 1, 0xff);
      glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
      draw_item(*agent);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glStencilFunc(GL_NOTEQUAL, 1, 0xff);
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
      draw_mesh(mesh_of(*agent, kOutlineScale), model_of(*agent, kOutlineScale), outline, outline, 1.0f, 1.0f,
                GL_TRIANGLES);
      glDisable(GL_STENCIL_TEST);
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_GREATER);
      glDepthMask(GL_FALSE);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      draw_mesh(mesh_of(*agent, 1.0f), model_of(*agent), agent->colour, agent->top, 0.5f, kXrayAlpha,
                GL_TRIANGLES);
      glDisable(GL_BLEND);
      glDepthMask(GL_TRUE);
      glDepthFunc(GL_LESS);
    }
    if (agent && !riding.empty())
      glClear(GL_DEPTH_BUFFER_BIT);  // what the agent carries shows over everything
    for (const DrawItem* item : riding)
      if (reaches(*item, r)) draw_item(*item);
  }
  // 3. Resolve the samples of the rectangles drawn into OSMesa's buffer and read them back over
  // the kept frame.
  copy(drawn, s.scene_fbo, 0, GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (keep) std::copy(s.kept_rgb.begin(), s.kept_rgb.end(), s.image.rgb.begin());
  read_back(drawn, s.image.rgb);
  return s.image;
}

}  // namespace rpb::render
