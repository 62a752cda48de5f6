#include "rpb/render/episode_video.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "rpb/render/draw_list.h"
#include "rpb/render/video.h"
#include "rpb/worlds/kinds.h"

namespace rpb::render {
namespace {

// Frames due within this many seconds of an action's end belong to the next action.
constexpr double kClockTolerance = 1e-9;
// How long an event stays on the event line, and how long the attack flash lasts, seconds.
constexpr double kEventSeconds = 1.2;
constexpr double kFlashSeconds = 0.5;
// The HUD's lines, whatever they say (the camera leaves their band free).
constexpr int kHudLines = 5;

// The words of the event line (Event bits, world.h).
constexpr std::pair<std::uint32_t, const char*> kEventWords[] = {
    {kEventFire, "fire touched"},
    {kEventRescue, "victim rescued"},
    {kEventDeath, "a victim died"},
    {kEventTreasure, "treasure reached"},
    {kEventPickUp, "resource picked up"},
    {kEventAttack, "ATTACKED: sent home"},
    {kEventDelivery, "resources delivered home"},
    {kEventRelocation, "objects relocated"},
    {kEventDrift, "physics drifted"},
};

// One panel of a frame as the simulation leaves it: what to draw, from where, and its HUD.
// `hold` is nonzero for an episode's held last moment (the same picture every time it is shown).
struct PanelJob {
  DrawList list;
  Camera camera;
  Hud hud;
  int hold = 0;
};

// One panel of a frame on its way from a renderer to the encoder.
struct Panel {
  Image image;
  Hud hud;
};

// A frame: its panels, side by side; T is PanelJob before rendering and Panel after.
template <typename T>
struct Frame {
  std::vector<T> panels;
  int index = 0;
};

// A bounded queue between two threads; stop() ends every wait on both sides.
template <typename T>
class BoundedQueue {
 public:
  void push(T item) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return queue_.size() < kCapacity || stopped_; });
    if (stopped_) return;
    queue_.push_back(std::move(item));
    ready_.notify_one();
  }
  std::optional<T> pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !queue_.empty() || closed_ || stopped_; });
    if (queue_.empty() || stopped_) return std::nullopt;
    T item = std::move(queue_.front());
    queue_.pop_front();
    space_.notify_one();
    return item;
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
  static constexpr std::size_t kCapacity = 4;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<T> queue_;
  bool closed_ = false, stopped_ = false;
};

std::string vector_text(const Vector& v) {
  std::string s;
  for (Eigen::Index k = 0; k < v.size(); ++k) s += fmt::format("{}{:.2f}", k ? ", " : "", v[k]);
  return s;
}

std::string event_text(std::uint32_t events) {
  std::string s;
  for (const auto& [bit, word] : kEventWords)
    if (events & bit) s += fmt::format("{}{}", s.empty() ? "" : " | ", word);
  return s;
}

// The objects' states, from the kinds table's words: "victims: waiting 2 (die at steps 40, 55),
// rescued 1, dead 0"; "gold: carried". Empty for a world whose kinds have no such words.
std::string status_text(const Snapshot& snap) {
  std::string out;
  for (const KindInfo& kind : item_kinds()) {
    std::array<int, kBodyStatusCount> counts{};
    std::vector<std::int64_t> deadlines;
    bool any = false;
    for (const Body& b : snap.bodies) {
      if (b.kind != kind.body) continue;
      any = true;
      ++counts[static_cast<std::size_t>(b.status)];
      if (b.deadline >= 0) deadlines.push_back(b.deadline);
    }
    if (!any) continue;
    std::string part;
    for (int st = 0; st < kBodyStatusCount; ++st) {
      const std::string_view word = kind.status_words[static_cast<std::size_t>(st)];
      // A status shown once, even where two share a word (rescued, and a victim counted taken).
      if (word.empty() || std::find(kind.status_words.begin(), kind.status_words.begin() + st, word) !=
                              kind.status_words.begin() + st)
        continue;
      int n = counts[static_cast<std::size_t>(st)];
      for (int later = st + 1; later < kBodyStatusCount; ++later)
        if (kind.status_words[static_cast<std::size_t>(later)] == word)
          n += counts[static_cast<std::size_t>(later)];
      if (kind.status_words[0].empty() && n == 0) continue;  // only states worth showing
      part += fmt::format("{}{} {}", part.empty() ? "" : ", ", word, n);
      if (st == 0 && !deadlines.empty()) {
        std::sort(deadlines.begin(), deadlines.end());
        part += fmt::format(" (lost at step {})", fmt::join(deadlines, ", "));
      }
    }
    if (!part.empty()) out += fmt::format("{}{}: {}", out.empty() ? "" : " | ", kind.plural, part);
  }
  return out;
}

