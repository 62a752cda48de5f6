// Exact planning and the exact CCS against known answers: the published Deep Sea Treasure fronts,
// and small hand-computed layouts with fire, a detour, and victims that may die.
#include "rpb/learning/planning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rpb/learning/pareto.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/planning_model.h"

namespace rpb {
namespace {

constexpr double kTolerance = 1e-9;
constexpr double kSteps[10] = {1, 3, 5, 7, 8, 9, 13, 14, 17, 19};
constexpr double kConvex[10] = {0.7, 8.2, 11.5, 14.0, 15.1, 16.1, 19.6, 20.3, 22.4, 23.7};

TEST(ExactCcs, DeepSeaTreasureHasOnlyTheTwoEndsOfItsFront) {
  const auto ccs = exact_ccs(canonical_layout("dst"), 1.0);
  ASSERT_EQ(ccs.size(), 2u);
  EXPECT_EQ(ccs[0].value, (Vector{{-19.0, 124.0}}));
  EXPECT_EQ(ccs[1].value, (Vector{{-1.0, 1.0}}));
  // 124 in 19 steps is optimal up to w_time = 123 / 141.
  EXPECT_NEAR(ccs[0].weight_from[0], 0.0, kTolerance);
  EXPECT_NEAR(ccs[0].weight_to[0], 123.0 / 141.0, kTolerance);
  EXPECT_NEAR(ccs[1].weight_from[0], 123.0 / 141.0, kTolerance);
  EXPECT_NEAR(ccs[1].weight_to[0], 1.0, kTolerance);
}

TEST(ExactCcs, ThreeObjectiveResourceGatheringAgainstAHandComputation) {
  // rg3 (MO-Gymnasium's map): the gem alone in 10 actions (5 there, 5 back), the gold alone in 12
  // (around the enemy at (1,2): 6 there, 6 back), both in 18 (5 to the gem, 7 around both enemies
  // to the gold, 6 home), every route without meeting an enemy. A reward after n actions is
  // discounted by g^(n-1). Undiscounted, both resources dominate everything: one point, (0, 1, 1).
  const Layout rg3 = canonical_layout("rg3");
  const auto undiscounted = exact_ccs(rg3, 1.0);
  ASSERT_EQ(undiscounted.size(), 1u);
  EXPECT_TRUE(undiscounted[0].value.isApprox(Vector{{0.0, 1.0, 1.0}}, kTolerance));
  // With g = 0.99 the shorter routes to one resource pay off for lopsided weights: three points.
  const double g = 0.99;
  const std::vector<Vector> expected = {Vector{{0.0, std::pow(g, 17), std::pow(g, 17)}},
                                        Vector{{0.0, std::pow(g, 11), 0.0}},
                                        Vector{{0.0, 0.0, std::pow(g, 9)}}};
  const auto ccs = exact_ccs(rg3, g);
  ASSERT_EQ(ccs.size(), 3u);
  for (const Vector& e : expected) {
    bool found = false;
    for (const CcsPoint& p : ccs) found = found || (p.value - e).cwiseAbs().maxCoeff() < kTolerance;
    EXPECT_TRUE(found) << e.transpose();
  }
  // Each point is optimal at the corner weights listed with it: (0, 0.5, 0.5) picks both.
  for (const CcsPoint& p : ccs)
    for (const Vector& c : p.corners)
      for (const CcsPoint& q : ccs) EXPECT_GE(c.dot(p.value), c.dot(q.value) - kTolerance);
}

TEST(ExactCcs, ConvexDeepSeaTreasureDiscountedHasAllTenPoints) {
  const double g = 0.99;
  const auto ccs = exact_ccs(canonical_layout("dst-convex"), g);
  ASSERT_EQ(ccs.size(), 10u);
  // Ordered by increasing time weight: from the deepest treasure to the nearest.
  for (int k = 0; k < 10; ++k) {
    const int t = 9 - k;
    const double n = kSteps[t];
    EXPECT_NEAR(ccs[static_cast<std::size_t>(k)].value[0], -(1 - std::pow(g, n)) / (1 - g), 1e-9) << t;
    EXPECT_NEAR(ccs[static_cast<std::size_t>(k)].value[1], std::pow(g, n - 1) * kConvex[t], 1e-9) << t;
  }
}

TEST(ExactCcs, ConvexDeepSeaTreasureUndiscountedIsTheMinimalNine) {
  // (20.3, 14) lies exactly on the segment between (19.6, 13) and (22.4, 17).
  const auto ccs = exact_ccs(canonical_layout("dst-convex"), 1.0);
  ASSERT_EQ(ccs.size(), 9u);
  for (const auto& p : ccs) EXPECT_NE(p.value, (Vector{{-14.0, 20.3}}));
  EXPECT_EQ(ccs.front().value, (Vector{{-19.0, 23.7}}));
  EXPECT_EQ(ccs.back().value, (Vector{{-1.0, 0.7}}));
}

constexpr double kTreasure[10] = {1, 2, 3, 5, 8, 16, 24, 50, 74, 124};

TEST(ExactParetoFront, DeepSeaTreasureIsThePublishedFront) {
  // Every treasure by its shortest path, concave points included; discounted, -1 per action and
  // the treasure's value after the n-th. Ordered by increasing first objective: deepest first.
  // With g = 0.9 the treasure 24 (13 actions) is dominated by the 16 (9 actions): 4 more actions
  // cost time and 24 * 0.9^4 = 15.7 < 16. With 0.99 (24 * 0.99^4 = 23.1) all ten remain.
  for (const double g : {1.0, 0.99, 0.9}) {
    const auto front = exact_pareto_front(canonical_layout("dst"), g);
    std::vector<int> expected;
    for (int t = 9; t >= 0; --t)
      if (!(g == 0.9 && kTreasure[t] == 24)) expected.push_back(t);
    ASSERT_EQ(front.size(), expected.size()) << g;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const double n = kSteps[expected[k]];
      const double time = g == 1.0 ? -n : -(1 - std::pow(g, n)) / (1 - g);
      EXPECT_NEAR(front[k][0], time, 1e-9) << g << " " << k;
      EXPECT_NEAR(front[k][1], std::pow(g, n - 1) * kTreasure[expected[k]], 1e-9) << g << " " << k;
    }
  }
}

TEST(ExactParetoFront, AttackRiskGivesTwoPoints) {
  // The corridor of AttackRiskIsPricedByTheModel: fetching the gold is worth 0.81 gold for 0.19
  // expected attacks; staying home forever, nothing. Neither dominates the other; every other
  // policy (touching the enemy and turning back, waiting by the gold) is dominated by one of them.
  const Layout l = parse_map("world rg\nmap\n#G#\n#E#\n#H#\nend\n", "corridor");
  const auto front = exact_pareto_front(l, 1.0);
  ASSERT_EQ(front.size(), 2u);
  EXPECT_NEAR(front[0][0], 0.0, 1e-12);
  EXPECT_NEAR(front[0][1], 0.0, 1e-12);
  EXPECT_NEAR(front[1][0], 0.81, 1e-12);
  EXPECT_NEAR(front[1][1], -(0.1 + 0.9 * 0.1), 1e-12);
}

TEST(ExactParetoFront, HoldsTheConvexCoverageSetAndNoDominatedPoint) {
  for (const char* name : {"dst-convex", "rg3"}) {
    const Layout l = canonical_layout(name);
    const auto front = exact_pareto_front(l, 0.99);
    for (const auto& a : front) {
      for (const auto& b : front) {
        if (&a != &b) {
          EXPECT_FALSE((a.array() >= b.array()).all()) << name;
        }
      }
    }
    for (const CcsPoint& c : exact_ccs(l, 0.99)) {
      bool found = false;
      for (const auto& v : front) found = found || (v - c.value).cwiseAbs().maxCoeff() < 1e-9;
      EXPECT_TRUE(found) << name << " " << c.value.transpose();
    }
  }
}

TEST(Planning, FireOrDetourDependsOnTheWeight) {
  // Through the fire: 2 steps and -5; around it: 4 steps.
  const Layout l = parse_map("world sar\nmap\nSFV\n...\nend\n", "fire");
  const Plan careful = plan(l, Vector{{0.5, 0.5}}, 1.0);
  EXPECT_NEAR(careful.value[0], 0.0, kTolerance);
  EXPECT_NEAR(careful.value[1], -4.0, kTolerance);
  const Plan hasty = plan(l, Vector{{0.1, 0.9}}, 1.0);
  EXPECT_NEAR(hasty.value[0], -5.0, kTolerance);
  EXPECT_NEAR(hasty.value[1], -2.0, kTolerance);
  EXPECT_NEAR(hasty.scalarized, 0.1 * -5 + 0.9 * -2, kTolerance);
}

TEST(Planning, DeathTimesAreUniformOverTheDocumentedRange) {
  // A victim 31 steps down a corridor: rescued at 31 if its death time is >= 31 (70 of 76 equally
  // likely times), else the episode ends when it dies at 25..30. E[time] = -(165 + 31 * 70) / 76.
  std::string row0 = "S" + std::string(30, '.') + "V";
  const Layout l = parse_map("world sar\nmap\n" + row0 + "\n" + std::string(32, '#') + "\nend\n", "corridor");
  const Plan p = plan(l, Vector{{0.5, 0.5}}, 1.0);
  EXPECT_NEAR(p.value[1], -(165.0 + 31.0 * 70.0) / 76.0, 1e-9);
  EXPECT_NEAR(p.value[0], 0.0, kTolerance);
}

TEST(Planning, ResourceGatheringHasASafeRouteToBothResources) {
  const Plan p = plan(canonical_layout("rg"), Vector{{0.5, 0.5}}, 1.0);
  EXPECT_NEAR(p.value[0], 2.0, kTolerance);
  EXPECT_NEAR(p.value[1], 0.0, kTolerance);
}

TEST(Planning, AttackRiskIsPricedByTheModel) {
  // Home at the bottom, gold behind a fixed enemy in a one-cell-wide corridor: every route
  // touches the enemy once on the way up and once on the way back. P(no attack) = 0.9^2.
  const Layout l = parse_map("world rg\nmap\n#G#\n#E#\n#H#\nend\n", "corridor");
  const Plan p = plan(l, Vector{{0.5, 0.5}}, 1.0);
  EXPECT_NEAR(p.value[0], 0.81, 1e-12);
  EXPECT_NEAR(p.value[1], -(0.1 + 0.9 * 0.1), 1e-12);
}

// A sar map of 64 x 64 free cells with `victims` victims in its first row.
Layout open_sar(int victims) {
  std::string map = "world sar\nmap\nS" + std::string(static_cast<std::size_t>(63 - victims), '.') +
                    std::string(static_cast<std::size_t>(victims), 'V') + "\n";
  for (int r = 1; r < 64; ++r) map += std::string(64, '.') + "\n";
  return parse_map(map + "end\n", "open.map");
}

TEST(Planning, WorkIsEstimatedFromTheLayout) {
  // Free cells x 4 actions x horizon x extra states x outcomes: dst 61 free cells, rg 25 cells
  // with 4 carried sets and 2 outcomes, sar 69 free cells and 3^4 over its 4 victims.
  const auto work = [](const Layout& l) { return planning_model(l)->work(); };
  EXPECT_EQ(work(canonical_layout("dst")), 61.0 * 4 * 100);
  EXPECT_EQ(work(canonical_layout("rg")), 25.0 * 4 * 4 * 100 * 2);
  EXPECT_EQ(work(canonical_layout("sar")), 69.0 * 4 * 81 * 200);
  EXPECT_EQ(work(open_sar(4)), 4096.0 * 4 * 81 * 200);
}

TEST(Planning, LayoutsBeyondTheBudgetAreRefusedBeforePlanning) {
  EXPECT_EQ(planning_problem(canonical_layout("sar")), "");
  EXPECT_EQ(planning_problem(open_sar(3)), "");
  const std::string problem = planning_problem(open_sar(4));
  EXPECT_EQ(
      problem,
      "planning over this 64x64 sar layout would take about 2.65e+08 outcome evaluations per preference, "
      "beyond the budget of 2e+08");
  try {
    plan(open_sar(4), Vector{{0.5, 0.5}}, 1.0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(e.what(), problem);
  }
}

}  // namespace
}  // namespace rpb
