// OpenCV implementation of the writer: the only file that includes OpenCV.
#include "rpb/render/video.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "rpb/worlds/input.h"

namespace rpb::render {
namespace {

namespace fs = std::filesystem;

cv::Mat wrap(Image& image) { return cv::Mat(image.height, image.width, CV_8UC3, image.rgb.data()); }

cv::Mat to_bgr(const Image& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// A temporary name beside `path` that keeps its extension (FFmpeg picks the container by it).
std::string temporary_for(const std::string& path) {
  const fs::path p(path);
  return (p.parent_path() /
          fmt::format(".{}.partial-{}{}", p.stem().string(), ::getpid(), p.extension().string()))
      .string();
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

}  // namespace

void check_video_path(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext != ".mp4" && ext != ".avi")
    throw VideoError(fmt::format("'{}': the video must end in .mp4 or .avi", quote_path(path)));
  check_writable(path);
}

void draw_hud(Image& image, const Hud& hud) {
  cv::Mat m = wrap(image);
  const double scale = std::max(0.4, image.height / 960.0);
  const int line = static_cast<int>(22 * scale / 0.5);
  if (!hud.lines.empty()) {
    const int band = 8 + line * static_cast<int>(hud.lines.size());
    cv::Mat top = m(cv::Rect(0, 0, image.width, std::min(band, image.height)));
    top *= 0.35;  // darken behind the text
  }
  for (std::size_t i = 0; i < hud.lines.size(); ++i)
    cv::putText(m, hud.lines[i], {8, line * static_cast<int>(i + 1)}, cv::FONT_HERSHEY_SIMPLEX, scale,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  for (const PixelLabel& l : hud.labels)
    cv::putText(m, l.text, {l.x, l.y}, cv::FONT_HERSHEY_SIMPLEX, scale * 0.9, cv::Scalar(20, 20, 20), 2,
                cv::LINE_AA);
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

struct VideoWriter::Impl {
  cv::VideoWriter writer;
  std::string path, temporary, codec;
  int width = 0, height = 0, frames = 0;
  bool open = false;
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
  const std::string ext = fs::path(path).extension().string();
  s.width = width, s.height = height;
  struct Attempt {
    std::string codec, path;
  };
  std::vector<Attempt> attempts;
  if (ext == ".mp4") attempts.push_back({"avc1", path});
  attempts.push_back({"MJPG", fs::path(path).replace_extension(".avi").string()});
  for (const Attempt& a : attempts) {
    s.temporary = temporary_for(a.path);
    const int fourcc = cv::VideoWriter::fourcc(a.codec[0], a.codec[1], a.codec[2], a.codec[3]);
    try {
      s.writer.open(s.temporary, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width, height), true);
    } catch (const cv::Exception&) {
    }
    if (s.writer.isOpened()) {
      s.codec = a.codec, s.path = a.path, s.open = true;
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
  s.writer.write(to_bgr(image));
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
