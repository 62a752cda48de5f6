// Episode videos: a policy acting in a world, filmed; or several policies side by side on the same
// seed (a comparison). Frames come on a fixed schedule of simulation time (frame k at k / fps
// seconds of the episode), several per action, each the world's own scene at that fraction of the
// action (World::snapshot_at): the agent along the path the physics ticks took, moving hazards by
// their continuous motion, the statuses (victims, resources) those of the last completed action.
// The HUD tells the story (docs/rendering.md, "The HUD"). The simulation runs on the calling
// thread, the drawing on render threads (VideoSettings::render_threads), the HUD and encoding on
// another, with bounded queues between them.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rpb/render/camera.h"
#include "rpb/render/renderer.h"
#include "rpb/worlds/rng.h"
#include "rpb/worlds/world.h"

namespace rpb::render {

/// The stream the filmed policy's ties are broken from: derive_seed(job seed, kPolicyStream).
inline constexpr std::uint64_t kPolicyStream = 4;

/// What to film.
struct EpisodeJob {
  std::function<int(int state, Rng& rng)> policy;  ///< The action to take in a state.
  std::string algorithm = "random";                ///< Shown in the HUD.
  Vector preference;                               ///< Shown in the HUD, with w.R.
  int episodes = 1;
  std::uint64_t seed = 0;
  double action_seconds = 0.25;  ///< Simulated duration of one action (the world's physics setting).
};

/// The most render threads a film uses.
inline constexpr int kMaxRenderThreads = 8;

/// The frame rates a film takes, frames per simulated second (docs/rendering.md, "Timing"): at
/// the minimum a frame already spans four actions of 0.25 s, and slower rates are refused rather
/// than written as a video that skips most of what happened.
inline constexpr double kMinFps = 1;
inline constexpr double kMaxFps = 240;

/// How to film it.
struct VideoSettings {
  int width = 640;  ///< The whole video's; a comparison splits it between its panels.
  int height = 480;
  double fps = 30;            ///< In [kMinFps, kMaxFps].
  std::string out;            ///< .mp4 (H.264, MJPG/.avi fallback) or .avi.
  std::string frames_dir;     ///< When set, every frame is also written there as a PNG.
  double hold_seconds = 1.5;  ///< How long the last moment of each episode is shown.
  View view = View::kOblique;
  RenderSettings render;
  /// Threads that draw frames, each with its own OSMesa contexts (frame k on thread k mod T), so
  /// that one thread's scene setup may overlap another's rasterisation; the simulation stays on
  /// the calling thread. The frames are the same for any count; 2 was no faster than 1 on the
  /// loaded 2-core machine (docs/rendering.md, "Speed").
  int render_threads = 1;
};

/// What filming produced.
struct VideoResult {
  std::string path;        ///< Where the video landed.
  std::string codec;       ///< "avc1" or "MJPG".
  bool faststart = false;  ///< Written moov-first with keyframes every second (VideoWriter::faststart).
  int frames = 0;
  int width = 0;  ///< The video's frame size (a comparison's panels share the width).
  int height = 0;
  double seconds = 0;  ///< Wall time, rendering and encoding together.
  std::string gl_renderer;
  std::vector<std::vector<Vector>> returns;  ///< Per panel, each filmed episode's reward vector summed.
};

/// Films `job.episodes` episodes of `world` (reset with `job.seed` first). Throws RenderError or
/// VideoError; on failure no video is left behind.
VideoResult film(World& world, const EpisodeJob& job, const VideoSettings& settings);

/// Films each job in its own world, side by side in one video (panel i from the left is jobs[i]),
/// every world reset with its job's seed. Episode k starts in every panel at once: a panel whose
/// episode ended holds its last frame until the others' end too, then all hold for
/// `hold_seconds`. The panels split the width (each even; the video may be a few pixels
/// narrower). Needs as many worlds as jobs, and the same episode count in each job.
VideoResult film_side_by_side(const std::vector<World*>& worlds, const std::vector<EpisodeJob>& jobs,
                              const VideoSettings& settings);

}  // namespace rpb::render