// One filmed policy: its world and camera, and the frames of its current episode (to be drawn).
class Film {
 public:
  Film(World& world, const EpisodeJob& job, const VideoSettings& vs, int width)
      : world_(world), job_(job), vs_(vs), spec_(world.spec()) {
    state_ = world_.reset(job.seed);
    const Layout& layout = world_.layout();
    rows_ = layout.rows, cols_ = layout.cols;
    width_ = width;
    margin_ = static_cast<double>(hud_band_height(vs.height, kHudLines)) / vs.height;
    if (vs.view == View::kTop) camera_ = top_view(rows_, cols_, width, vs.height, margin_);
    if (vs.view == View::kOblique) camera_ = frame_world(rows_, cols_, width, vs.height, margin_);
    rng_.emplace(derive_seed(job.seed, kPolicyStream));
  }

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  const Vector& total() const { return total_; }

  // Begins episode `episode` (1-based).
  void begin(int episode) {
    if (episode > 1) state_ = world_.reset();
    episode_ = episode;
    total_ = Vector::Zero(static_cast<Eigen::Index>(spec_.objectives.size()));
    clock_ = 0, due_ = 0, step_ = 0, done_ = false, end_.clear();
    events_.clear();
    if (const std::uint32_t e = world_.episode_events()) events_.push_back({0.0, e});
    last_attack_ = -1e9;
    pending_.clear();
    held_.reset();
  }

  // The next frame of the episode, or nothing once it has ended (then held() shows its end).
  std::optional<PanelJob> next() {
    while (pending_.empty() && !done_) act();
    if (pending_.empty()) return std::nullopt;
    PanelJob p = std::move(pending_.front());
    pending_.pop_front();
    return p;
  }

  // The last moment of the episode, with its end reason.
  PanelJob held() {
    if (!held_) {
      held_ = panel(world_.snapshot(), clock_);
      held_->hold = episode_;
    }
    return *held_;
  }

 private:
  // Takes one action and renders the frames due during it.
  void act() {
    const Snapshot before = world_.snapshot();
    const StepResult r = world_.step_observed(job_.policy(state_, *rng_), [](double, Point) {});
    // Frames due during this action: the scene as the world had it at that fraction of it (the
    // first frame of an episode shows it before the first action).
    for (; static_cast<double>(due_) / vs_.fps < clock_ + job_.action_seconds - kClockTolerance; ++due_) {
      const double t = static_cast<double>(due_) / vs_.fps;
      const double fraction = (t - clock_) / job_.action_seconds;
      pending_.push_back(panel(fraction > 0 ? world_.snapshot_at(fraction) : before, t));
    }
    clock_ += job_.action_seconds;
    total_ += r.reward;
    ++step_;
    state_ = r.state;
    if (r.events) events_.push_back({clock_, r.events});
    if (r.events & kEventAttack) last_attack_ = clock_;
    done_ = r.terminated || r.truncated;
    if (r.terminated)
      end_ = fmt::format("END: terminated at step {}", step_);
    else if (r.truncated)
      end_ = fmt::format("END: truncated at the step limit {}", spec_.step_limit);
  }

