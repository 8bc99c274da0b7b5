#include <gtest/gtest.h>

#include <cmath>

#include "placard_discovery/grid_planner.hpp"

using namespace placard_discovery;

namespace {

Grid2D freeGrid(int w, int h) { return Grid2D(w, h, 0.05, 0.0, 0.0, 0); }

void wallColumn(Grid2D& g, int x, int y0, int y1) {
  for (int y = y0; y <= y1; ++y) g.at(x, y) = 100;
}

bool eightConnected(const std::vector<Cell>& p) {
  for (size_t i = 0; i + 1 < p.size(); ++i)
    if (std::max(std::abs(p[i + 1].x - p[i].x), std::abs(p[i + 1].y - p[i].y)) != 1) return false;
  return true;
}

}  // namespace

TEST(GridPlanner, StraightAndDiagonalShortestPaths) {
  Grid2D g = freeGrid(20, 20);
  PlannerOptions o;
  GridPath p = planPath(g, Cell{2, 3}, Cell{12, 3}, o);
  ASSERT_TRUE(p.found) << p.reason;
  EXPECT_EQ(p.cells.size(), 11u);
  EXPECT_NEAR(p.cost, 10.0, 1e-9);
  EXPECT_EQ(p.cells.front(), (Cell{2, 3}));
  EXPECT_EQ(p.cells.back(), (Cell{12, 3}));
  p = planPath(g, Cell{0, 0}, Cell{7, 4}, o);
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.cost, 4 * std::sqrt(2.0) + 3, 1e-9);  // octile distance on an empty grid
  EXPECT_TRUE(eightConnected(p.cells));
  p = planPath(g, Cell{5, 5}, Cell{5, 5}, o);
  ASSERT_TRUE(p.found);
  EXPECT_EQ(p.cells.size(), 1u);
}

TEST(GridPlanner, DetoursAroundAWallThroughTheGap) {
  // Wall at x = 10 from y = 0 to 17; the only gap is y = 18..19.
  Grid2D g = freeGrid(20, 20);
  wallColumn(g, 10, 0, 17);
  GridPath p = planPath(g, Cell{5, 2}, Cell{15, 2}, PlannerOptions{});
  ASSERT_TRUE(p.found);
  bool through_gap = false;
  for (const Cell& c : p.cells) {
    EXPECT_NE(g.at(c.x, c.y), 100);
    if (c.x == 10) through_gap = c.y >= 18;
  }
  EXPECT_TRUE(through_gap);
  // Known shortest: (5,2) -> (9,17)... diagonal up to the gap and back down.
  // Each side needs 16 rows up; 4 diagonal + 12 straight, then 2 across, same back:
  // octile((5,2)->(9,18)) + octile((9,18)->(11,18)) ... the search's cost equals the
  // best over the two gap rows, computed here by brute force over waypoints.
  double best = 1e9;
  for (int gy = 18; gy <= 19; ++gy) {
    auto oct = [](int dx, int dy) {
      dx = std::abs(dx); dy = std::abs(dy);
      return (std::sqrt(2.0) - 1) * std::min(dx, dy) + std::max(dx, dy);
    };
    best = std::min(best, oct(9 - 5, gy - 2) + 2 + oct(15 - 11, 2 - gy));
  }
  EXPECT_NEAR(p.cost, best, 1e-9);
}

TEST(GridPlanner, NoPathFailsWithAReason) {
  Grid2D g = freeGrid(20, 20);
  wallColumn(g, 10, 0, 19);
  GridPath p = planPath(g, Cell{5, 5}, Cell{15, 5}, PlannerOptions{});
  EXPECT_FALSE(p.found);
  EXPECT_NE(p.reason.find("no path"), std::string::npos);
  // Goal in a wall, outside the grid, in the inscribed zone, in unknown space.
  EXPECT_EQ(planPath(g, Cell{5, 5}, Cell{10, 5}, PlannerOptions{}).reason, "goal in an obstacle");
  EXPECT_FALSE(planPath(g, Cell{5, 5}, Cell{25, 5}, PlannerOptions{}).found);
  g.at(3, 3) = 99;
  EXPECT_EQ(planPath(g, Cell{5, 5}, Cell{3, 3}, PlannerOptions{}).reason, "goal too close to an obstacle");
  g.at(3, 3) = -1;
  EXPECT_EQ(planPath(g, Cell{5, 5}, Cell{3, 3}, PlannerOptions{}).reason, "goal in unknown space");
}

