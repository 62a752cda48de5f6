// Golden runs: a scenario's episodes from fixed seeds, hashed step by step, and their replay.
//
// `record` plays `--episodes` episodes of the scenario from its seed (one seeded reset, then the
// run goes on, so relocation and drift take their course): a seeded random policy, or with
// `--algo` the greedy policy that algorithm learned from the same seed over the world's default
// schedule (the learning episodes' returns are hashed too). Each step feeds the state, the reward
// vector, the flags and the agent's exact position into an FNV-1a hash; the file keeps each
// episode's hash, return and steps and the top 32 bits of the running hash after every step, so
// that `check` can say at which step a replay first differs, and the scenario's record (its
// contents and its map's), from which `check` replays. `check` exits 0 identical, 1 differs, 2 on
// any error (docs/scenarios.md, "Golden runs").
#include "golden_command.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <new>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cli_options.h"
#include "command_error.h"
#include "rpb/learning/configuration.h"
#include "rpb/learning/offline.h"
#include "rpb/learning/preferences.h"
#include "rpb/learning/protocol.h"
#include "rpb/learning/sql.h"
#include "rpb/runs/output.h"
#include "rpb/worlds/checksum.h"
#include "rpb/worlds/input.h"
#include "rpb/worlds/rng.h"
#include "scenario_options.h"

