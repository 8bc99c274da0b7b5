#include <gtest/gtest.h>

#include <cmath>

#include "placard_discovery/grid.hpp"

using namespace placard_discovery;

TEST(Grid2D, WorldCellRoundTrip) {
  Grid2D g(40, 20, 0.05, -1.0, 2.0);
  int x, y;
  ASSERT_TRUE(g.worldToCell(-0.975, 2.025, x, y));
  EXPECT_EQ(x, 0);
  EXPECT_EQ(y, 0);
  ASSERT_TRUE(g.worldToCell(0.99, 2.99, x, y));
  EXPECT_EQ(x, 39);
  EXPECT_EQ(y, 19);
  double mx, my;
  g.cellToWorld(39, 19, mx, my);
  EXPECT_NEAR(mx, 0.975, 1e-9);
  EXPECT_NEAR(my, 2.975, 1e-9);
  EXPECT_FALSE(g.worldToCell(1.0, 2.5, x, y));   // just past the right edge
  EXPECT_FALSE(g.worldToCell(-1.01, 2.5, x, y)); // left of the origin
  EXPECT_FALSE(g.worldToCell(std::nan(""), 2.5, x, y));
}

TEST(Grid2D, RejectsBadGeometry) {
  EXPECT_THROW(Grid2D(-1, 3, 0.05, 0, 0), std::invalid_argument);
  EXPECT_THROW(Grid2D(3, 3, 0.0, 0, 0), std::invalid_argument);
}

TEST(CellBox, MergeGrowClip) {
  CellBox e;
  EXPECT_TRUE(e.empty());
  EXPECT_EQ(e.area(), 0);
  CellBox a{2, 3, 4, 5};
  EXPECT_EQ(a.area(), 9);
  EXPECT_EQ(e.merged(a), a);
  EXPECT_EQ(a.merged(CellBox{10, 0, 10, 0}), (CellBox{2, 0, 10, 5}));
  EXPECT_EQ(a.grown(3, 6, 100), (CellBox{0, 0, 5, 8}));
  EXPECT_TRUE((CellBox{7, 7, 9, 9}).clipped(5, 5).empty());
}

TEST(ChangedBox, FindsEveryChangedCell) {
  Grid2D a(10, 8, 0.05, 0, 0, kUnknown);
  Grid2D b = a;
  EXPECT_TRUE(changedBox(a, b).empty());
  b.at(2, 6) = kFree;
  b.at(7, 1) = kOccupied;
  EXPECT_EQ(changedBox(a, b), (CellBox{2, 1, 7, 6}));
  Grid2D c(9, 8, 0.05, 0, 0);
  EXPECT_THROW(changedBox(a, c), std::invalid_argument);
}