TEST(GridPlanner, NeverCutsACorner) {
  Grid2D g = freeGrid(5, 5);
  g.at(1, 0) = 100;
  g.at(0, 1) = 100;
  // (0,0) touches (1,1) only diagonally between two walls: no path.
  EXPECT_FALSE(planPath(g, Cell{0, 0}, Cell{1, 1}, PlannerOptions{}).found);
}

TEST(GridPlanner, UnknownIsBlockedUnlessAllowed) {
  Grid2D g = freeGrid(20, 5);
  for (int y = 0; y < 5; ++y) g.at(10, y) = -1;
  PlannerOptions o;
  EXPECT_FALSE(planPath(g, Cell{2, 2}, Cell{18, 2}, o).found);
  o.allow_unknown = true;
  EXPECT_TRUE(planPath(g, Cell{2, 2}, Cell{18, 2}, o).found);
}

TEST(GridPlanner, CostKeepsThePathAwayFromWalls) {
  // A wide corridor (y = 0..20) whose lower half has a cost: with cost_weight the path
  // between two low points bends up into the free half; with weight 0 it stays straight.
  Grid2D g = freeGrid(60, 21);
  for (int y = 0; y <= 8; ++y)
    for (int x = 0; x < 60; ++x) g.at(x, y) = int8_t(80 - 8 * y);
  PlannerOptions o;
  o.cost_weight = 3.0;
  GridPath p = planPath(g, Cell{2, 1}, Cell{57, 1}, o);
  ASSERT_TRUE(p.found);
  int max_y = 0;
  for (const Cell& c : p.cells) max_y = std::max(max_y, c.y);
  EXPECT_GE(max_y, 9);
  o.cost_weight = 0.0;
  p = planPath(g, Cell{2, 1}, Cell{57, 1}, o);
  for (const Cell& c : p.cells) EXPECT_EQ(c.y, 1);
}

TEST(GridPlanner, StartInTheInscribedZoneEscapes) {
  Grid2D g = freeGrid(20, 20);
  for (int y = 0; y < 20; ++y) g.at(0, y) = 100;
  for (int y = 0; y < 20; ++y) g.at(1, y) = 99;
  GridPath p = planPath(g, Cell{1, 5}, Cell{10, 5}, PlannerOptions{});
  ASSERT_TRUE(p.found) << p.reason;
  for (size_t i = 1; i < p.cells.size(); ++i) EXPECT_LT(g.at(p.cells[i].x, p.cells[i].y), 99);
}

TEST(GridPlanner, StartInUnknownSpaceEscapesButUnknownStaysClosedElsewhere) {
  // The robot stands in a small unknown patch (unseen floor around it); beyond it, a band of
  // unknown cells far from the start still blocks the way.
  Grid2D g = freeGrid(40, 10);
  for (int y = 3; y <= 6; ++y)
    for (int x = 3; x <= 6; ++x) g.at(x, y) = -1;
  GridPath p = planPath(g, Cell{5, 5}, Cell{15, 5}, PlannerOptions{});
  ASSERT_TRUE(p.found) << p.reason;
  for (int y = 0; y < 10; ++y) g.at(25, y) = -1;
  p = planPath(g, Cell{5, 5}, Cell{35, 5}, PlannerOptions{});
  EXPECT_FALSE(p.found);
}

