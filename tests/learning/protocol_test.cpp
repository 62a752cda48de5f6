// The protocol: Gamma_c, Gamma_l and the loss from the episodes, thread-count independence, and a
// pinned result hash of a short fixed-seed run per world.
#include "rpb/learning/protocol.h"

#include <gtest/gtest.h>

#include <atomic>
#include <bit>

#include "rpb/learning/preferences.h"
#include "rpb/worlds/checksum.h"
#include "rpb/worlds/map_file.h"

namespace rpb {
namespace {

// Values computed from the published fronts agree with the learners' to this (sums of doubles).
constexpr double kValueTolerance = 1e-9;

RunConfig short_config(const char* world, Backend backend) {
  return RunConfig{.world = {.name = world, .backend = backend},
                   .preferences = {Vector{{0.66, 0.34}}, Vector{{0.33, 0.67}}, Vector{{0.88, 0.12}}},
                   .episodes_per_preference = 60,
                   .window = 10};
}

TEST(Protocol, GammaAndLossAreWindowMeansOfTheScalarizedReturns) {
  RunConfig config = short_config("dst", Backend::kGrid);
  config.rpb.phi = 0.15;
  const RunResult r = run_once(config, 3);
  ASSERT_EQ(r.episodes.size(), 180u);
  ASSERT_EQ(r.gamma_c.size(), 3u);
  ASSERT_EQ(r.loss.size(), 2u);
  for (int p = 0; p < 3; ++p) {
    double first = 0, last = 0;
    for (int e = 0; e < 10; ++e) {
      first += r.episodes[60 * static_cast<std::size_t>(p) + static_cast<std::size_t>(e)].scalarized;
      last += r.episodes[60 * static_cast<std::size_t>(p) + 50 + static_cast<std::size_t>(e)].scalarized;
    }
    EXPECT_DOUBLE_EQ(r.gamma_l[static_cast<std::size_t>(p)], first / 10);
    EXPECT_DOUBLE_EQ(r.gamma_c[static_cast<std::size_t>(p)], last / 10);
    for (int e = 0; e < 60; ++e) {
      const EpisodeRecord& ep = r.episodes[60 * static_cast<std::size_t>(p) + static_cast<std::size_t>(e)];
      EXPECT_EQ(ep.preference, p);
      EXPECT_DOUBLE_EQ(ep.scalarized, config.preferences[static_cast<std::size_t>(p)].dot(ep.returns));
    }
  }
  EXPECT_DOUBLE_EQ(r.loss[0], r.gamma_c[0] - r.gamma_l[1]);
  EXPECT_DOUBLE_EQ(r.loss[1], r.gamma_c[1] - r.gamma_l[2]);
}

TEST(Protocol, GreedyEvaluationLeavesTheOnlineRunUnchanged) {
  RunConfig with = short_config("sar", Backend::kGrid);
  with.eval_episodes = 5;
  RunConfig without = with;
  without.eval_episodes = 0;
  const RunResult a = run_once(with, 11), b = run_once(without, 11);
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t e = 0; e < a.episodes.size(); ++e) {
    EXPECT_EQ(a.episodes[e].steps, b.episodes[e].steps);
    EXPECT_EQ(a.episodes[e].scalarized, b.episodes[e].scalarized);
  }
  EXPECT_EQ(a.coverage, b.coverage);
  EXPECT_EQ(a.greedy_end.size(), 3u);
  EXPECT_EQ(a.greedy_start.size(), 3u);
  EXPECT_EQ(a.greedy_loss.size(), 2u);
  EXPECT_TRUE(b.greedy_end.empty());
}

TEST(Protocol, GreedyScoresOfDeepSeaTreasureMatchThePublishedFront) {
  // w_time 0.2: the 124 treasure in 19 steps is optimal, w . (-19, 124) = 95.4. At the change to
  // w_time 0.9 SQ-L keeping its policy starts from that policy: 0.9 * -19 + 0.1 * 124 = -4.7 under
  // the new preference. (RPB would be refused here: at a schedule's first significant change it
  // hands back the policy it has just stored.)
  RunConfig c{.world = {.name = "dst", .backend = Backend::kGrid},
              .algorithm = Algorithm::kSqlKeep,
              .preferences = {Vector{{0.2, 0.8}}, Vector{{0.9, 0.1}}},
              .episodes_per_preference = 800,
              .eval_episodes = 3};
  for (std::uint64_t seed : {1, 2, 3}) {
    const RunResult r = run_once(c, seed);
    EXPECT_NEAR(r.greedy_end[0], 95.4, kValueTolerance) << "seed " << seed;
    EXPECT_NEAR(r.greedy_start[1], -4.7, kValueTolerance) << "seed " << seed;
    EXPECT_NEAR(r.greedy_loss[0], 100.1, kValueTolerance) << "seed " << seed;
    EXPECT_EQ(r.bootstrapped, std::vector<int>{0});
  }
}

TEST(Protocol, RpbBootstrapsExactlyAtTheChangesBeyondPhi) {
  // The paper's schedule under the Euclidean distance: the changes P1->P2, P3->P4, P5->P6, P6->P7
  // and P7->P8 exceed 0.25 (0.47, 0.37, 0.34, 0.62, 0.33); the others do not (0.07, 0.20, 0.24).
  // At the first, P1->P2, the policy just stored (for 0.66) is the only one and is handed back:
  // no bootstrap. At the other four the nearest stored policy is another (0.66's for 0.54 and
  // 0.88, 0.28's for 0.44, 0.66's for 0.65), whichever way the robustness comparisons go.
  RunConfig c{.world = {.name = "sar", .backend = Backend::kGrid},
              .preferences = paper_preferences(),
              .episodes_per_preference = 10,
              .eval_episodes = 0};
  c.rpb.phi = 0.25;
  EXPECT_EQ(run_once(c, 5).bootstrapped, (std::vector<int>{0, 0, 1, 0, 1, 1, 1, 0}));
  EXPECT_EQ(bootstrapping_changes(Algorithm::kRpb, learner_config(c), c.preferences), 4);
  // At phi 0.5 only P6->P7 (0.62) crosses: the first significant change, so RPB never bootstraps.
  c.rpb.phi = 0.5;
  EXPECT_EQ(bootstrapping_changes(Algorithm::kRpb, learner_config(c), c.preferences), 0);
  EXPECT_NE(run_config_problem(c, make_world(c.world)->spec()).find("hands back the policy just stored"),
            std::string::npos);
  // At 0.45 P1->P2 (0.47) stores 0.66's policy; at P6->P7 its region holds 0.44 (distance 0.31):
  // if the current policy does not replace it, 0.66's policy is handed over to 0.88.
  c.rpb.phi = 0.45;
  EXPECT_EQ(bootstrapping_changes(Algorithm::kRpb, learner_config(c), c.preferences), 1);
  c.algorithm = Algorithm::kSql;
  EXPECT_EQ(run_once(c, 5).bootstrapped, (std::vector<int>(8, 0)));
}

TEST(Protocol, AnRpbThatNeverBootstrapsIsRefused) {
  // The largest cosine distance between consecutive preferences of the paper's schedule is 0.28.
  RunConfig c{.world = {.name = "sar", .backend = Backend::kGrid}, .preferences = paper_preferences()};
  c.rpb = {.distance = Distance::kCosine, .phi = 0.35};
  const std::string problem = run_config_problem(c, make_world(c.world)->spec());
  EXPECT_EQ(problem.rfind(
                "RPB would never bootstrap: no change of the schedule has a cosine distance above phi 0.35 "
                "(the largest is 0.2",
                0),
            0u)
      << problem;
  EXPECT_THROW(run_set(c, 1, 0, 1), std::invalid_argument);
  c.preferences.resize(1);  // a single preference has no change to bootstrap at
  EXPECT_EQ(run_config_problem(c, make_world(c.world)->spec()), "");
}

TEST(Protocol, TheWindowIsFiftyEpisodesOrTheWholeBlock) {
  RunConfig c;
  EXPECT_EQ(effective_window(c), 50);
  c.episodes_per_preference = 20;
  EXPECT_EQ(effective_window(c), 20);
  c.window = 7;
  EXPECT_EQ(effective_window(c), 7);
}

TEST(Protocol, RegretComparesWithTheUndiscountedOptimum) {
  // The window's returns are undiscounted. On the canonical RG layout the undiscounted optimum
  // collects both resources safely, (2, 0): w . (2, 0) = 2 w_0, whatever the learner's gamma.
  RunConfig c{.world = {.name = "rg", .backend = Backend::kGrid}, .sql = {.gamma = 0.95}};
  const auto oracle = learner_config(c).rpb.optimal_return;
  const Layout layout = make_world(c.world)->layout();
  EXPECT_NEAR(oracle(Vector{{0.3, 0.7}}, layout), 0.6, kValueTolerance);
  EXPECT_NEAR(oracle(Vector{{0.8, 0.2}}, layout), 1.6, kValueTolerance);
}

std::uint64_t result_hash(const std::vector<RunResult>& runs) {
  Fnv1a hash;
  auto add = [&](std::uint64_t v) { hash.add(v); };
  for (const RunResult& r : runs) {
    add(r.seed);
    for (const EpisodeRecord& ep : r.episodes) {
      add(static_cast<std::uint64_t>(ep.steps));
      add(std::bit_cast<std::uint64_t>(ep.scalarized));
    }
    for (const SteppingStone& s : r.coverage.policies)
      for (double q : s.table.q) add(std::bit_cast<std::uint64_t>(q));
  }
  return hash.value();
}

TEST(Protocol, ResultsDoNotDependOnTheNumberOfThreads) {
  const RunConfig config = short_config("rg", Backend::kGrid);
  EXPECT_EQ(result_hash(run_set(config, 5, 9, 1)), result_hash(run_set(config, 5, 9, 3)));
}

TEST(Protocol, AStoppedRunSetThrowsAndAnUnraisedFlagChangesNothing) {
  const RunConfig config = short_config("dst", Backend::kGrid);
  std::atomic<bool> stop{false};
  EXPECT_EQ(result_hash(run_set(config, 3, 9, 2, {}, &stop)), result_hash(run_set(config, 3, 9, 2)));
  // Raised by the progress callback at its first call, on the calling thread while runs work.
  int calls = 0;
  const auto raise = [&](const Progress&) { ++calls, stop.store(true); };
  RunConfig longer = config;
  longer.episodes_per_preference = 20000;
  EXPECT_THROW(run_set(longer, 50, 9, 2, raise, &stop), RunSetStopped);
  EXPECT_GE(calls, 1);
  stop.store(true);
  EXPECT_THROW(run_set(config, 3, 9, 2, {}, &stop), RunSetStopped);
}

TEST(Protocol, BadConfigsAreRejectedBeforeAnyRun) {
  RunConfig config = short_config("dst", Backend::kGrid);
  config.window = 61;
  EXPECT_THROW(run_set(config, 1, 0, 1), std::invalid_argument);
  config = short_config("dst", Backend::kGrid);
  config.preferences.push_back(Vector{{0.7, 0.7}});
  EXPECT_THROW(run_set(config, 1, 0, 1), std::invalid_argument);
  config = short_config("dst", Backend::kGrid);
  config.rpb.phi = 1.5;  // beyond sqrt(2)
  EXPECT_EQ(run_config_problem(config, make_world(config.world)->spec()),
            "phi 1.5 is beyond the largest euclidean distance two preferences can have (1.414)");
}

TEST(Protocol, RunsThatPlanAreRefusedOnLayoutsBeyondThePlanningBudget) {
  std::string map = "world sar\nmap\nS" + std::string(59, '.') + "VVVV\n";
  for (int r = 1; r < 64; ++r) map += std::string(64, '.') + "\n";
  RunConfig config = short_config("sar", Backend::kGrid);
  config.world.layout = parse_map(map + "end\n", "big.map");
  const WorldSpec spec = make_world(config.world)->spec();
  EXPECT_NE(run_config_problem(config, spec)
                .find("beyond the budget of 2e+08 (the coverage-set quality plans over it)"),
            std::string::npos);
  config.quality = false;
  EXPECT_EQ(run_config_problem(config, spec), "");
  config.rpb.robustness = Robustness::kRegret;
  EXPECT_NE(run_config_problem(config, spec).find("(the regret metric plans over it)"), std::string::npos);
}

struct Pinned {
  const char* world;
  Backend backend;
  Algorithm algorithm;
  std::uint64_t hash;  // regenerated only on purpose, in a commit that says why
  friend void PrintTo(const Pinned& p, std::ostream* os) {
    *os << p.world << "/" << backend_name(p.backend) << "/" << algorithm_name(p.algorithm);
  }
};

class PinnedRun : public ::testing::TestWithParam<Pinned> {};

TEST_P(PinnedRun, ShortFixedSeedRunMatchesItsPinnedHash) {
  RunConfig config = short_config(GetParam().world, GetParam().backend);
  config.algorithm = GetParam().algorithm;
  const std::uint64_t h = result_hash(run_set(config, 2, 2026, 2));
  EXPECT_EQ(h, GetParam().hash) << std::hex << "actual 0x" << h;
}

INSTANTIATE_TEST_SUITE_P(
    Worlds, PinnedRun,
    ::testing::Values(Pinned{"sar", Backend::kGrid, Algorithm::kRpb, 0x168bd2e95efe8c44},
                      Pinned{"sar", Backend::kBullet, Algorithm::kRpb, 0x2dd5f4825803a08d},
                      Pinned{"dst", Backend::kGrid, Algorithm::kRpb, 0x8bf76e1f3bcec51b},
                      Pinned{"dst-convex", Backend::kBullet, Algorithm::kSql, 0xfcc44536cc59a7ca},
                      Pinned{"rg", Backend::kGrid, Algorithm::kSqlKeep, 0x681ddde07b75261e},
                      Pinned{"rg", Backend::kBullet, Algorithm::kRpb, 0xd0d525c61289d0dc}),
    [](const auto& info) {
      std::string name = std::string(info.param.world) + "_" + std::string(backend_name(info.param.backend)) +
                         "_" + std::string(algorithm_name(info.param.algorithm));
      for (auto& c : name)
        if (c == '-') c = '_';
      return name;
    });

TEST(Protocol, EachEpisodeRecordsTheValueItsDriftDrew) {
  // Friction drifts in [2, 6] every 7 episodes, the east thruster in [0.5, 1] every 10: before
  // episode 7 (and 10) of the run nothing has been drawn, so the episodes hold the defaults
  // (4 /s, factor 1); a value changes only where its schedule draws, and stays within its range.
  RunConfig config = short_config("dst", Backend::kBullet);
  config.world.physics.dynamics = Dynamics::kForce;
  config.world.drift = {
      {.parameter = DriftParameter::kFriction, .low = 2, .high = 6, .every_episodes = 7},
      {.parameter = DriftParameter::kThruster, .low = 0.5, .high = 1, .every_episodes = 10}};
  config.episodes_per_preference = 15;
  config.eval_episodes = 0;
  config.quality = false;
  const RunResult r = run_once(config, 5);
  ASSERT_EQ(r.episodes.size(), 45u);
  const double low[2] = {2, 0.5}, high[2] = {6, 1}, initial[2] = {4, 1};
  const std::size_t every[2] = {7, 10};
  for (std::size_t e = 0; e < r.episodes.size(); ++e) {
    ASSERT_EQ(r.episodes[e].drift.size(), 2u);
    for (std::size_t d = 0; d < 2; ++d) {
      const double v = r.episodes[e].drift[d];
      if (e < every[d]) {
        EXPECT_EQ(v, initial[d]) << "episode " << e;
        continue;
      }
      EXPECT_GE(v, low[d]);
      EXPECT_LE(v, high[d]);
      if (e % every[d] != 0)
        EXPECT_EQ(v, r.episodes[e - 1].drift[d]) << "episode " << e;
      else
        EXPECT_NE(v, r.episodes[e - 1].drift[d])
            << "episode " << e;  // a fresh draw (equal with probability 0)
    }
  }
  // Without drift nothing is recorded.
  config.world.drift.clear();
  EXPECT_TRUE(run_once(config, 5).episodes.front().drift.empty());
}

}  // namespace
}  // namespace rpb
