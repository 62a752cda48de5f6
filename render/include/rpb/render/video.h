// The writer: HUD text drawn onto frames, PNG frames, and videos through OpenCV's VideoWriter:
// H.264 in MP4 ("avc1", what browsers and common players open) through GStreamer (faststart, a
// keyframe every second, BT.601 colour tags), else through FFmpeg (moov last), falling back to
// Motion-JPEG in AVI when no H.264 encoder opens. A video is written to a temporary file and
// renamed into place when closed, so a failed or interrupted render leaves no half-made video.
// (The implementation is the only code that includes OpenCV.)
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rpb/render/renderer.h"

namespace rpb::render {

/// A failure of the writer: a path that cannot be written, no codec that opens, a bad frame.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A scene label: its text is centred above the anchor pixel, or moved nearby where it would
/// cover another label or something the HUD must not hide (the agent).
struct PixelLabel {
  std::string text;
  int x = 0;  ///< The anchor, pixels from the left.
  int y = 0;  ///< The anchor, pixels from the top.
};

/// A rectangle of pixels: x0 <= x < x1, y0 <= y < y1.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const PixelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

/// The heads-up display of a frame: lines at the top left on a dark band, labels in the scene,
/// and a coloured flash around the frame's edge (an attack).
struct Hud {
  std::vector<std::string> lines;
  std::vector<PixelLabel> labels;
  std::vector<PixelBox> avoid;  ///< Where labels must not go (the agent on screen).
  float flash = 0;              ///< The flash's strength, 0 (none) to 1.
  std::uint8_t flash_rgb[3] = {230, 30, 30};
};

/// The height in pixels of the HUD's band of `lines` lines on a frame `height` pixels high.
int hud_band_height(int height, int lines);

/// Where draw_hud puts each label's plate (in the order given): inside the frame and below the
/// band of `lines` lines where it can be, no two overlapping, none over an `avoid` box. A label
/// anchored out of the picture (off the frame, or under the band by more than its plate's height)
/// gets an empty box: no plate.
std::vector<PixelBox> place_labels(const std::vector<PixelLabel>& labels, const std::vector<PixelBox>& avoid,
                                   int width, int height, int lines);

/// Draws the HUD onto an image in place.
void draw_hud(Image& image, const Hud& hud);

/// Checks, without leaving anything behind, that a video can be written at `path`: it ends in
/// .mp4 or .avi, its folder exists and is writable, and it is not a folder. Throws VideoError
/// ("cannot write 'x.mp4': Permission denied"). The writer checks the same when it opens.
void check_video_path(const std::string& path);

/// Writes an image as a PNG file (atomically); throws VideoError.
void write_png(const std::string& path, const Image& image);

/// Reads a PNG file (a frame of `--frames`) as an RGB image; throws VideoError.
Image read_png(const std::string& path);

/// A video file being written.
class VideoWriter {
 public:
  /// Opens `path` for width x height frames at `fps`. A path ending in .mp4 tries H.264 first
  /// (GStreamer, then FFmpeg) and falls back to MJPG in a file whose extension becomes .avi; one ending in
  /// .avi writes MJPG. Throws VideoError.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends a frame; throws VideoError for a frame of another size.
  void write(const Image& image);
  /// Finishes the file and moves it into place; throws VideoError.
  void close();

  /// The codec in use: "avc1" or "MJPG".
  const std::string& codec() const;
  /// Whether the file is written through GStreamer: moov first (faststart), a keyframe every
  /// second, BT.601 colour tags. False on the FFmpeg fallbacks.
  bool faststart() const;
  /// The path the video lands at (the requested one, or its .avi twin after a fallback).
  const std::string& path() const;
  /// Frames written so far.
  int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What a video file holds, read back through OpenCV.
struct VideoInfo {
  int frames = 0;
  int width = 0;
  int height = 0;
  double fps = 0;
};

/// Reads a video's frame count, size and rate by decoding it; throws VideoError.
VideoInfo probe_video(const std::string& path);

}  // namespace rpb::render