  PanelJob panel(const Snapshot& snap, double t) {
    DrawList list = extract_draw_list(snap);
    Camera camera = camera_;
    if (vs_.view == View::kFollow) {
      const DrawItem* a = find_agent(list);
      camera = follow_view(rows_, cols_, width_, vs_.height, a ? a->x : (cols_ - 1) / 2.0,
                           a ? a->y : (rows_ - 1) / 2.0, margin_);
    }
    if (vs_.view != View::kTop)
      mark_occluders(
          list, [&](double x, double y, double z) { return camera.project(x, y, z); }, camera.eye);
    Hud hud;
    const double wr = job_.preference.size() == total_.size() ? job_.preference.dot(total_) : 0.0;
    hud.lines = {
        fmt::format("{} | {} | episode {}/{} | step {}/{}", spec_.name, job_.algorithm, episode_,
                    job_.episodes, step_, spec_.step_limit),
        fmt::format("w = ({})   w.R = {:.2f}", vector_text(job_.preference), wr),
        fmt::format("R = [{}] ({})", vector_text(total_), fmt::join(spec_.objectives, ", ")),
        status_text(snap),
    };
    std::string events;
    for (const auto& [when, bits] : events_)
      if (t - when < kEventSeconds && t >= when - kClockTolerance) {
        const std::string e = event_text(bits);
        if (!e.empty() && events.find(e) == std::string::npos) events += (events.empty() ? "" : " | ") + e;
      }
    const bool ended = done_ && t >= clock_ - kClockTolerance;
    hud.lines.push_back(ended ? end_ + (events.empty() ? "" : " | " + events) : events);
    if (t - last_attack_ >= 0 && t - last_attack_ < kFlashSeconds)
      hud.flash = static_cast<float>(1 - (t - last_attack_) / kFlashSeconds);
    for (const SceneLabel& l : list.labels) {
      Eigen::Vector2d p = camera.project(l.x, l.y, l.z);
      if (vs_.view == View::kTop) {
        // Seen from above, a plate over its anchor covers the object: it goes on the cell's
        // upper edge on the screen instead, over the cell beyond.
        for (const double dy : {-0.5, 0.5}) {
          const Eigen::Vector2d q = camera.project(l.x, l.y + dy, l.z);
          if (q.y() < p.y()) p = q;
        }
      }
      hud.labels.push_back({l.text, static_cast<int>(p.x()), static_cast<int>(p.y())});
    }
    if (const DrawItem* a = find_agent(list)) {
      const double r = std::max(a->sx, a->sz) / 2 * 1.3;
      const Eigen::Vector2d c = camera.project(a->x, a->y, a->z);
      const Eigen::Vector2d e = camera.project(a->x + r, a->y, a->z);
      const int px = std::max(4, static_cast<int>(std::abs(e.x() - c.x())) + 2);
      hud.avoid.push_back({static_cast<int>(c.x()) - px, static_cast<int>(c.y()) - px,
                           static_cast<int>(c.x()) + px, static_cast<int>(c.y()) + px});
    }
    return {.list = std::move(list), .camera = camera, .hud = std::move(hud)};
  }

  World& world_;
  const EpisodeJob& job_;
  const VideoSettings& vs_;
  const WorldSpec& spec_;
  Camera camera_;
  std::optional<Rng> rng_;
  int rows_ = 0, cols_ = 0, width_ = 0;
  double margin_ = 0;
  int state_ = 0, episode_ = 0, step_ = 0;
  Vector total_;
  double clock_ = 0;  // simulated seconds since the episode began
  long due_ = 0;      // the next frame of the episode, due at due_ / fps seconds
  bool done_ = false;
  std::string end_;
  std::vector<std::pair<double, std::uint32_t>> events_;  // (simulated time, Event bits)
  double last_attack_ = -1e9;
  std::deque<PanelJob> pending_;
  std::optional<PanelJob> held_;  // the episode's last moment
};

// Frame buffers handed back by the encoder for the render threads to fill again: a fresh
// buffer of a frame's size costs page faults on every frame (docs/rendering.md, "Speed").
class ImagePool {
 public:
  // A copy of `image` in a recycled buffer.
  Image copy(const Image& image) {
    Image out;
    {
      std::lock_guard lock(mutex_);
      if (!free_.empty()) {
        out = std::move(free_.back());
        free_.pop_back();
      }
    }
    out.width = image.width, out.height = image.height;
    out.rgb.assign(image.rgb.begin(), image.rgb.end());
    return out;
  }
  void give(Image image) {
    if (image.rgb.empty()) return;  // moved into the video's frame
    std::lock_guard lock(mutex_);
    if (free_.size() < kKept) free_.push_back(std::move(image));
  }

