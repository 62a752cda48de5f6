// OSMesa + OpenGL 3.3 implementation of rpb::render::Renderer: the only file that includes OSMesa.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "rpb/render/renderer.h"

namespace rpb::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
uniform mat3 normal_matrix;
out vec3 world_normal;
void main() {
  world_normal = normalize(normal_matrix * normal);
  gl_Position = mvp * vec4(position, 1.0);
})";

const char* kFragmentShader = R"(#version 330 core
in vec3 world_normal;
uniform vec3 colour;
uniform float lit;
out vec4 fragment;
void main() {
  vec3 light = normalize(vec3(-0.4, -0.6, 1.0));
  float diffuse = max(dot(normalize(world_normal), light), 0.0);
  float shade = mix(1.0, 0.45 + 0.55 * diffuse, lit);
  fragment = vec4(colour * shade, 1.0);
})";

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

std::vector<float> sphere_mesh(int slices = 20, int stacks = 12) {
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

std::vector<float> cylinder_mesh(int slices = 20) {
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

// The ground: one quad under the grid (z = 0) and the cell lines just above it.
std::vector<float> ground_mesh(int rows, int cols) {
  const float x0 = -0.5f, x1 = cols - 0.5f, y0 = -0.5f, y1 = rows - 0.5f;
  return {x0, y0, 0, 0, 0, 1, x1, y0, 0, 0, 0, 1, x1, y1, 0, 0, 0, 1,
          x0, y0, 0, 0, 0, 1, x1, y1, 0, 0, 0, 1, x0, y1, 0, 0, 0, 1};
}

std::vector<float> grid_lines(int rows, int cols) {
  std::vector<float> v;
  const float z = 0.005f;
  for (int c = 0; c <= cols; ++c)
    v.insert(v.end(), {c - 0.5f, -0.5f, z, 0, 0, 1, c - 0.5f, rows - 0.5f, z, 0, 0, 1});
  for (int r = 0; r <= rows; ++r)
    v.insert(v.end(), {-0.5f, r - 0.5f, z, 0, 0, 1, cols - 0.5f, r - 0.5f, z, 0, 0, 1});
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
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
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

}  // namespace

struct Renderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> rgba;
  Image image;
  GLuint program = 0;
  GLint u_mvp = -1, u_normal = -1, u_colour = -1, u_lit = -1;
  std::array<Mesh, 3> shapes;  // indexed by Shape
  Mesh ground, lines;

  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }
};

Renderer::Renderer(int width, int height, int rows, int cols) : impl_(std::make_unique<Impl>()) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192 || width % 2 || height % 2)
    throw RenderError(
        fmt::format("frame size {}x{} must be even and 16 to 8192 pixels per side", width, height));
  Impl& s = *impl_;
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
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
  if (glGetString(GL_RENDERER) == nullptr)
    throw RenderError("OpenGL calls do not reach OSMesa (is libGL linked first?)");
  s.image = {.width = width,
             .height = height,
             .rgb = std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3)};

  s.program = glCreateProgram();
  glAttachShader(s.program, compile(GL_VERTEX_SHADER, kVertexShader));
  glAttachShader(s.program, compile(GL_FRAGMENT_SHADER, kFragmentShader));
  glLinkProgram(s.program);
  GLint ok = 0;
  glGetProgramiv(s.program, GL_LINK_STATUS, &ok);
  if (!ok) throw RenderError("shader program does not link");
  s.u_mvp = glGetUniformLocation(s.program, "mvp");
  s.u_normal = glGetUniformLocation(s.program, "normal_matrix");
  s.u_colour = glGetUniformLocation(s.program, "colour");
  s.u_lit = glGetUniformLocation(s.program, "lit");
  s.shapes[static_cast<int>(Shape::kBox)] = upload(box_mesh());
  s.shapes[static_cast<int>(Shape::kSphere)] = upload(sphere_mesh());
  s.shapes[static_cast<int>(Shape::kCylinder)] = upload(cylinder_mesh());
  s.ground = upload(ground_mesh(rows, cols));
  s.lines = upload(grid_lines(rows, cols));
  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
}

Renderer::~Renderer() = default;

std::string Renderer::gl_renderer() const {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name ? name : "";
}

const Image& Renderer::draw(const DrawList& list, const Camera& camera) {
  Impl& s = *impl_;
  OSMesaMakeCurrent(s.context, s.rgba.data(), GL_UNSIGNED_BYTE, s.image.width, s.image.height);
  glClearColor(0.12f, 0.13f, 0.16f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(s.program);
  const Eigen::Matrix4f vp = (camera.projection * camera.view).cast<float>();
  auto draw_mesh = [&](const Mesh& mesh, const Eigen::Matrix4f& model, const Colour& c, float lit,
                       GLenum mode) {
    const Eigen::Matrix4f mvp = vp * model;
    const Eigen::Matrix3f normal = model.block<3, 3>(0, 0).inverse().transpose();
    glUniformMatrix4fv(s.u_mvp, 1, GL_FALSE, mvp.data());
    glUniformMatrix3fv(s.u_normal, 1, GL_FALSE, normal.data());
    glUniform3f(s.u_colour, c.r, c.g, c.b);
    glUniform1f(s.u_lit, lit);
    glBindVertexArray(mesh.vao);
    glDrawArrays(mode, 0, mesh.count);
  };
  draw_mesh(s.ground, Eigen::Matrix4f::Identity(), list.ground, 0.0f, GL_TRIANGLES);
  draw_mesh(s.lines, Eigen::Matrix4f::Identity(), list.grid_lines, 0.0f, GL_LINES);
  for (const DrawItem& item : list.items) {
    Eigen::Affine3f model = Eigen::Affine3f::Identity();
    model.translate(
        Eigen::Vector3f(static_cast<float>(item.x), static_cast<float>(item.y), static_cast<float>(item.z)));
    model.scale(Eigen::Vector3f(static_cast<float>(item.sx), static_cast<float>(item.sy),
                                static_cast<float>(item.sz)));
    draw_mesh(s.shapes[static_cast<int>(item.shape)], model.matrix(), item.colour, 1.0f, GL_TRIANGLES);
  }
  glFinish();
  // OSMesa's rows run from the bottom; the image's from the top.
  const int w = s.image.width, h = s.image.height;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = &s.rgba[static_cast<std::size_t>((h - 1 - y) * w) * 4];
    std::uint8_t* dst = &s.image.rgb[static_cast<std::size_t>(y * w) * 3];
    for (int x = 0; x < w; ++x, src += 4, dst += 3) dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
  }
  return s.image;
}

}  // namespace rpb::render
