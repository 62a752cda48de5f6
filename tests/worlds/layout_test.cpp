// Cell geometry, the pure pose-to-cell function and the hazards' patrol motion.
#include "rpb/worlds/layout.h"

#include <gtest/gtest.h>

namespace rpb {
namespace {

Layout grid(int rows, int cols) {
  return Layout{.world = "sar",
                .rows = rows,
                .cols = cols,
                .solid = std::vector<std::uint8_t>(static_cast<std::size_t>(rows * cols), 0)};
}

TEST(CellGeometry, CentresAreAtColumnAndRowsFromTheBottom) {
  const Layout l = grid(3, 4);
  EXPECT_EQ(cell_center(l, l.cell(0, 0)), (Point{0, 2}));
  EXPECT_EQ(cell_center(l, l.cell(2, 3)), (Point{3, 0}));
}

TEST(CellGeometry, PoseRoundsToTheNearestCellAndClampsToTheGrid) {
  const Layout l = grid(3, 4);
  EXPECT_EQ(cell_at(l, {0.49, 2.0}), l.cell(0, 0));
  EXPECT_EQ(cell_at(l, {0.51, 2.0}), l.cell(0, 1));
  EXPECT_EQ(cell_at(l, {1.0, 1.51}), l.cell(0, 1));
  EXPECT_EQ(cell_at(l, {1.0, 1.49}), l.cell(1, 1));
  EXPECT_EQ(cell_at(l, {-0.7, -3.0}), l.cell(2, 0));
  EXPECT_EQ(cell_at(l, {9.0, 9.0}), l.cell(0, 3));
  for (int c = 0; c < l.cell_count(); ++c) EXPECT_EQ(cell_at(l, cell_center(l, c)), c);
}

TEST(CellGeometry, NeighboursFollowTheCompassAndStopAtTheEdge) {
  const Layout l = grid(3, 4);
  const int c = l.cell(1, 1);
  EXPECT_EQ(neighbour(l, c, kEast), l.cell(1, 2));
  EXPECT_EQ(neighbour(l, c, kWest), l.cell(1, 0));
  EXPECT_EQ(neighbour(l, c, kNorth), l.cell(0, 1));
  EXPECT_EQ(neighbour(l, c, kSouth), l.cell(2, 1));
  EXPECT_EQ(neighbour(l, l.cell(0, 0), kNorth), -1);
  EXPECT_EQ(neighbour(l, l.cell(0, 3), kEast), -1);
}

TEST(Patrol, HazardGoesBackAndForthOneCellPerPeriod) {
  const Item fire{.kind = ItemKind::kFire, .cell = 0, .path = {0, 1, 2}, .period = 2};
  const int expected[] = {0, 0, 1, 1, 2, 2, 1, 1, 0, 0, 1, 1, 2};
  for (int step = 0; step < 13; ++step) EXPECT_EQ(path_index_at(fire, step), expected[step]) << step;
}

TEST(Patrol, ContinuousPositionGlidesBetweenCellCentres) {
  const Layout l = grid(3, 4);
  const Item fire{.kind = ItemKind::kFire, .cell = 0, .path = {0, 1, 2}, .period = 2};
  EXPECT_EQ(item_position_at(l, fire, 0.0), (Point{0, 2}));
  EXPECT_EQ(item_position_at(l, fire, 1.0), (Point{0.5, 2}));
  EXPECT_EQ(item_position_at(l, fire, 4.0), (Point{2, 2}));
  EXPECT_EQ(item_position_at(l, fire, 5.5), (Point{1.25, 2}));
  const Item still{.kind = ItemKind::kFire, .cell = 5};
  EXPECT_EQ(item_position_at(l, still, 3.7), cell_center(l, 5));
}

TEST(Reachability, SolidCellsBlockAndStopsAreEnteredButNotCrossed) {
  Layout l = grid(1, 4);
  EXPECT_EQ(reachable_cells(l, 0), (std::vector<std::uint8_t>{1, 1, 1, 1}));
  const std::vector<std::uint8_t> stops{0, 1, 0, 0};
  EXPECT_EQ(reachable_cells(l, 0, stops), (std::vector<std::uint8_t>{1, 1, 0, 0}));
  l.solid[2] = 1;
  EXPECT_EQ(reachable_cells(l, 0), (std::vector<std::uint8_t>{1, 1, 0, 0}));
}

}  // namespace
}  // namespace rpb
