// WFD / EWFD frontier detection and frontier blobs on hand-made grids.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "placard_discovery/ewfd.hpp"
#include "placard_discovery/frontier_goal.hpp"

using namespace placard_discovery;

namespace {

// Grid from rows written top (high y) to bottom: '.' free, '#' occupied, '?' unknown.
Grid2D gridFrom(const std::vector<std::string>& rows) {
  const int h = int(rows.size()), w = int(rows[0].size());
  Grid2D g(w, h, 0.05, 0.0, 0.0);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) {
      const char c = rows[r][x];
      g.at(x, h - 1 - r) = c == '.' ? kFree : c == '#' ? kOccupied : kUnknown;
    }
  return g;
}

// Cells marked 'F' in an expected-picture, as sorted linear indices.
std::vector<long> marked(const std::vector<std::string>& rows, char mark = 'F') {
  const int h = int(rows.size()), w = int(rows[0].size());
  std::vector<long> out;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (rows[h - 1 - y][x] == mark) out.push_back(long(y) * w + x);
  return out;
}

}  // namespace

TEST(Wfd, FrontierIsReachableFreeCellsNextToUnknown) {
  const std::vector<std::string> map = {
      "??????????",
      "?....#....",
      "?....#....",
      "?....#....",
      "######....",
  };
  const std::vector<std::string> want = {
      "??????????",
      "?FFFF#....",
      "?F...#....",
      "?F...#....",
      "######....",
  };
  const Grid2D g = gridFrom(map);
  WavefrontFrontierDetector wfd;
  wfd.update(g, 2, 2);  // robot in the left room; the right room is walled off
  EXPECT_EQ(wfd.sortedFrontier(), marked(want));
  EXPECT_EQ(wfd.searchedCells(), 12);
  // From the right room: its top row touches unknown; the grid edge is not unknown.
  wfd.update(g, 8, 1);
  const std::vector<std::string> right = {
      "??????????",
      "??????FFFF",
      "??????????",
      "??????????",
      "??????????",
  };
  EXPECT_EQ(wfd.sortedFrontier(), marked(right));
}

TEST(Wfd, StartsFromNearestFreeCellWhenRobotCellIsNotFree) {
  const Grid2D g = gridFrom({
      "?????",
      "?...#",
      "#####",
  });
  WavefrontFrontierDetector wfd;
  wfd.update(g, 2, 0);  // robot on the wall below the room
  EXPECT_EQ(wfd.searchedCells(), 3);
  EXPECT_EQ(wfd.startCell(), g.index(1, 1));  // the first free 8-neighbour in search order
  EXPECT_EQ(wfd.sortedFrontier().size(), 3u);
  wfd.update(g, 40, 0);  // off the grid: nothing
  EXPECT_TRUE(wfd.frontier().empty());
  EXPECT_EQ(wfd.startCell(), -1);
  StartCellFinder finder;
  EXPECT_EQ(finder.find(gridFrom({"?#?"}), 0, 0, FrontierParams()), -1);
}

TEST(Wfd, FreeMaxLetsLowCostsThrough) {
  Grid2D g = gridFrom({"?...."});
  g.at(2, 0) = 30;  // an inflated cost between the robot and the unknown cell
  WavefrontFrontierDetector strict;
  strict.update(g, 4, 0);
  EXPECT_TRUE(strict.frontier().empty());
  WavefrontFrontierDetector lenient(FrontierParams{50});
  lenient.update(g, 4, 0);
  EXPECT_EQ(lenient.sortedFrontier(), std::vector<long>({1}));
}

TEST(Ewfd, MatchesWfdThroughGrowthCutAndReconnection) {
  Grid2D g = gridFrom({
      "????????????",
      "????????????",
      "????????????",
      "????????????",
  });
  ExpandingWavefrontFrontierDetector ewfd;
  WavefrontFrontierDetector wfd;
  auto check = [&](const CellBox& box, int rx, int ry, const char* what) {
    ewfd.update(g, box, rx, ry);
    wfd.update(g, rx, ry);
    EXPECT_EQ(ewfd.sortedFrontier(), wfd.sortedFrontier()) << what;
  };
  check(g.bounds(), 1, 1, "all unknown");
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y) g.at(x, y) = kFree;
  check(CellBox{0, 0, 3, 3}, 1, 1, "first scan");
  EXPECT_FALSE(ewfd.lastUpdateFull());
  for (int x = 4; x < 12; ++x)
    for (int y = 1; y < 3; ++y) g.at(x, y) = kFree;
  check(CellBox{4, 1, 11, 2}, 1, 1, "corridor seen");
  EXPECT_FALSE(ewfd.lastUpdateFull());
  EXPECT_EQ(ewfd.reachedCells(), 16 + 16);
  // A door closes across the corridor: the far part leaves the frontier.
  g.at(6, 1) = kOccupied;
  g.at(6, 2) = kOccupied;
  check(CellBox{6, 1, 6, 2}, 1, 1, "corridor cut");
  EXPECT_EQ(ewfd.reachedCells(), 16 + 4);
  EXPECT_FALSE(ewfd.lastUpdateFull());
  // The robot's own side is the small one when it stands beyond the door.
  g.at(6, 1) = kFree;
  g.at(6, 2) = kFree;
  check(CellBox{6, 1, 6, 2}, 10, 1, "door open, robot far");
  EXPECT_EQ(ewfd.reachedCells(), 32);
  g.at(6, 1) = kOccupied;
  g.at(6, 2) = kOccupied;
  check(CellBox{6, 1, 6, 2}, 10, 1, "door shut behind robot");
  EXPECT_EQ(ewfd.reachedCells(), 10);
  // An obstacle that cuts nothing: only its cells leave.
  g.at(9, 1) = kOccupied;
  check(CellBox{9, 1, 9, 1}, 10, 1, "box on the floor");
  EXPECT_EQ(ewfd.reachedCells(), 9);
  EXPECT_FALSE(ewfd.lastUpdateFull());
  // A free cell turns unknown: it stays reached, its neighbours become frontier.
  g.at(11, 2) = kUnknown;
  check(CellBox{11, 2, 11, 2}, 10, 1, "cell forgotten");
  // The robot teleports back to the first room (another component): full search.
  check(CellBox{}, 1, 1, "robot back in the room");
  EXPECT_TRUE(ewfd.lastUpdateFull());
  // A new geometry restarts the detector.
  Grid2D bigger(20, 20, 0.05, 0.0, 0.0, kFree);
  ewfd.update(bigger, CellBox{}, 3, 3);
  wfd.update(bigger, 3, 3);
  EXPECT_TRUE(ewfd.lastUpdateFull());
  EXPECT_EQ(ewfd.sortedFrontier(), wfd.sortedFrontier());
}

