// The experiment design: the paper's cells and runs, paired seeds, the RPB settings of the
// comparisons, conditions that repeat another's runs, and the files a plan and a unit are kept in.
#include "rpb/learning/experiment.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "rpb/learning/experiment_records.h"

namespace rpb {
namespace {

ExperimentPlan plan_of(std::vector<std::string> experiments, const char* world,
                       Preset preset = Preset::kPaper, const char* scale = "paper") {
  return {.experiments = std::move(experiments),
          .worlds = {world},
          .backend = Backend::kGrid,
          .scale = scale,
          .preset = preset,
          .seed = 3};
}

const Cell& find(const std::vector<Cell>& cells, const std::string& experiment,
                 const std::string& condition) {
  for (const Cell& c : cells)
    if (c.experiment == experiment && c.condition == condition) return c;
  throw std::logic_error("no cell " + experiment + "/" + condition);
}

TEST(ExperimentDesign, ThePaperScaleHasThePapersConditionsAndRuns) {
  const auto cells = make_cells(plan_of(programme(), "sar"), {});
  std::map<std::string, int> conditions, runs;
  for (const Cell& c : cells) ++conditions[c.experiment], runs[c.experiment] = c.runs;
  EXPECT_EQ(conditions["phi"], 10);
  EXPECT_EQ(conditions["robustness"], 5);
  EXPECT_EQ(conditions["distance"], 40);   // four distances, ten thresholds each
  EXPECT_EQ(conditions["stationary"], 7);  // five algorithms and two controls (sql-keep, rpb-never)
  EXPECT_EQ(conditions["nonstationary"], 7);
  EXPECT_EQ(conditions["baselines"], 2);
  EXPECT_EQ(runs["phi"], 15);
  EXPECT_EQ(runs["stationary"], 30);
  const Cell& moving = find(cells, "nonstationary", "ols");
  EXPECT_EQ(moving.config.world.relocation.every_episodes, 100);
  EXPECT_EQ(moving.config.world.relocation.fraction, 0.25);
  EXPECT_TRUE(moving.config.world.random_layout);
  EXPECT_EQ(moving.config.episodes_per_preference, 800);
  EXPECT_EQ(find(cells, "baselines", "sql-keep").random_schedule, 9);
  EXPECT_EQ(find(cells, "phi", "phi-0.15").config.rpb.phi, 0.15);
}

TEST(ExperimentDesign, PaperComparisonsRunThePapersRpb) {
  const auto cells = make_cells(plan_of({"stationary"}, "sar"), {});
  const RunConfig& rpb = find(cells, "stationary", "rpb").config;
  EXPECT_EQ(rpb.rpb.phi, 0.25);
  EXPECT_EQ(rpb.rpb.distance, Distance::kEuclidean);
  EXPECT_EQ(rpb.rpb.robustness, Robustness::kStability);
  EXPECT_EQ(rpb.sql.init, kPaperInit);
  EXPECT_EQ(rpb.world.state, StateEncoding::kPaper);
  EXPECT_EQ(find(cells, "stationary", "sql").config.sql.init, kPaperInit);
}

TEST(ExperimentDesign, TunedComparisonsTakeTheBestOfTheSweeps) {
  const ExperimentPlan plan = plan_of({"stationary"}, "dst", Preset::kTuned);
  // Fake sweeps: iod has the best sum of medians; the cosine threshold 0.1131.. the lowest loss.
  const SweepMean sweeps = [](const Cell& c, const std::string& measure) -> std::optional<double> {
    if (measure == "sum_median") return c.condition == "iod" ? 10.0 : 1.0;
    return c.condition.rfind("cosine-phi-0.113", 0) == 0 ? 0.5 : 2.0;
  };
  const RpbChoice choice = comparison_rpb(plan, "dst", sweeps);
  EXPECT_EQ(choice.source, "this plan's sweeps");
  EXPECT_EQ(choice.rpb.robustness, Robustness::kIod);
  EXPECT_EQ(choice.rpb.distance, Distance::kCosine);
  EXPECT_NEAR(choice.rpb.phi, 0.1131, 1e-4);
  const std::vector<Cell> cells = make_cells(plan, sweeps);
  const RunConfig& rpb = find(cells, "stationary", "rpb").config;
  EXPECT_EQ(rpb.rpb.distance, Distance::kCosine);
  EXPECT_EQ(rpb.sql.init.kind, InitKind::kOptimistic);
  // Without the sweeps the tuned comparisons fall back to the paper's settings, and say so.
  const RpbChoice fallback =
      comparison_rpb(plan, "dst", [](const Cell&, const std::string&) { return std::nullopt; });
  EXPECT_EQ(fallback.source, "paper (sweeps not found)");
  EXPECT_EQ(fallback.rpb.phi, 0.15);
}

TEST(ExperimentDesign, EachDistanceIsSweptOnItsOwnScale) {
  const auto cells = make_cells(plan_of({"distance"}, "dst"), {});
  // Euclidean keeps the paper's grid; Manhattan, exactly sqrt(2) times Euclidean for two
  // objectives, gets the grid times sqrt(2).
  EXPECT_EQ(find(cells, "distance", "euclidean-phi-0.5").config.rpb.phi, 0.5);
  EXPECT_NEAR(find(cells, "distance", "manhattan-phi-0.7071").config.rpb.phi, 0.5 * std::sqrt(2.0), 1e-12);
  // At Euclidean 0.5 only P6->P7 crosses phi, the schedule's first significant change, at which
  // RPB hands back the policy it has just stored: never a bootstrap, so the condition runs as a
  // labelled data point (so does Manhattan's 0.7071, the same decisions). Every threshold below
  // keeps a bootstrap and no label.
  const Cell& never = find(cells, "distance", "euclidean-phi-0.5");
  EXPECT_NE(never.never_hands_over.find("hands over another policy"), std::string::npos);
  EXPECT_TRUE(never.skipped.empty());
  EXPECT_TRUE(never.config.control);
  for (const char* kept : {"euclidean-phi-0.05", "euclidean-phi-0.25", "euclidean-phi-0.45"}) {
    EXPECT_TRUE(find(cells, "distance", kept).skipped.empty()) << kept;
    EXPECT_TRUE(find(cells, "distance", kept).never_hands_over.empty()) << kept;
    EXPECT_FALSE(find(cells, "distance", kept).config.control) << kept;
  }
}

TEST(ExperimentDesign, TheComparisonsCarryTheControlsOfBootstrapping) {
  const ExperimentPlan plan = plan_of({"phi", "stationary", "nonstationary"}, "dst", Preset::kPaper, "quick");
  const auto cells = make_cells(plan, {});
  // The phi sweep keeps 0.50, where RPB never hands over a policy, as a labelled data point.
  EXPECT_TRUE(find(cells, "phi", "phi-0.50").skipped.empty());
  EXPECT_FALSE(find(cells, "phi", "phi-0.50").never_hands_over.empty());
  for (const char* e : {"stationary", "nonstationary"}) {
    const Cell& keep = find(cells, e, "sql-keep");
    EXPECT_EQ(keep.config.algorithm, Algorithm::kSqlKeep) << e;
    EXPECT_EQ(keep.config.world.random_layout, find(cells, e, "rpb").config.world.random_layout) << e;
    EXPECT_EQ(keep.config.world.relocation.every_episodes,
              find(cells, e, "rpb").config.world.relocation.every_episodes)
        << e;
    EXPECT_TRUE(keep.skipped.empty() && keep.never_hands_over.empty()) << e;
    const Cell& never = find(cells, e, "rpb-never");
    EXPECT_EQ(never.config.algorithm, Algorithm::kRpb) << e;
    EXPECT_EQ(never.config.rpb.phi, std::sqrt(2.0)) << e;  // the largest Euclidean distance of two weights
    EXPECT_TRUE(never.skipped.empty() && never.config.control) << e;
    EXPECT_FALSE(never.never_hands_over.empty()) << e;
    EXPECT_TRUE(find(cells, e, "rpb").never_hands_over.empty()) << e;  // the comparison's RPB bootstraps
    EXPECT_EQ(unit_seed(plan, never, 1), unit_seed(plan, find(cells, e, "rpb"), 1)) << e;  // paired
  }
  // The control runs (it is not refused as an RPB that never bootstraps) and hands over nothing.
  const Cell& never = find(cells, "nonstationary", "rpb-never");
  const std::uint64_t seed = unit_seed(plan, never, 0);
  const RunResult r = run_once(unit_config(never, seed), seed);
  ASSERT_EQ(r.bootstrapped.size(), 8u);
  for (int b : r.bootstrapped) EXPECT_EQ(b, 0);
}

TEST(ExperimentDesign, ConditionsMarkedAsTwinsGiveExactlyTheirTwinsRuns) {
  const ExperimentPlan plan = plan_of({"distance"}, "dst", Preset::kTuned, "quick");
  const auto cells = make_cells(plan, {});
  int twins = 0;
  for (const Cell& c : cells) {
    if (c.same_as.empty()) continue;
    ++twins;
    const auto [experiment, condition] = c.source();
    const Cell& twin = find(cells, experiment, condition);
    EXPECT_NE(c.config.rpb.phi, twin.config.rpb.phi);
    const std::uint64_t seed = unit_seed(plan, c, 0);
    EXPECT_EQ(seed, unit_seed(plan, twin, 0));
    const RunResult a = run_once(unit_config(c, seed), seed), b = run_once(unit_config(twin, seed), seed);
    ASSERT_EQ(a.episodes.size(), b.episodes.size());
    for (std::size_t e = 0; e < a.episodes.size(); ++e)
      ASSERT_EQ(a.episodes[e].scalarized, b.episodes[e].scalarized);
    EXPECT_EQ(a.bootstrapped, b.bootstrapped);
  }
  EXPECT_GE(twins, 9);  // at least every Hamming threshold but one (it takes only the values 0, 0.5 and 1)
}

TEST(ExperimentDesign, TheSweepsShareSeedsAndTheirCommonConditionsRunOnce) {
  const ExperimentPlan plan = plan_of({"phi", "robustness", "distance"}, "dst");
  const auto cells = make_cells(plan, {});
  // The paper's phi for dst is 0.15: stability there is the phi sweep's 0.15 condition, and the
  // distance sweep's Euclidean grid is the phi sweep itself.
  EXPECT_EQ(find(cells, "robustness", "stability").same_as, "phi/phi-0.15");
  EXPECT_EQ(find(cells, "distance", "euclidean-phi-0.05").same_as, "phi/phi-0.05");
  EXPECT_EQ(find(cells, "robustness", "iod").same_as, "");
  EXPECT_EQ(unit_seed(plan, find(cells, "phi", "phi-0.05"), 2),
            unit_seed(plan, find(cells, "distance", "cosine-phi-0.1131"), 2));
}

TEST(ExperimentDesign, RunsArePairedAcrossConditionsButNotAcrossRuns) {
  const ExperimentPlan plan = plan_of({"stationary"}, "rg");
  const auto cells = make_cells(plan, {});
  EXPECT_EQ(unit_seed(plan, cells[0], 4), unit_seed(plan, cells[3], 4));
  EXPECT_NE(unit_seed(plan, cells[0], 4), unit_seed(plan, cells[0], 5));
  ExperimentPlan other = plan;
  other.seed = 4;
  EXPECT_NE(unit_seed(plan, cells[0], 4), unit_seed(other, cells[0], 4));
  EXPECT_EQ(unit_path(cells[0], 4), "stationary/rg/rpb/run-004.json");
}

TEST(ExperimentFiles, APlanReadsBackEqual) {
  const ExperimentPlan plan = plan_of(programme(), "sar", Preset::kTuned, "quick");
  EXPECT_EQ(decode_plan(encode_plan(plan), "plan.json"), plan);
  EXPECT_THROW(decode_plan("{\"experiments\": [\"phi\"]}", "plan.json"), ExperimentFileError);
  std::string text = encode_plan(plan);
  text.replace(text.find("\"grid\""), 6, "\"ode\"");
  try {
    decode_plan(text, "plan.json");
    FAIL() << "an unknown backend was accepted";
  } catch (const ExperimentFileError& e) {
    EXPECT_STREQ(e.what(), "plan.json: not a valid plan: unknown backend 'ode'");
  }
}

TEST(ExperimentFiles, AUnitRecordReadsBackEqualAndRefusesInconsistentLists) {
  const ExperimentPlan plan = plan_of({"stationary"}, "dst", Preset::kPaper, "quick");
  const auto cells = make_cells(plan, {});
  const Cell& cell = find(cells, "stationary", "rpb");
  const std::uint64_t seed = unit_seed(plan, cell, 1);
  const RunConfig config = unit_config(cell, seed);
  const UnitRecord u = unit_record(plan, cell, 1, config, run_once(config, seed));
  EXPECT_EQ(u.plan, plan_settings(plan));
  EXPECT_EQ(u.preferences.size(), 9u);
  EXPECT_EQ(u.greedy_end.size(), 9u);
  EXPECT_EQ(u.rpb_distance, "euclidean");
  ASSERT_TRUE(u.quality.has_value());
  EXPECT_EQ(decode_unit(encode_unit(u), "run-001.json"), u);
  UnitRecord broken = u;
  broken.loss.pop_back();
  EXPECT_THROW(decode_unit(encode_unit(broken), "run-001.json"), ExperimentFileError);
  EXPECT_THROW(decode_unit("{}", "run-001.json"), ExperimentFileError);
  EXPECT_THROW(decode_unit("not json", "run-001.json"), ExperimentFileError);
}

TEST(ExperimentFiles, APlanDifferenceNamesTheFirstDifferingFieldRecordedValueFirst) {
  const ExperimentPlan plan = plan_of({"phi", "stationary"}, "dst");
  EXPECT_EQ(plan_difference(plan, plan), "");
  ExperimentPlan other = plan;
  other.backend = Backend::kBullet;
  other.seed = 7;
  EXPECT_EQ(plan_difference(other, plan), "backend bullet, not grid");
  other.worlds = {"rg", "sar"};
  EXPECT_EQ(plan_difference(other, plan), "worlds rg,sar, not dst");
  EXPECT_EQ(plan_difference(plan_settings(plan), plan_settings(plan)), "");
  EXPECT_EQ(plan_settings(plan).experiments.size(), 0u);
  EXPECT_EQ(plan_settings(plan).seed, 3u);
}

class UnitMismatch : public ::testing::Test {
 protected:
  const ExperimentPlan plan = plan_of({"stationary"}, "dst", Preset::kPaper, "quick");
  const std::vector<Cell> cells = make_cells(plan, {});
  const Cell& cell = find(cells, "stationary", "rpb");
  const RunConfig config = unit_config(cell, unit_seed(plan, cell, 1));
  const UnitRecord unit = unit_record(plan, cell, 1, config, run_once(config, unit_seed(plan, cell, 1)));
};

TEST_F(UnitMismatch, AUnitOfItsPlanInItsPlaceIsItsCellsRun) {
  EXPECT_EQ(plan_mismatch(unit, plan, "stationary/dst/rpb/run-001.json"), "");
  EXPECT_EQ(unit_mismatch(unit, plan, cell, 1), "");
}

TEST_F(UnitMismatch, AUnitOfAnotherPlanNamesTheFirstDifferingSetting) {
  ExperimentPlan bullet = plan;
  bullet.backend = Backend::kBullet;
  bullet.ticks_per_action = 8;
  EXPECT_EQ(unit_mismatch(unit, bullet, cell, 1), "a run of another plan (backend grid, not bullet)");
  ExperimentPlan seven = plan;
  seven.seed = 7;
  EXPECT_EQ(plan_mismatch(unit, seven, "stationary/dst/rpb/run-001.json"),
            "a run of another plan (seed 3, not 7)");
  ExperimentPlan tuned = plan;
  tuned.preset = Preset::kTuned;
  EXPECT_EQ(unit_mismatch(unit, tuned, cell, 1), "a run of another plan (config paper, not tuned)");
  UnitRecord forged = unit;
  forged.seed += 1;
  EXPECT_EQ(unit_mismatch(forged, plan, cell, 1),
            fmt::format("a run of another plan (unit seed {}, not {})", unit.seed + 1, unit.seed));
}

TEST_F(UnitMismatch, AUnitInAnotherUnitsPlaceIsNamed) {
  EXPECT_EQ(plan_mismatch(unit, plan, "stationary/dst/rpb/run-002.json"),
            "the record of another unit (run 1 of stationary/dst/rpb)");
  EXPECT_EQ(unit_mismatch(unit, plan, cell, 2), "the record of another unit (run 1 of stationary/dst/rpb)");
  EXPECT_EQ(unit_mismatch(unit, plan, find(cells, "stationary", "sql"), 1),
            "the record of another unit (run 1 of stationary/dst/rpb)");
}

TEST_F(UnitMismatch, AUnitOfOtherSettingsOfItsCellIsRefused) {
  UnitRecord other = unit;
  other.algorithm = "sql";
  EXPECT_EQ(unit_mismatch(other, plan, cell, 1), "a run of another plan (algorithm sql, not rpb)");
  other = unit;
  other.rpb_phi = 0.3;
  EXPECT_EQ(unit_mismatch(other, plan, cell, 1),
            "a run of another plan (RPB euclidean phi 0.3 stability, not euclidean phi 0.15 stability)");
  other = unit;
  other.state = "markov";
  EXPECT_EQ(unit_mismatch(other, plan, cell, 1), "a run of another plan (state encoding markov, not paper)");
  other = unit;
  other.preferences[0] = {0.5, 0.5};
  EXPECT_EQ(unit_mismatch(other, plan, cell, 1), "a run of another plan (another preference schedule)");
}

}  // namespace
}  // namespace rpb
