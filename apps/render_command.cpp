#include "render_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

#include "cli_options.h"
#include "output_record.h"
#include "rpb/learning/coverage_set.h"
#include "rpb/learning/offline.h"
#include "rpb/learning/preferences.h"
#include "rpb/learning/protocol.h"
#include "rpb/render/episode_video.h"
#include "rpb/render/video.h"
#include "rpb/runs/output.h"
#include "rpb/worlds/input.h"
#include "scenario_options.h"

namespace rpb::app {
namespace {

struct RenderArgs {
  WorldArgs world;
  std::string policy;
  std::string algo;
  int train_episodes = 800;
  std::string pref;
  int episodes = 1;
  std::uint64_t seed = 0;
  int width = 640;
  int height = 480;
  double fps = 30;
  std::string out;
  std::string frames;
  std::string view = "oblique";
  std::string compare;
  double hold = 1.5;
  int samples = 4;
  bool no_shadows = false;
  bool no_reuse = false;
  int render_threads = 1;
};

Vector parse_pref(const std::string& text, const std::string& world, int objectives) {
  if (text.empty()) return default_schedule(world).front();
  return parse_preference(text, objectives, "--pref");
}

// Refuses a --frames path that is a file or a folder holding anything but frames (replacing it
// would delete what it holds).
void check_frames_folder(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) return;
  if (!fs::is_directory(path, ec))
    throw std::invalid_argument(fmt::format("--frames '{}' is a file, not a folder", quote_path(path)));
  for (const auto& entry : fs::directory_iterator(path)) {
    const std::string n = entry.path().filename().string();
    const bool frame = n.size() == 16 && n.rfind("frame-", 0) == 0 && n.compare(12, 4, ".png") == 0 &&
                       n.find_first_not_of("0123456789", 6) == 12;
    if (!frame)
      throw std::invalid_argument(
          fmt::format("--frames '{}' holds '{}', which is not a frame; choose a new or empty folder",
                      quote_path(path), excerpt(n)));
  }
}

// One filmed policy: what `--policy`, `--algo` or a `--compare` entry names, at a preference.
struct Source {
  std::string policy;  // a coverage set file
  std::string algo;    // an algorithm to train first
  Vector preference;
  std::string label;  // shown in the HUD beside the algorithm (a comparison's entry)
};

// The job that films `source` in `world`: a saved policy, one trained first, or random moves.
render::EpisodeJob make_job(const Source& source, const RenderArgs& a, const WorldOptions& options,
                            const World& world) {
  const WorldSpec& spec = world.spec();
  render::EpisodeJob job{.preference = source.preference,
                         .episodes = a.episodes,
                         .seed = a.seed,
                         .action_seconds = options.physics.action_seconds};
  if (source.policy.empty() && source.algo.empty()) {
    const auto actions = static_cast<std::uint32_t>(spec.action_count);
    job.policy = [actions](int, Rng& rng) { return static_cast<int>(rng.below(actions)); };
    job.algorithm = "random" + source.label;
    return job;
  }
  CoverageSet set;
  if (!source.policy.empty()) {
    set = read_coverage_set(source.policy);
    job.algorithm = set.algorithm;
  } else {
    const auto algorithm = parse_algorithm(source.algo);
    if (!algorithm)
      throw std::invalid_argument(fmt::format(
          "unknown algorithm '{}' (expected rpb, sql, sql-keep, ols, tlo or rfpb)", excerpt(source.algo)));
    RunConfig config{.world = options,
                     .algorithm = *algorithm,
                     .sql = {.gamma = default_gamma(spec.name)},
                     .preferences = {source.preference},
                     .episodes_per_preference = a.train_episodes,
                     .quality = false};
    std::fprintf(stderr, "rpb render: training %s for %d episodes...\n", source.algo.c_str(),
                 a.train_episodes);
    set = run_once(config, a.seed).coverage;
    job.algorithm = source.algo;
  }
  job.algorithm += source.label;
  if (const std::string problem = coverage_world_problem(set, spec); !problem.empty())
    throw std::invalid_argument(problem);
  if (set.state != options.state)
    throw std::invalid_argument(fmt::format("the policy was learned with the {} state encoding, not {}",
                                            state_encoding_name(set.state),
                                            state_encoding_name(options.state)));
  const int chosen = set.select(source.preference);
  if (chosen < 0) throw std::invalid_argument("the policy file holds no policy");
  auto stone = std::make_shared<SteppingStone>(set.policies[static_cast<std::size_t>(chosen)]);
  if (stone->table.states != spec.state_count || stone->table.actions != spec.action_count)
    throw std::invalid_argument(fmt::format(
        "the policy has {} states and {} actions; this layout of '{}' has {} and {}", stone->table.states,
        stone->table.actions, spec.name, spec.state_count, spec.action_count));
  job.policy = [stone](int s, Rng& rng) { return stone_action(*stone, s, rng); };
  return job;
}

// The entries of --compare: algorithm names, coverage set files, or preferences written W1:W2
// (these film --policy, --algo or random moves at that preference).
std::vector<Source> compare_sources(const RenderArgs& a, const Source& base, int objectives) {
  std::vector<Source> out;
  std::size_t begin = 0;
  while (begin <= a.compare.size()) {
    const std::size_t end = std::min(a.compare.find(',', begin), a.compare.size());
    const std::string entry = a.compare.substr(begin, end - begin);
    begin = end + 1;
    if (entry.empty()) throw std::invalid_argument("--compare has an empty entry");
    Source s = base;
    std::error_code ec;
    if (entry.find(':') != std::string::npos) {
      std::string weights = entry;
      std::replace(weights.begin(), weights.end(), ':', ',');
      s.preference = parse_preference(weights, objectives, "--compare");
      s.label = fmt::format(" @ {}", entry);
    } else if (parse_algorithm(entry)) {
      if (!a.policy.empty())
        throw std::invalid_argument("--compare names an algorithm: give --algo or nothing, not --policy");
      s.policy.clear(), s.algo = entry, s.label.clear();
    } else if (std::filesystem::is_regular_file(entry, ec)) {
      s.policy = entry, s.algo.clear();
      s.label = fmt::format(" ({})", std::filesystem::path(entry).filename().string());
    } else {
      throw std::invalid_argument(fmt::format(
          "--compare entry '{}' is no algorithm, preference (W1:W2) or coverage set file", excerpt(entry)));
    }
    out.push_back(std::move(s));
    if (end == a.compare.size()) break;
  }
  if (out.size() < 2 || out.size() > 4) throw std::invalid_argument("--compare takes 2 to 4 entries");
  return out;
}

int execute(const RenderArgs& a) {
  if (!a.policy.empty() && !a.algo.empty()) throw std::invalid_argument("give --policy or --algo, not both");
  if (a.width % 2 != 0 || a.height % 2 != 0)
    throw std::invalid_argument(fmt::format("frame size {}x{} must be even", a.width, a.height));
  const auto view = render::parse_view(a.view);
  if (!view)
    throw std::invalid_argument(fmt::format("--view '{}': expected oblique, top or follow", excerpt(a.view)));
  if (a.samples != 1 && a.samples != 4) throw std::invalid_argument("--samples must be 1 or 4");
  render::check_video_path(a.out);
  if (!a.frames.empty()) check_frames_folder(a.frames);
  std::optional<CoverageSet> saved;
  if (!a.policy.empty()) saved = read_coverage_set(a.policy);
  // A saved policy is indexed by the state encoding it was learned with, unless --state says otherwise.
  const WorldOptions options = world_options(a.world, saved ? saved->state : StateEncoding::kMarkov);
  auto world = make_world(options);
  const WorldSpec& spec = world->spec();
  const Vector w = parse_pref(a.pref, spec.name, static_cast<int>(spec.objectives.size()));
  const Source base{.policy = a.policy, .algo = a.algo, .preference = w};
  std::vector<Source> sources = {base};
  if (!a.compare.empty()) sources = compare_sources(a, base, static_cast<int>(spec.objectives.size()));
  std::vector<std::unique_ptr<World>> worlds;
  worlds.push_back(std::move(world));
  while (worlds.size() < sources.size()) worlds.push_back(make_world(options));
  std::vector<render::EpisodeJob> jobs;
  std::vector<World*> filmed;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    jobs.push_back(make_job(sources[i], a, options, *worlds[i]));
    filmed.push_back(worlds[i].get());
  }
  // The frames are written into a folder beside --frames and swapped in once the video is whole.
  std::optional<OutputFolder> frames;
  if (!a.frames.empty()) frames.emplace(a.frames);
  const render::VideoResult r = render::film_side_by_side(
      filmed, jobs,
      {.width = a.width,
       .height = a.height,
       .fps = a.fps,
       .out = a.out,
       .frames_dir = frames ? frames->staging() : std::string(),
       .hold_seconds = a.hold,
       .view = *view,
       .render = {.samples = a.samples, .shadows = !a.no_shadows, .reuse = !a.no_reuse},
       .render_threads = a.render_threads});
  if (frames) frames->commit();
  nlohmann::ordered_json record = output_record("render", a.world, options, a.seed);
  record["video"] = r.path;
  record["frames"] = r.frames;
  write_output_record(r.path, record);
  if (r.path != a.out)
    std::fprintf(stderr, "rpb render: no H.264 encoder opened; wrote Motion-JPEG to %s instead\n",
                 r.path.c_str());
  else if (r.codec == "avc1" && !r.faststart)
    std::fprintf(stderr, "rpb render: GStreamer's H.264 writer did not open; the MP4 is not faststart\n");
  std::printf("wrote %s (%s%s, %d frames, %dx%d at %g fps) in %.2f s: %.0f frames/s [%s]\n", r.path.c_str(),
              r.codec.c_str(), r.faststart ? ", faststart" : "", r.frames, r.width, r.height, a.fps,
              r.seconds, r.frames / r.seconds, r.gl_renderer.c_str());
  if (!a.frames.empty()) std::printf("frames in %s/frame-NNNNNN.png\n", a.frames.c_str());
  for (std::size_t i = 0; i < r.returns.size(); ++i)
    for (std::size_t e = 0; e < r.returns[i].size(); ++e) {
      const Vector& ret = r.returns[i][e];
      std::string text;
      for (Eigen::Index k = 0; k < ret.size(); ++k) text += fmt::format("{}{}", k ? ", " : "", ret[k]);
      std::printf("panel %zu (%s) episode %zu return [%s] w.R %g\n", i + 1, jobs[i].algorithm.c_str(), e + 1,
                  text.c_str(), jobs[i].preference.dot(ret));
    }
  return 0;
}

}  // namespace