TEST(LineOfSight, BlockedByAWallAndByCost) {
  Grid2D g = freeGrid(20, 20);
  PlannerOptions o;
  EXPECT_TRUE(lineOfSight(g, Cell{0, 0}, Cell{19, 13}, 98, o));
  g.at(10, 7) = 100;
  EXPECT_FALSE(lineOfSight(g, Cell{0, 0}, Cell{19, 14}, 98, o));
  g.at(10, 7) = 40;
  EXPECT_TRUE(lineOfSight(g, Cell{0, 0}, Cell{19, 14}, 40, o));
  EXPECT_FALSE(lineOfSight(g, Cell{0, 0}, Cell{19, 14}, 39, o));
  // Exactly through a corner: both side cells count.
  Grid2D h = freeGrid(4, 4);
  h.at(1, 0) = 100;
  EXPECT_FALSE(lineOfSight(h, Cell{0, 0}, Cell{2, 2}, 98, o));
}

TEST(Shortcut, AnLCorridorKeepsOneCorner) {
  // An L-shaped corridor: free along y = 2..4 for x <= 14 and x = 12..14 for y >= 2.
  Grid2D g(20, 20, 0.05, 0, 0, 100);
  for (int x = 0; x <= 14; ++x)
    for (int y = 2; y <= 4; ++y) g.at(x, y) = 0;
  for (int y = 2; y < 20; ++y)
    for (int x = 12; x <= 14; ++x) g.at(x, y) = 0;
  PlannerOptions o;
  GridPath p = planPath(g, Cell{1, 3}, Cell{13, 18}, o);
  ASSERT_TRUE(p.found);
  std::vector<Cell> s = shortcutPath(g, p.cells, o);
  EXPECT_LE(s.size(), 4u);
  EXPECT_GE(s.size(), 3u);
  EXPECT_EQ(s.front(), p.cells.front());
  EXPECT_EQ(s.back(), p.cells.back());
  EXPECT_TRUE(pathClear(g, s, o));
  EXPECT_LT(pathLength(g, s), pathLength(g, p.cells) + 1e-9);
  // Blocking the corridor under the path is noticed.
  g.at(13, 10) = 100;
  g.at(12, 10) = 100;
  g.at(14, 10) = 100;
  EXPECT_FALSE(pathClear(g, s, o));
}

TEST(GridPlanner, ExhaustsALargeClosedRoomQuickly) {
  Grid2D g = freeGrid(1200, 520);
  for (int y = 0; y < 520; ++y) g.at(600, y) = 100;
  GridPath p = planPath(g, Cell{10, 10}, Cell{1100, 500}, PlannerOptions{});
  EXPECT_FALSE(p.found);
  EXPECT_EQ(p.expanded, 600L * 520L);
}

TEST(GridPlanner, AStartInAPocketSealedByTheInscribedZoneLeavesIt) {
  // A 6 x 6 pocket of free cells (the start) walled in by inscribed cells (99), two cells
  // thick, in a free 60 x 30 grid: escape over them within start_escape_cells; with a
  // lethal ring, or pocket_max_cells 0, no path; unknown cells are no way out of a pocket.
  Grid2D g = freeGrid(60, 30);
  for (int y = 10; y <= 19; ++y)
    for (int x = 10; x <= 19; ++x)
      if (x < 12 || x > 17 || y < 12 || y > 17) g.at(x, y) = 99;
  PlannerOptions o;
  GridPath p = planPath(g, Cell{14, 14}, Cell{50, 14}, o);
  ASSERT_TRUE(p.found);
  EXPECT_TRUE(eightConnected(p.cells));
  o.pocket_max_cells = 0;
  EXPECT_FALSE(planPath(g, Cell{14, 14}, Cell{50, 14}, o).found);
  o.pocket_max_cells = 800;
  for (int y = 10; y <= 19; ++y) g.at(10, y) = g.at(19, y) = -1;
  for (int x = 10; x <= 19; ++x) g.at(x, 10) = g.at(x, 19) = -1;
  EXPECT_FALSE(planPath(g, Cell{14, 14}, Cell{50, 14}, o).found);
  for (int y = 10; y <= 19; ++y) g.at(10, y) = g.at(19, y) = 100;
  for (int x = 10; x <= 19; ++x) g.at(x, 10) = g.at(x, 19) = 100;
  EXPECT_FALSE(planPath(g, Cell{14, 14}, Cell{50, 14}, o).found);
}
