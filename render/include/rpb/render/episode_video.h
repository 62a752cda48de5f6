// Episode videos: a policy acting in a world, filmed. Frames come on a fixed schedule of
// simulation time (frame k at k / fps seconds of the episode), several per action, each the
// world's own scene at that fraction of the action (World::snapshot_at): the agent along the path
// the physics ticks took, moving hazards by their continuous motion, the statuses (victims,
// resources) those of the last completed action. Rendering runs on the calling thread and
// encoding on another, with a bounded queue between them.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "rpb/worlds/rng.h"
#include "rpb/worlds/world.h"

namespace rpb::render {

/// The stream the filmed policy's ties are broken from: derive_seed(job seed, kPolicyStream).
inline constexpr std::uint64_t kPolicyStream = 4;

/// What to film.
struct EpisodeJob {
  std::function<int(int state, Rng& rng)> policy;  ///< The action to take in a state.
  std::string algorithm = "random";                ///< Shown in the HUD.
  Vector preference;                               ///< Shown in the HUD and scalarizes nothing else.
  int episodes = 1;
  std::uint64_t seed = 0;
  double action_seconds = 0.25;  ///< Simulated duration of one action (the world's physics setting).
};

/// How to film it.
struct VideoSettings {
  int width = 640;
  int height = 480;
  double fps = 30;
  std::string out;            ///< .mp4 (H.264, MJPG/.avi fallback) or .avi.
  std::string frames_dir;     ///< When set, every frame is also written there as a PNG.
  double hold_seconds = 0.5;  ///< How long the last moment of each episode is shown.
};

/// What filming produced.
struct VideoResult {
  std::string path;   ///< Where the video landed.
  std::string codec;  ///< "avc1" or "MJPG".
  int frames = 0;
  double seconds = 0;  ///< Wall time, rendering and encoding together.
  std::string gl_renderer;
};

/// Films `job.episodes` episodes of `world` (reset with `job.seed` first). Throws RenderError or
/// VideoError; on failure no video is left behind.
VideoResult film(World& world, const EpisodeJob& job, const VideoSettings& settings);

}  // namespace rpb::render
