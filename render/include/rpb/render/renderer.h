// The OpenGL backend: an offscreen OSMesa context (software, headless) that draws a DrawList
// through a Camera into an RGB image: multisampled, lit by one directional light with a shadow
// map, see-through items drawn after the solid ones, and the agent outlined through whatever
// hides it (docs/rendering.md, "The picture"). Meshes and the ground are uploaded once per
// renderer; a frame only sets per-item uniforms. (The implementation is the only code that
// includes OSMesa.)
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rpb/render/camera.h"
#include "rpb/render/draw_list.h"

namespace rpb::render {

/// An RGB image, 8 bits per channel, rows from the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes.
  const std::uint8_t* pixel(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(x)) *
                3];
  }
};

/// A rendering failure: no GL context, a shader that will not compile.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The direction towards the scene's light (from the south-west, high up); not normalised.
inline constexpr double kLightDirection[3] = {-0.45, -0.75, 1.0};

/// The colour of the agent's outline, each channel in [0, 1].
inline constexpr float kOutlineColour[3] = {1.0f, 1.0f, 0.55f};

/// What the backend does beyond plain drawing.
struct RenderSettings {
  int samples = 4;            ///< Multisampling: 4 (anti-aliased edges) or 1 (none).
  bool shadows = true;        ///< A shadow map for the light.
  int shadow_size = 1024;     ///< The shadow map's side, texels.
  bool agent_outline = true;  ///< The agent outlined and seen through what hides it.
  /// Keeps what does not change from frame to frame: the still casters' shadow depth and the
  /// background (ground and still opaque items, redrawn only where moving shadows fall). False
  /// draws every frame whole: the same pixels, slower (docs/rendering.md, "Speed").
  bool reuse = true;
};

/// Draws scenes offscreen at a fixed size.
class Renderer {
 public:
  /// Creates the OSMesa context and uploads the meshes for rows x cols worlds; throws RenderError.
  Renderer(int width, int height, int rows, int cols, const RenderSettings& settings = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws a frame; the image is valid until the next call.
  const Image& draw(const DrawList& list, const Camera& camera);

  /// The GL renderer's name (llvmpipe for Mesa's software rasteriser).
  std::string gl_renderer() const;

  /// The samples per pixel in use (4 asked for; fewer where the driver offers fewer).
  int samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rpb::render