TEST(Ewfd, IncrementalUpdateSearchesLessThanWfd) {
  Grid2D g(200, 200, 0.05, 0.0, 0.0, kUnknown);
  for (int x = 0; x < 120; ++x)
    for (int y = 0; y < 120; ++y) g.at(x, y) = kFree;
  ExpandingWavefrontFrontierDetector ewfd;
  WavefrontFrontierDetector wfd;
  ewfd.update(g, g.bounds(), 10, 10);
  for (int x = 120; x < 130; ++x)
    for (int y = 50; y < 60; ++y) g.at(x, y) = kFree;
  ewfd.update(g, CellBox{120, 50, 129, 59}, 10, 10);
  wfd.update(g, 10, 10);
  EXPECT_EQ(ewfd.sortedFrontier(), wfd.sortedFrontier());
  EXPECT_EQ(wfd.searchedCells(), 120 * 120 + 100);
  EXPECT_LT(ewfd.searchedCells(), 400);  // the 100-cell box, its new cells, no more
}

TEST(FrontierBlobs, PrunesNineKeepsTen) {
  Grid2D g(30, 10, 0.05, 1.0, 2.0, kFree);
  std::vector<long> frontier;
  for (int x = 0; x < 9; ++x) frontier.push_back(g.index(x, 1));         // 9 cells
  for (int x = 0; x < 10; ++x) frontier.push_back(g.index(15 + x, 5 + x % 2));  // 10, diagonal links
  FrontierBlobber blobber;
  const auto blobs = blobber.blobs(g, frontier, 10);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].cells.size(), 10u);
  // centroid: x of cells 15..24 -> mean 19.5, y of 5/6 alternating -> 5.5; the nearest
  // cells (19, 5) and (20, 6) tie, the lower index wins
  EXPECT_NEAR(blobs[0].centroid_x, 1.0 + (19.5 + 0.5) * 0.05, 1e-9);
  EXPECT_NEAR(blobs[0].centroid_y, 2.0 + (5.5 + 0.5) * 0.05, 1e-9);
  const long c = blobs[0].closest_cell;
  EXPECT_EQ(c, g.index(19, 5));
  EXPECT_EQ(blobber.blobs(g, frontier, 9).size(), 2u);
  // 4-separated cells that touch diagonally are one blob; a gap of one cell splits.
  EXPECT_EQ(blobber.blobs(g, {g.index(0, 0), g.index(1, 1), g.index(3, 1)}, 1).size(), 2u);
}

TEST(FrontierBlobs, LinkCellsJoinsAcrossASpeck) {
  // A frontier line of 14 cells cut by a one-cell speck into 7 + 6: both pieces are
  // pruned at 8-connectivity, one blob of 13 when a one-cell gap links.
  Grid2D g(30, 10, 0.05, 0.0, 0.0, kFree);
  std::vector<long> frontier;
  for (int x = 0; x < 14; ++x)
    if (x != 7) frontier.push_back(g.index(x, 4));
  FrontierBlobber blobber;
  EXPECT_TRUE(blobber.blobs(g, frontier, 10, 1).empty());
  const auto joined = blobber.blobs(g, frontier, 10, 2);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].cells.size(), 13u);
  // a gap of two cells is not bridged at link 2
  std::vector<long> two_gap;
  for (int x = 0; x < 24; ++x)
    if (x != 11 && x != 12) two_gap.push_back(g.index(x, 4));
  EXPECT_EQ(blobber.blobs(g, two_gap, 10, 2).size(), 2u);
  EXPECT_THROW(blobber.blobs(g, frontier, 10, 0), std::invalid_argument);
}

TEST(PathDistance, GoesAroundWallsWithoutCuttingCorners) {
  const Grid2D g = gridFrom({
      ".....",
      ".###.",
      "...#.",
  });
  const auto field = pathDistanceField(g, g.index(0, 0), 0);
  EXPECT_FLOAT_EQ(field[g.index(2, 0)], 0.10f);
  // (4, 0) from (0, 0): up the left column, along the top, down the right, 8 straight
  // steps: the diagonals past the wall's corners are not allowed.
  EXPECT_NEAR(field[g.index(4, 0)], 0.40, 1e-5);
  const Grid2D open(3, 3, 0.05, 0.0, 0.0, kFree);
  EXPECT_NEAR(pathDistanceField(open, 0, 0)[open.index(2, 2)], 2 * 0.05 * std::sqrt(2.0), 1e-6);
  EXPECT_TRUE(std::isinf(field[g.index(1, 1)]));
  const auto path = descendPath(g, field, g.index(4, 0));
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), g.index(0, 0));
  EXPECT_EQ(path.back(), g.index(4, 0));
  for (long c : path) EXPECT_EQ(g.data[c], kFree);
}