 private:
  static constexpr std::size_t kKept = 32;
  std::mutex mutex_;
  std::vector<Image> free_;
};

// A render thread's renderers, one per panel, and the held moment each drew last.
class RenderWorker {
 public:
  RenderWorker(const std::vector<std::unique_ptr<Film>>& films, int panel_width, const VideoSettings& vs) {
    for (const auto& f : films)
      renderers_.push_back(
          std::make_unique<Renderer>(panel_width, vs.height, f->rows(), f->cols(), vs.render));
    held_.resize(films.size());
  }
  const Renderer& renderer() const { return *renderers_.front(); }

  Frame<Panel> draw(Frame<PanelJob>& job, ImagePool& pool) {
    Frame<Panel> frame{.index = job.index};
    for (std::size_t i = 0; i < job.panels.size(); ++i) {
      PanelJob& p = job.panels[i];
      auto& [hold, image] = held_[i];
      if (p.hold == 0 || p.hold != hold) {
        image = renderers_[i]->draw(p.list, p.camera);
        hold = p.hold;
      }
      frame.panels.push_back({.image = pool.copy(image), .hud = std::move(p.hud)});
    }
    return frame;
  }

 private:
  std::vector<std::unique_ptr<Renderer>> renderers_;
  std::vector<std::pair<int, Image>> held_;  // per panel: the hold it drew last (0: none), its image
};

// Panels side by side into one image.
Image side_by_side(std::vector<Panel>& panels) {
  if (panels.size() == 1) return std::move(panels.front().image);
  int width = 0;
  const int height = panels.front().image.height;
  for (const Panel& p : panels) width += p.image.width;
  Image out{.width = width,
            .height = height,
            .rgb = std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3)};
  int x0 = 0;
  for (const Panel& p : panels) {
    const auto row = static_cast<std::size_t>(p.image.width) * 3;
    for (int y = 0; y < height; ++y)
      std::memcpy(&out.rgb[(static_cast<std::size_t>(y) * width + x0) * 3], &p.image.rgb[y * row], row);
    x0 += p.image.width;
  }
  // A dark line between panels.
  x0 = 0;
  for (std::size_t i = 0; i + 1 < panels.size(); ++i) {
    x0 += panels[i].image.width;
    for (int y = 0; y < height; ++y)
      for (int dx = -1; dx <= 0; ++dx)
        std::memset(&out.rgb[(static_cast<std::size_t>(y) * width + x0 + dx) * 3], 10, 3);
  }
  return out;
}

}  // namespace