namespace rpb::app {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kGoldenVersion = 1;
constexpr int kCheckErrorStatus = 2;  // golden check's exit status on an error (1: differs)
constexpr std::size_t kMaxGoldenBytes = 64 << 20;
constexpr int kMaxGoldenEpisodes = 10'000;
constexpr int kMaxTrainEpisodes = 100'000;

struct GoldenArgs {
  WorldArgs world;
  std::uint64_t seed = 0;
  std::string algo;
  int episodes = 20;
  int train_episodes = 200;
  std::string out;
  std::string file;  // check
};

// What a golden run records.
struct Golden {
  std::vector<std::string> learning;  // per learning episode: the hash of its steps and return
  struct Episode {
    std::string hash;
    int steps = 0;
    std::vector<double> returns;
    std::string step_hashes;  // 8 hex digits per step
  };
  std::vector<Episode> episodes;
};

std::string hex(std::uint64_t v, int digits) { return fmt::format("{:0{}x}", v, digits); }

Golden play(const GoldenArgs& a) {
  const WorldOptions options = world_options(a.world);
  auto world = make_world(options);
  const WorldSpec spec = world->spec();
  Golden g;
  std::function<int(int, Rng&)> policy;
  auto stone = std::make_shared<SteppingStone>();
  if (!a.algo.empty()) {
    const auto algorithm = parse_algorithm(a.algo);
    if (!algorithm)
      throw std::invalid_argument(fmt::format(
          "unknown algorithm '{}' (expected rpb, sql, sql-keep, ols, tlo or rfpb)", excerpt(a.algo)));
    const std::vector<Vector> schedule = default_schedule(spec.name);
    const RunConfig config{.world = options,
                           .algorithm = *algorithm,
                           .sql = {.gamma = default_gamma(spec.name)},
                           .preferences = schedule,
                           .episodes_per_preference = a.train_episodes,
                           .eval_episodes = 0,
                           .quality = false};
    const RunResult run = run_once(config, a.seed);
    for (const EpisodeRecord& e : run.episodes) {
      Fnv1a h;
      h.add(static_cast<std::uint64_t>(e.steps));
      for (Eigen::Index k = 0; k < e.returns.size(); ++k) h.add(e.returns[k]);
      g.learning.push_back(hex(h.value(), 16));
    }
    const int chosen = run.coverage.select(schedule.front());
    if (chosen < 0) throw std::runtime_error("the algorithm learned no policy");
    *stone = run.coverage.policies[static_cast<std::size_t>(chosen)];
    policy = [stone](int s, Rng& rng) { return stone_action(*stone, s, rng); };
  } else {
    const auto actions = static_cast<std::uint32_t>(spec.action_count);
    policy = [actions](int, Rng& rng) { return static_cast<int>(rng.below(actions)); };
  }
  Rng rng(derive_seed(a.seed, 1));
  for (int e = 0; e < a.episodes; ++e) {
    int state = world->reset(e == 0 ? std::optional<std::uint64_t>(a.seed) : std::nullopt);
    Fnv1a h;
    h.add(static_cast<std::uint64_t>(state));
    Golden::Episode ep{.returns = std::vector<double>(spec.objectives.size(), 0.0)};
    StepResult r;
    do {
      r = world->step(policy(state, rng));
      state = r.state;
      h.add(static_cast<std::uint64_t>(r.state));
      for (Eigen::Index k = 0; k < r.reward.size(); ++k) {
        h.add(r.reward[k]);
        ep.returns[static_cast<std::size_t>(k)] += r.reward[k];
      }
      h.add(static_cast<std::uint64_t>(r.terminated) | static_cast<std::uint64_t>(r.truncated) << 1);
      const Snapshot snapshot = world->snapshot();
      const Body& agent = snapshot.bodies.back();
      h.add(agent.x).add(agent.y);
      ep.step_hashes += hex(h.value() >> 32, 8);
      ++ep.steps;
    } while (!r.terminated && !r.truncated);
    ep.hash = hex(h.value(), 16);
    g.episodes.push_back(std::move(ep));
  }
  return g;
}

int record(const GoldenArgs& a) {
  if (a.world.scenario.empty()) throw std::invalid_argument("golden record needs --scenario FILE");
  const Golden g = play(a);
  Json episodes = Json::array();
  for (const auto& e : g.episodes)
    episodes.push_back(
        {{"hash", e.hash}, {"steps", e.steps}, {"returns", e.returns}, {"step_hashes", e.step_hashes}});
  const Json j = {{"format", "rpb-golden"},
                  {"version", kGoldenVersion},
                  {"rpb_version", RPB_VERSION},
                  {"scenario", a.world.scenario_record},
                  {"seed", a.seed},
                  {"algo", a.algo},
                  {"train_episodes", a.algo.empty() ? 0 : a.train_episodes},
                  {"learning", g.learning},
                  {"episodes", episodes}};
  write_file_atomically(a.out, j.dump(1) + "\n");
  std::printf("recorded %d episodes of %s into %s\n", a.episodes, quote_path(a.world.scenario).c_str(),
              quote_path(a.out).c_str());
  return 0;
}

// The golden file's fields, with one-line messages. The scenario is the one the file stores (its
// contents and its map's), so that a check needs neither the scenario file nor the map file.
GoldenArgs golden_file_args(const Json& j, const std::string& path, std::vector<Golden::Episode>& episodes,
                            std::vector<std::string>& learning) {
  const auto bad = [&](const std::string& what) {
    return InputError(fmt::format("{}: not a golden file: {}", quote_path(path), what));
  };
  const auto hex_digits = [](const std::string& text, std::size_t size) {
    return text.size() == size && text.find_first_not_of("0123456789abcdef") == std::string::npos;
  };
  if (!j.is_object() || j.value("format", "") != "rpb-golden") throw bad("no \"format\": \"rpb-golden\"");
  if (j.value("version", 0) != kGoldenVersion) throw bad(fmt::format("version is not {}", kGoldenVersion));
  if (!j.contains("scenario") || !j.at("scenario").is_object()) throw bad("no scenario");
  const Scenario s = scenario_from_record(j.at("scenario"), path);
  GoldenArgs a{.world = s.world};
  a.world.scenario = s.path;
  a.seed = j.at("seed").get<std::uint64_t>();
  a.algo = j.at("algo").get<std::string>();
  a.train_episodes = j.at("train_episodes").get<int>();
  learning = j.at("learning").get<std::vector<std::string>>();
  for (const std::string& h : learning)
    if (!hex_digits(h, 16)) throw bad("a learning episode's hash is not 16 hex digits");
  for (const Json& e : j.at("episodes")) {
    Golden::Episode episode{.hash = e.at("hash").get<std::string>(),
                            .steps = e.at("steps").get<int>(),
                            .returns = e.at("returns").get<std::vector<double>>(),
                            .step_hashes = e.at("step_hashes").get<std::string>()};
    const auto n = episodes.size();
    if (episode.steps < 1 || !hex_digits(episode.hash, 16) ||
        !hex_digits(episode.step_hashes, 8 * static_cast<std::size_t>(episode.steps)))
      throw bad(fmt::format("episode {} needs steps >= 1, a hash of 16 hex digits and 8 per step", n));
    episodes.push_back(std::move(episode));
  }
  a.episodes = static_cast<int>(episodes.size());
  if (a.episodes < 1 || a.episodes > kMaxGoldenEpisodes) throw bad("no episodes");
  if (!a.algo.empty() && (a.train_episodes < 1 || a.train_episodes > kMaxTrainEpisodes))
    throw bad("train_episodes out of range");
  return a;
}

// The 0-based step of an episode at which a replay first differs from the record: the first
// step whose running hash differs; else, where one is longer, the step the shorter lacks; else
// (the same step hashes, another return or final hash: an edited record) the episode's last step.
std::size_t first_different_step(const Golden::Episode& w, const Golden::Episode& g) {
  const std::size_t common = std::min(w.step_hashes.size(), g.step_hashes.size()) / 8;
  std::size_t step = 0;
  while (step < common && w.step_hashes.compare(8 * step, 8, g.step_hashes, 8 * step, 8) == 0) ++step;
  if (step == common && w.step_hashes.size() == g.step_hashes.size() && common > 0) return common - 1;
  return step;
}

int check(const GoldenArgs& c) {
  const std::string text = read_input_file(c.file, kMaxGoldenBytes, "golden file");
  std::vector<Golden::Episode> want;
  std::vector<std::string> learning;
  GoldenArgs a;
  try {
    a = golden_file_args(Json::parse(text), c.file, want, learning);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a golden file: {}", quote_path(c.file), safe_line(e.what(), 120)));
  }
  const Golden got = play(a);
  for (std::size_t i = 0; i < learning.size() || i < got.learning.size(); ++i) {
    if (i >= learning.size() || i >= got.learning.size() || learning[i] != got.learning[i]) {
      std::printf("differs: learning episode %zu (of the %s run) differs\n", i, a.algo.c_str());
      return 1;
    }
  }
  for (std::size_t e = 0; e < want.size(); ++e) {
    const Golden::Episode& w = want[e];
    const Golden::Episode& g = got.episodes[e];
    if (w.hash == g.hash && w.steps == g.steps && w.returns == g.returns && w.step_hashes == g.step_hashes)
      continue;
    std::printf(
        "differs: episode %zu, step %zu (recorded %d steps, return %s; replayed %d steps, return %s)\n", e,
        first_different_step(w, g) + 1, w.steps, fmt::format("{}", fmt::join(w.returns, ",")).c_str(),
        g.steps, fmt::format("{}", fmt::join(g.returns, ",")).c_str());
    return 1;
  }
  std::printf("identical: %zu episodes%s\n", want.size(), learning.empty() ? "" : " and the learning run");
  return 0;
}

}  // namespace

