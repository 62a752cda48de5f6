// OpenCV implementation of the writer: the only file that includes OpenCV.
#include "rpb/render/video.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <optional>

#include "rpb/worlds/input.h"

namespace rpb::render {
namespace {

namespace fs = std::filesystem;

// The longest gap between two keyframes, in seconds of video.
constexpr double kKeyframeSeconds = 1.0;

cv::Mat wrap(Image& image) { return cv::Mat(image.height, image.width, CV_8UC3, image.rgb.data()); }

cv::Mat to_bgr(const Image& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// The start of the temporary names beside `path`: `.STEM.partial-`, then a process id and the
// extension.
std::string temporary_prefix(const fs::path& path) { return "." + path.stem().string() + ".partial-"; }

// A temporary name beside `path` that keeps its extension (FFmpeg picks the container by it).
std::string temporary_for(const std::string& path) {
  const fs::path p(path);
  return (p.parent_path() / fmt::format("{}{}{}", temporary_prefix(p), ::getpid(), p.extension().string()))
      .string();
}

// Removes the temporaries a killed writer of `path` left beside it (`.STEM.partial-PID.EXT` of a
// process that no longer runs); a live process's are its own.
void remove_stale_temporaries(const std::string& path) {
  const fs::path p(path);
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::string prefix = temporary_prefix(p);
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t digits = rest.find_first_not_of("0123456789");
    if (digits == 0 || digits == std::string::npos) continue;
    const std::string ext = rest.substr(digits);
    if (ext != ".mp4" && ext != ".avi") continue;
    const long pid = std::strtol(rest.substr(0, digits).c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code removed;
    fs::remove(it->path(), removed);
  }
}

// Checks that `path` can be written: its folder exists, it is no folder, and a file can be
// created beside it (a probe, removed at once: an unwritable folder would otherwise surface as
// "no video codec opens").
void check_writable(const std::string& path) {
  const std::string name = quote_path(path);
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw VideoError(
        fmt::format("cannot write '{}': folder '{}' does not exist", name, quote_path(parent.string())));
  if (fs::is_directory(path, ec)) throw VideoError(fmt::format("cannot write '{}': it is a directory", name));
  const std::string probe = temporary_for(path);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw VideoError(fmt::format("cannot write '{}': {}", name, std::strerror(errno)));
  ::close(fd);
  ::unlink(probe.c_str());
}

// The GStreamer pipeline that writes browser-friendly H.264 (docs/rendering.md, "The files"):
// BT.601 limited-range YUV 4:2:0 tagged as such, High profile, a keyframe every second (at most
// kKeyframeSeconds apart), and the moov box ahead of the media data (faststart) so that a browser
// starts playing before the whole file has arrived.
std::string gstreamer_pipeline(const std::string& location, double fps) {
  const long keyframes = std::max(1L, std::lround(fps * kKeyframeSeconds));
  return fmt::format(
      "appsrc ! videoconvert ! video/x-raw,format=I420,colorimetry=bt601 ! x264enc key-int-max={} "
      "speed-preset=veryfast ! video/x-h264,profile=high ! mp4mux faststart=true ! filesink "
      "location=\"{}\"",
      keyframes, location);
}

}  // namespace

void check_video_path(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext != ".mp4" && ext != ".avi")
    throw VideoError(fmt::format("'{}': the video must end in .mp4 or .avi", quote_path(path)));
  check_writable(path);
}

namespace {

double text_scale(int height) { return std::max(0.4, height / 960.0); }
int line_height(int height) { return static_cast<int>(22 * text_scale(height) / 0.5); }

}  // namespace

int hud_band_height(int height, int lines) {
  return lines > 0 ? std::min(height, 8 + line_height(height) * lines) : 0;
}

std::vector<PixelBox> place_labels(const std::vector<PixelLabel>& labels, const std::vector<PixelBox>& avoid,
                                   int width, int height, int lines) {
  const double scale = text_scale(height) * 0.9;
  const int band = hud_band_height(height, lines);
  constexpr int kPad = 3;  // the plate's margin around the text
  std::vector<PixelBox> placed;
  placed.reserve(labels.size());
  for (const PixelLabel& l : labels) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(l.text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
    const int w = size.width + 2 * kPad, h = size.height + baseline + 2 * kPad;
    // An anchor out of the picture (off the frame, or under the band by more than a plate, as in
    // the follow view): no plate, which pushed into the frame would float over something else.
    if (l.x < 0 || l.x >= width || l.y < band - h || l.y >= height) {
      placed.push_back({l.x, l.y, l.x, l.y});
      continue;
    }
    auto box_at = [&](int cx, int bottom) {
      return PixelBox{cx - w / 2, bottom - h, cx - w / 2 + w, bottom};
    };
    auto fits = [&](const PixelBox& b) {
      if (b.x0 < 0 || b.x1 > width || b.y0 < band || b.y1 > height) return false;
      for (const PixelBox& o : placed)
        if (b.overlaps(o)) return false;
      for (const PixelBox& o : avoid)
        if (b.overlaps(o)) return false;
      return true;
    };
    // Candidates by distance from the anchor: centred above it, then rings of offsets around it
    // in steps of half the plate.
    std::optional<PixelBox> chosen;
    if (const PixelBox b = box_at(l.x, l.y); fits(b)) chosen = b;
    constexpr int kOffsets[8][2] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}, {-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
    for (int ring = 1; ring <= 12 && !chosen; ++ring)
      for (const auto& o : kOffsets) {
        const PixelBox b = box_at(l.x + o[0] * ring * (w / 2 + 1), l.y + o[1] * ring * (h / 2 + 1));
        if (fits(b)) {
          chosen = b;
          break;
        }
      }
    if (!chosen) {
      // Nowhere near: the first free slot in a column down the right edge, else stacked there.
      for (int y = band + h; y <= height && !chosen; y += h) {
        const PixelBox b{width - w, y - h, width, y};
        if (fits(b)) chosen = b;
      }
      if (!chosen) chosen = box_at(std::clamp(l.x, w / 2, width - w / 2), std::clamp(l.y, band + h, height));
    }
    placed.push_back(*chosen);
  }
  return placed;
}

void draw_hud(Image& image, const Hud& hud) {
  cv::Mat m = wrap(image);
  const double scale = text_scale(image.height);
  const int line = line_height(image.height);
  const int lines = static_cast<int>(hud.lines.size());
  if (hud.flash > 0) {  // a border that fades: thick and strong at 1
    const int t = std::max(2, static_cast<int>(image.height * 0.03 * hud.flash));
    const cv::Scalar c(hud.flash_rgb[0], hud.flash_rgb[1], hud.flash_rgb[2]);
    cv::Mat tinted;
    m.copyTo(tinted);
    cv::rectangle(tinted, cv::Rect(0, 0, image.width, image.height), c, 2 * t);
    cv::addWeighted(tinted, 0.85 * hud.flash, m, 1 - 0.85 * hud.flash, 0, m);
  }
  if (lines > 0) {
    cv::Mat top = m(cv::Rect(0, 0, image.width, hud_band_height(image.height, lines)));
    top *= 0.3;  // darken behind the text
  }
  // A line wider than the image (a narrow panel of a comparison) is drawn smaller, to fit.
  constexpr int kLeft = 8;
  for (int i = 0; i < lines; ++i) {
    const std::string& text = hud.lines[static_cast<std::size_t>(i)];
    int baseline = 0;
    const int wide = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width;
    const double fitted = wide > image.width - 2 * kLeft ? scale * (image.width - 2 * kLeft) / wide : scale;
    cv::putText(m, text, {kLeft, line * (i + 1)}, cv::FONT_HERSHEY_SIMPLEX, fitted, cv::Scalar(255, 255, 255),
                1, cv::LINE_AA);
  }
  const std::vector<PixelBox> boxes = place_labels(hud.labels, hud.avoid, image.width, image.height, lines);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const PixelBox& b = boxes[i];
    const cv::Rect r =
        cv::Rect(b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0) & cv::Rect(0, 0, image.width, image.height);
    if (r.area() == 0) continue;
    cv::Mat plate = m(r);
    plate = plate * 0.25 + cv::Scalar(12, 12, 12);  // a dark plate: legible on any background
    cv::rectangle(m, r, cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
    int baseline = 0;
    const cv::Size size =
        cv::getTextSize(hud.labels[i].text, cv::FONT_HERSHEY_SIMPLEX, scale * 0.9, 1, &baseline);
    cv::putText(m, hud.labels[i].text, {b.x0 + (b.x1 - b.x0 - size.width) / 2, b.y1 - 3 - baseline},
                cv::FONT_HERSHEY_SIMPLEX, scale * 0.9, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
}

void write_png(const std::string& path, const Image& image) {
  check_writable(path);
  const std::string temporary = temporary_for(path);
  bool ok = false;
  try {
    ok = cv::imwrite(temporary, to_bgr(image));
  } catch (const cv::Exception&) {
    ok = false;
  }
  std::error_code ec;
  if (ok) fs::rename(temporary, path, ec);
  if (!ok || ec) {
    fs::remove(temporary, ec);
    throw VideoError(fmt::format("cannot write PNG '{}'", path));
  }
}

Image read_png(const std::string& path) {
  cv::Mat bgr;
  try {
    bgr = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    bgr.release();
  }
  if (bgr.empty()) throw VideoError(fmt::format("cannot read PNG '{}'", path));
  Image image{.width = bgr.cols,
              .height = bgr.rows,
              .rgb = std::vector<std::uint8_t>(static_cast<std::size_t>(bgr.cols) * bgr.rows * 3)};
  cv::cvtColor(bgr, wrap(image), cv::COLOR_BGR2RGB);
  return image;
}

struct VideoWriter::Impl {
  cv::VideoWriter writer;
  cv::Mat bgr;  // each frame converted into the same buffer (a fresh one page-faults every frame)
  std::string path, temporary, codec;
  int width = 0, height = 0, frames = 0;
  bool open = false, faststart = false;
  ~Impl() {
    if (open) {
      writer.release();
      std::error_code ec;
      fs::remove(temporary, ec);  // never closed: leave nothing half-made
    }
  }
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  check_video_path(path);
  if (!(fps > 0 && fps <= 240)) throw VideoError(fmt::format("frame rate {} must be in (0, 240]", fps));
  remove_stale_temporaries(path);
  const std::string ext = fs::path(path).extension().string();
  s.width = width, s.height = height;
  struct Attempt {
    std::string codec, path;
    bool gstreamer = false;
  };
  std::vector<Attempt> attempts;
  if (ext == ".mp4") {
    attempts.push_back({"avc1", path, true});
    attempts.push_back({"avc1", path, false});
  }
  attempts.push_back({"MJPG", fs::path(path).replace_extension(".avi").string(), false});
  for (const Attempt& a : attempts) {
    s.temporary = temporary_for(a.path);
    try {
      if (a.gstreamer) {
        // A path the pipeline syntax cannot quote goes to the next attempt.
        if (s.temporary.find_first_of("\"\\") == std::string::npos)
          s.writer.open(gstreamer_pipeline(s.temporary, fps), cv::CAP_GSTREAMER, 0, fps,
                        cv::Size(width, height), true);
      } else {
        const int fourcc = cv::VideoWriter::fourcc(a.codec[0], a.codec[1], a.codec[2], a.codec[3]);
        s.writer.open(s.temporary, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width, height), true);
      }
    } catch (const cv::Exception&) {
    }
    if (s.writer.isOpened()) {
      s.codec = a.codec, s.path = a.path, s.open = true, s.faststart = a.gstreamer;
      return;
    }
    std::error_code ec;
    fs::remove(s.temporary, ec);
  }
  throw VideoError(fmt::format("no video codec opens for '{}' (tried H.264 and MJPG)", quote_path(path)));
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::write(const Image& image) {
  Impl& s = *impl_;
  if (!s.open) throw VideoError("the video is closed");
  // OpenCV drops frames of the wrong size silently (docs/platform.md): refuse them here.
  if (image.width != s.width || image.height != s.height ||
      image.rgb.size() != static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height) * 3)
    throw VideoError(
        fmt::format("frame is {}x{}, the video {}x{}", image.width, image.height, s.width, s.height));
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::cvtColor(rgb, s.bgr, cv::COLOR_RGB2BGR);
  s.writer.write(s.bgr);
  ++s.frames;
}

void VideoWriter::close() {
  Impl& s = *impl_;
  if (!s.open) return;
  s.writer.release();
  s.open = false;
  std::error_code ec;
  if (s.frames == 0 || fs::file_size(s.temporary, ec) == 0 || ec) {
    fs::remove(s.temporary, ec);
    throw VideoError(fmt::format("no frames were written to '{}'", s.path));
  }
  fs::rename(s.temporary, s.path, ec);
  if (ec) {
    fs::remove(s.temporary, ec);
    throw VideoError(fmt::format("cannot move the video into '{}'", s.path));
  }
}

const std::string& VideoWriter::codec() const { return impl_->codec; }
bool VideoWriter::faststart() const { return impl_->faststart; }
const std::string& VideoWriter::path() const { return impl_->path; }
int VideoWriter::frames() const { return impl_->frames; }

VideoInfo probe_video(const std::string& path) {
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  if (!capture.isOpened()) throw VideoError(fmt::format("cannot open video '{}'", path));
  VideoInfo info{.width = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH)),
                 .height = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT)),
                 .fps = capture.get(cv::CAP_PROP_FPS)};
  cv::Mat frame;
  while (capture.read(frame)) ++info.frames;
  return info;
}

}  // namespace rpb::render