VideoResult film_side_by_side(const std::vector<World*>& worlds, const std::vector<EpisodeJob>& jobs,
                              const VideoSettings& vs) {
  const auto started = std::chrono::steady_clock::now();
  if (jobs.empty() || worlds.size() != jobs.size()) throw VideoError("one world per filmed policy is needed");
  for (const EpisodeJob& job : jobs) {
    if (job.episodes < 1) throw VideoError("at least one episode must be filmed");
    if (job.episodes != jobs.front().episodes)
      throw VideoError("side-by-side films need equal episode counts");
  }
  const int n = static_cast<int>(jobs.size());
  const int panel_width = vs.width / n / 2 * 2;
  if (panel_width < 16) throw VideoError(fmt::format("{} panels do not fit in {} pixels", n, vs.width));
  if (!(vs.fps >= kMinFps && vs.fps <= kMaxFps))
    throw VideoError(
        fmt::format("a frame rate of {} frames/s is outside {} to {}", vs.fps, kMinFps, kMaxFps));
  if (!vs.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(vs.frames_dir, ec);
    if (ec)
      throw VideoError(fmt::format("cannot create frames folder '{}': {}", vs.frames_dir, ec.message()));
  }
  std::vector<std::unique_ptr<Film>> films;
  films.reserve(jobs.size());
  for (int i = 0; i < n; ++i)
    films.push_back(std::make_unique<Film>(*worlds[static_cast<std::size_t>(i)],
                                           jobs[static_cast<std::size_t>(i)], vs, panel_width));
  // Frame k is drawn by render thread k mod T, each with its own contexts, so that one thread's
  // setup overlaps another's rasterisation; the encoder takes the frames back in order
  // (docs/rendering.md, "Speed").
  const int threads = std::clamp(vs.render_threads, 1, kMaxRenderThreads);
  std::vector<std::unique_ptr<RenderWorker>> workers;
  workers.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) workers.push_back(std::make_unique<RenderWorker>(films, panel_width, vs));
  VideoWriter writer(vs.out, panel_width * n, vs.height, vs.fps);

  std::vector<BoundedQueue<Frame<PanelJob>>> to_render(static_cast<std::size_t>(threads));
  std::vector<BoundedQueue<Frame<Panel>>> rendered(static_cast<std::size_t>(threads));
  ImagePool pool;
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto fail = [&](std::exception_ptr e) {
    {
      std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::move(e);
    }
    for (auto& q : to_render) q.stop();
    for (auto& q : rendered) q.stop();
  };
  std::vector<std::thread> renderers;
  renderers.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t)
    renderers.emplace_back([&, t] {
      const auto k = static_cast<std::size_t>(t);
      try {
        while (auto job = to_render[k].pop()) rendered[k].push(workers[k]->draw(*job, pool));
        rendered[k].close();
      } catch (...) {
        fail(std::current_exception());
      }
    });
  std::thread encoder([&] {
    try {
      for (int index = 0;; ++index) {
        auto frame = rendered[static_cast<std::size_t>(index % threads)].pop();
        if (!frame) break;
        for (Panel& p : frame->panels) draw_hud(p.image, p.hud);
        Image image = side_by_side(frame->panels);
        if (!vs.frames_dir.empty())
          write_png(
              (std::filesystem::path(vs.frames_dir) / fmt::format("frame-{:06}.png", frame->index)).string(),
              image);
        writer.write(image);
        pool.give(std::move(image));
        for (Panel& p : frame->panels) pool.give(std::move(p.image));
      }
    } catch (...) {
      fail(std::current_exception());
    }
  });
  auto join = [&] {
    for (auto& q : to_render) q.close();
    for (auto& r : renderers) r.join();
    encoder.join();
  };

  int index = 0;
  auto push = [&](Frame<PanelJob> frame) {
    const auto thread = static_cast<std::size_t>(frame.index % threads);
    to_render[thread].push(std::move(frame));
  };
  std::vector<std::vector<Vector>> returns(films.size());
  try {
    for (int episode = 1; episode <= jobs.front().episodes; ++episode) {
      for (auto& f : films) f->begin(episode);
      for (bool running = true; running;) {
        running = false;
        Frame<PanelJob> frame{.index = index};
        for (auto& f : films) {
          std::optional<PanelJob> p = f->next();
          if (p) {
            running = true;
            frame.panels.push_back(std::move(*p));
          } else {
            frame.panels.push_back(f->held());
          }
        }
        if (running) {
          ++index;
          push(std::move(frame));
        }
      }
      for (long k = std::lround(vs.hold_seconds * vs.fps); k > 0; --k) {
        Frame<PanelJob> frame{.index = index++};
        for (auto& f : films) frame.panels.push_back(f->held());
        push(std::move(frame));
      }
      for (std::size_t i = 0; i < films.size(); ++i) returns[i].push_back(films[i]->total());
    }
  } catch (...) {
    fail(std::current_exception());
  }
  join();
  if (failure) std::rethrow_exception(failure);
  writer.close();
  return {.path = writer.path(),
          .codec = writer.codec(),
          .faststart = writer.faststart(),
          .frames = writer.frames(),
          .width = panel_width * n,
          .height = vs.height,
          .seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
          .gl_renderer = workers.front()->renderer().gl_renderer(),
          .returns = std::move(returns)};
}

VideoResult film(World& world, const EpisodeJob& job, const VideoSettings& settings) {
  return film_side_by_side({&world}, {job}, settings);
}

}  // namespace rpb::render