std::function<int()> add_golden_command(CLI::App& app) {
  auto args = std::make_shared<GoldenArgs>();
  auto* cmd = app.add_subcommand("golden", "Record a scenario's golden run, or check a replay against one");
  cmd->require_subcommand(1);
  auto* rec = cmd->add_subcommand("record", "Play a scenario from fixed seeds and store its per-step hashes");
  add_scenario_option(*rec, args->world);
  rec->add_option("--algo", args->algo, "Learn with this algorithm first and play its greedy policy");
  rec->add_option("--episodes", args->episodes, "Episodes to record")
      ->check(count_in(1, kMaxGoldenEpisodes))
      ->capture_default_str();
  rec->add_option("--train-episodes", args->train_episodes, "With --algo: learning episodes per preference")
      ->check(count_in(1, kMaxTrainEpisodes))
      ->capture_default_str();
  rec->add_option("--seed", args->seed, "Seed (default: the scenario's, else 0)")->check(kCount);
  rec->add_option("--out", args->out, "Golden file to write")->required()->check(kPath);
  auto* chk = cmd->add_subcommand(
      "check",
      "Replay a golden file: 'identical' (exit 0), the first difference (exit 1), or an error (exit 2)");
  chk->add_option("file", args->file, "The golden file")->required()->check(kPath);
  return [cmd, rec, chk, args]() -> int {
    if (!cmd->parsed()) return -1;
    if (rec->parsed()) {
      use_scenario(*rec, args->world, &args->seed);
      return record(*args);
    }
    if (!chk->parsed()) return -1;
    // Exit 1 means "differs": every error of a check exits 2, so that CI tells the two apart.
    try {
      return check(*args);
    } catch (const std::filesystem::filesystem_error& e) {
      throw CommandError(fmt::format("'{}': {}", quote_path(e.path1().string()), e.code().message()),
                         kCheckErrorStatus);
    } catch (const std::bad_alloc&) {
      throw CommandError("out of memory", kCheckErrorStatus);
    } catch (const std::exception& e) {
      throw CommandError(e.what(), kCheckErrorStatus);
    }
  };
}

}  // namespace rpb::app
