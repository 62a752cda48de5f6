#include "rpb/render/episode_video.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "rpb/render/camera.h"
#include "rpb/render/draw_list.h"
#include "rpb/render/renderer.h"
#include "rpb/render/video.h"

namespace rpb::render {
namespace {

// Frames due within this many seconds of an action's end belong to the next action.
constexpr double kClockTolerance = 1e-9;

// A frame on its way from the renderer to the encoder.
struct Frame {
  Image image;
  Hud hud;
  int index = 0;
};

// A bounded queue between the render thread and the encoding thread.
class FrameQueue {
 public:
  void push(Frame frame) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return queue_.size() < kCapacity || stopped_; });
    if (stopped_) return;
    queue_.push_back(std::move(frame));
    ready_.notify_one();
  }
  std::optional<Frame> pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !queue_.empty() || closed_ || stopped_; });
    if (queue_.empty() || stopped_) return std::nullopt;
    Frame f = std::move(queue_.front());
    queue_.pop_front();
    space_.notify_one();
    return f;
  }
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    ready_.notify_all();
  }
  void stop() {
    std::lock_guard lock(mutex_);
    stopped_ = true;
    ready_.notify_all();
    space_.notify_all();
  }

 private:
  static constexpr std::size_t kCapacity = 8;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<Frame> queue_;
  bool closed_ = false, stopped_ = false;
};

std::string vector_text(const Vector& v) {
  std::string s;
  for (Eigen::Index k = 0; k < v.size(); ++k) s += fmt::format("{}{:.2f}", k ? ", " : "", v[k]);
  return s;
}

}  // namespace

VideoResult film(World& world, const EpisodeJob& job, const VideoSettings& vs) {
  const auto started = std::chrono::steady_clock::now();
  const WorldSpec& spec = world.spec();
  if (job.episodes < 1) throw VideoError("at least one episode must be filmed");
  if (!vs.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(vs.frames_dir, ec);
    if (ec)
      throw VideoError(fmt::format("cannot create frames folder '{}': {}", vs.frames_dir, ec.message()));
  }
  int state = world.reset(job.seed);
  const Layout& layout = world.layout();
  Renderer renderer(vs.width, vs.height, layout.rows, layout.cols);
  Camera camera = frame_world(layout.rows, layout.cols, vs.width, vs.height);
  VideoWriter writer(vs.out, vs.width, vs.height, vs.fps);

  FrameQueue queue;
  std::exception_ptr encode_failure;
  std::thread encoder([&] {
    try {
      while (auto frame = queue.pop()) {
        draw_hud(frame->image, frame->hud);
        if (!vs.frames_dir.empty())
          write_png(
              (std::filesystem::path(vs.frames_dir) / fmt::format("frame-{:06}.png", frame->index)).string(),
              frame->image);
        writer.write(frame->image);
      }
    } catch (...) {
      encode_failure = std::current_exception();
      queue.stop();
    }
  });

  int index = 0;
  auto emit = [&](const Snapshot& snap, const Hud& hud_base) {
    DrawList list = extract_draw_list(snap);
    Hud hud = hud_base;
    for (const SceneLabel& l : list.labels) {
      const Eigen::Vector2d p = camera.project(l.x, l.y, l.z);
      hud.labels.push_back({l.text, static_cast<int>(p.x()) - 8, static_cast<int>(p.y())});
    }
    queue.push(Frame{.image = renderer.draw(list, camera), .hud = std::move(hud), .index = index++});
  };
  try {
    Rng rng(derive_seed(job.seed, kPolicyStream));
    for (int episode = 1; episode <= job.episodes; ++episode) {
      if (episode > 1) state = world.reset();
      Vector total = Vector::Zero(static_cast<Eigen::Index>(spec.objectives.size()));
      double clock = 0;  // simulated seconds since the episode began
      long due = 0;      // the next frame of the episode, due at due / fps seconds
      int step = 0;
      auto hud = [&] {
        return Hud{
            .lines = {fmt::format("{} | {} | episode {}/{} | step {}", spec.name, job.algorithm, episode,
                                  job.episodes, step),
                      fmt::format("preference ({})", vector_text(job.preference)),
                      fmt::format("reward [{}] ({})", vector_text(total), fmt::join(spec.objectives, ", "))}};
      };
      for (bool done = false; !done;) {
        const Snapshot before = world.snapshot();
        const StepResult r = world.step_observed(job.policy(state, rng), [](double, Point) {});
        // Frames due during this action: the scene as the world had it at that fraction of it
        // (the first frame of an episode shows it before the first action).
        for (; static_cast<double>(due) / vs.fps < clock + job.action_seconds - kClockTolerance; ++due) {
          const double fraction = (static_cast<double>(due) / vs.fps - clock) / job.action_seconds;
          emit(fraction > 0 ? world.snapshot_at(fraction) : before, hud());
        }
        clock += job.action_seconds;
        total += r.reward;
        ++step;
        state = r.state;
        done = r.terminated || r.truncated;
      }
      const Snapshot last = world.snapshot();
      for (long k = std::lround(vs.hold_seconds * vs.fps); k > 0; --k) emit(last, hud());
    }
  } catch (...) {
    queue.stop();
    encoder.join();
    throw;
  }
  queue.close();
  encoder.join();
  if (encode_failure) std::rethrow_exception(encode_failure);
  writer.close();
  return {.path = writer.path(),
          .codec = writer.codec(),
          .frames = writer.frames(),
          .seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
          .gl_renderer = renderer.gl_renderer()};
}

}  // namespace rpb::render