std::function<int()> add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Film episodes of a policy as an MP4 video (OSMesa + OpenCV)");
  add_world_options(*cmd, args->world);
  add_scenario_option(*cmd, args->world);
  cmd->add_option("--policy", args->policy,
                  "A coverage set or policy file written by rpb run (policies/run-NNN.rpbcs)")
      ->check(kPath);
  cmd->add_option("--algo", args->algo,
                  "Train this algorithm first instead: rpb, sql, sql-keep, ols, tlo or rfpb");
  cmd->add_option("--train-episodes", args->train_episodes, "Training episodes with --algo")
      ->check(count_in(1, kMaxEpisodesPerPreference))
      ->capture_default_str();
  cmd->add_option("--pref", args->pref,
                  "Preference W1,W2,... (default: the first of the world's default schedule)")
      ->check(kPath);
  cmd->add_option("--episodes", args->episodes, "Episodes to film")
      ->check(count_in(1, kMaxRenderEpisodes))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed")->check(kCount)->capture_default_str();
  cmd->add_option("--width", args->width, "Frame width, pixels (even)")
      ->check(count_in(16, 8192))
      ->capture_default_str();
  cmd->add_option("--height", args->height, "Frame height, pixels (even)")
      ->check(count_in(16, 8192))
      ->capture_default_str();
  cmd->add_option("--fps", args->fps, "Video frame rate (frames per simulated second)")
      ->check(real_in(render::kMinFps, render::kMaxFps, true))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Video file: .mp4 (H.264; MJPG .avi fallback) or .avi")
      ->required()
      ->check(kPath);
  cmd->add_option("--frames", args->frames, "Also write every frame as a PNG into this folder")->check(kPath);
  cmd->add_option("--view", args->view,
                  "oblique (3-D from the south), top (orthographic) or follow (the agent)")
      ->capture_default_str();
  cmd->add_option("--compare", args->compare,
                  "Film 2 to 4 policies side by side on the same seed: algorithms, coverage set files, "
                  "or preferences W1:W2 (of --policy/--algo), comma-separated")
      ->check(kPath);
  cmd->add_option("--hold", args->hold, "Seconds the end of each episode is held")
      ->check(real_in(0, 10, true))
      ->capture_default_str();
  cmd->add_option("--samples", args->samples, "Multisampling: 4 or 1 (none)")->capture_default_str();
  cmd->add_flag("--no-shadows", args->no_shadows, "Draw without the shadow map");
  cmd->add_flag("--no-reuse", args->no_reuse,
                "Draw every frame whole, keeping nothing from the last one (the same frames, slower)");
  cmd->add_option(
         "--render-threads", args->render_threads,
         "Threads that draw frames, each with its own contexts (the frames are the same for any count)")
      ->check(CLI::Range(1, render::kMaxRenderThreads))
      ->capture_default_str();
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    use_scenario(*cmd, args->world, &args->seed);
    return execute(*args);
  };
}

}  // namespace rpb::app
