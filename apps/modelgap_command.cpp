#include "modelgap_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_options.h"
#include "rpb/learning/model_gap.h"
#include "rpb/learning/offline.h"
#include "rpb/learning/planning.h"
#include "rpb/learning/preferences.h"
#include "rpb/learning/protocol.h"
#include "rpb/learning/sql.h"
#include "rpb/runs/output.h"
#include "rpb/worlds/input.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/registry.h"

namespace rpb::app {
namespace {

struct ModelGapArgs {
  std::string world = "all";
  std::vector<std::string> settings;  // empty: all
  int episodes = 1000;
  std::uint64_t seed = 0;
  std::string algo = "rpb";  // empty: no learned policy
  int train_episodes = RunConfig{}.episodes_per_preference;
  std::string out;  // empty: stdout
};

// A named setting of the dynamics (docs/measurements.md, "The model gap", says why each). A `sloped`
// setting plays on the world's sloped map and is left out for a world without one.
struct Setting {
  const char* name = nullptr;
  void (*apply)(WorldOptions&) = nullptr;
  bool sloped = false;
};

void force(PhysicsSettings& p) { p.dynamics = Dynamics::kForce; }

constexpr Setting kSettings[] = {
    {"grid", [](WorldOptions& o) { o.backend = Backend::kGrid; }},
    {"servo", [](WorldOptions& o) { o.physics.dynamics = Dynamics::kServo; }},
    {"force", [](WorldOptions& o) { force(o.physics); }},
    {"force-noiseless",
     [](WorldOptions& o) {
       force(o.physics);
       o.physics.force.direction_noise = 0;
       o.physics.force.magnitude_noise = 0;
     }},
    {"force-low-friction",
     [](WorldOptions& o) {
       force(o.physics);
       o.physics.force.friction = 2;
     }},
    {"force-weak-thrust",
     [](WorldOptions& o) {
       force(o.physics);
       o.physics.force.thrust = 10;
     }},
    {"force-high-noise",
     [](WorldOptions& o) {
       force(o.physics);
       o.physics.force.direction_noise = 0.3;
       o.physics.force.magnitude_noise = 0.3;
     }},
    // The world's sloped map: its floors are felt by the force dynamics and ignored by the plan,
    // which is the flat map's.
    {"force-slopes",
     [](WorldOptions& o) {
       force(o.physics);
       const std::string_view map = world_definition(o.name).sloped_map;
       o.layout = parse_map(canonical_map_text(map), fmt::format("maps/{}.map", map));
     },
     true},
};

std::string setting_names() {
  std::string names;
  for (const Setting& s : kSettings) names += fmt::format("{}{}", names.empty() ? "" : ", ", s.name);
  return names;
}

std::string joined(const Vector& v) {
  return fmt::format("{}", fmt::join(v.data(), v.data() + v.size(), " "));
}

std::string row(const std::string& world, const char* setting, const std::string& policy, const Vector& w,
                const PlayStats& s, double planned) {
  return fmt::format("{},{},{},{},{},{},{:.6f},{:.6f},{:.6f}\n", world, setting, policy, joined(w),
                     s.episodes, joined(s.mean), s.scalarized, s.standard_error, planned);
}

int execute(const ModelGapArgs& a) {
  const std::vector<std::string> worlds =
      a.world == "all" ? paper_worlds() : std::vector<std::string>{a.world};
  for (const std::string& w : worlds) world_definition(w);  // an unknown world: one line naming the known
  std::vector<const Setting*> settings;
  for (const Setting& s : kSettings)
    if (a.settings.empty() || std::find(a.settings.begin(), a.settings.end(), s.name) != a.settings.end())
      settings.push_back(&s);
  for (const std::string& s : a.settings)
    if (std::none_of(std::begin(kSettings), std::end(kSettings),
                     [&](const Setting& k) { return s == k.name; }))
      throw std::invalid_argument(
          fmt::format("unknown setting '{}' (expected {})", excerpt(s), setting_names()));
  std::optional<Algorithm> algorithm;
  if (!a.algo.empty() && !(algorithm = parse_algorithm(a.algo)))
    throw std::invalid_argument(fmt::format(
        "unknown algorithm '{}' (expected rpb, sql, sql-keep, ols, tlo or rfpb)", excerpt(a.algo)));

  std::string csv = "world,setting,policy,w,episodes,return,scalarized,standard_error,planned\n";
  for (const std::string& name : worlds) {
    const double gamma = default_gamma(name);
    const WorldOptions base{.name = name, .backend = Backend::kBullet, .fixed_start = true};
    const Layout layout = make_world(base)->layout();
    if (const std::string problem = planning_problem(layout); !problem.empty())
      throw std::invalid_argument(problem);
    std::vector<Vector> prefs;
    for (const Vector& w : default_schedule(name))
      if (std::find(prefs.begin(), prefs.end(), w) == prefs.end()) prefs.push_back(w);
    std::vector<PlannedPolicy> plans;
    plans.reserve(prefs.size());
    for (const Vector& w : prefs) plans.push_back(plan_policy(layout, w, gamma));
    for (const Setting* setting : settings) {
      WorldOptions options = base;
      if (setting->sloped && world_definition(name).sloped_map.empty()) continue;
      setting->apply(options);
      const auto world = make_world(options);
      for (std::size_t i = 0; i < prefs.size(); ++i)
        csv += row(name, setting->name, "plan", prefs[i],
                   play_policy(*world, planned_play(plans[i]), prefs[i], gamma, a.episodes, a.seed),
                   plans[i].plan.scalarized);
      if (!algorithm) continue;
      const RunConfig config{.world = options,
                             .algorithm = *algorithm,
                             .sql = {.gamma = gamma},
                             .preferences = default_schedule(name),
                             .episodes_per_preference = a.train_episodes,
                             .eval_episodes = 0,
                             .quality = false};
      const RunResult run = run_once(config, a.seed);
      for (std::size_t i = 0; i < prefs.size(); ++i) {
        const int chosen = run.coverage.select(prefs[i]);
        if (chosen < 0) throw std::runtime_error("the algorithm learned no policy");
        const SteppingStone& stone = run.coverage.policies[static_cast<std::size_t>(chosen)];
        const PlayPolicy learned = [&stone](const World&, int state, int, Rng& rng) {
          return stone_action(stone, state, rng);
        };
        csv +=
            row(name, setting->name, std::string(algorithm_name(*algorithm)), prefs[i],
                play_policy(*world, learned, prefs[i], gamma, a.episodes, a.seed), plans[i].plan.scalarized);
      }
    }
  }
  write_output(a.out, csv);
  return 0;
}

}  // namespace

std::function<int()> add_modelgap_command(CLI::App& app) {
  auto args = std::make_shared<ModelGapArgs>();
  auto* cmd = app.add_subcommand(
      "modelgap",
      "Play the grid model's exact plan and a learned policy in servo and force dynamics (the model gap)");
  cmd->add_option("--world", args->world, "World, or all (the paper's three)")->capture_default_str();
  cmd->add_option("--settings", args->settings, "Settings to play in (default: all): " + setting_names())
      ->delimiter(',');
  cmd->add_option("--episodes", args->episodes, "Episodes played per policy, setting and preference")
      ->check(count_in(1, kMaxEvalEpisodes * 10))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the plays and of the learning run")
      ->check(kCount)
      ->capture_default_str();
  cmd->add_option("--algo", args->algo, "Algorithm of the learned policy; empty: none")
      ->capture_default_str();
  cmd->add_option("--train-episodes", args->train_episodes, "Learning episodes per preference")
      ->check(count_in(1, kMaxEpisodesPerPreference))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "CSV file to write (default: stdout)")->check(kPath);
  return [cmd, args]() -> int { return cmd->parsed() ? execute(*args) : -1; };
}

}  // namespace rpb::app
