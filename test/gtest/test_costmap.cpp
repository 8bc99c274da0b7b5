#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <array>
#include <random>

#include "placard_discovery/costmap.hpp"

using namespace placard_discovery;

namespace {

// Brute-force reference: the cost of every cell from the nearest obstacle by exhaustive search.
Grid2D bruteInflate(const Grid2D& g, const InflationParams& p) {
  Grid2D out = g;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      double best = 1e18;
      for (int oy = 0; oy < g.height; ++oy)
        for (int ox = 0; ox < g.width; ++ox) {
          const int8_t v = g.at(ox, oy);
          if (v >= p.lethal_threshold || (p.unknown_is_obstacle && v == kUnknown))
            best = std::min(best, double((ox - x) * (ox - x) + (oy - y) * (oy - y)));
        }
      const double d = std::sqrt(best) * g.resolution;
      int8_t c = 0;
      if (best == 0) c = kLethalCost;
      else if (d <= p.inscribed_radius + 1e-9) c = kInscribedCost;
      else if (d <= p.inflation_radius) c = int8_t(std::floor(98 * std::exp(-p.cost_scaling_factor * (d - p.inscribed_radius))));
      const int8_t v = g.at(x, y);
      if (c == kLethalCost) out.at(x, y) = c;
      else if (v == kUnknown) out.at(x, y) = (c >= kInscribedCost || (p.inflate_unknown && c > 0)) ? c : kUnknown;
      else out.at(x, y) = std::max(v, c);
    }
  return out;
}

Grid2D randomGrid(int w, int h, double p_occ, double p_unknown, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Grid2D g(w, h, 0.05, -1.0, 0.5, kFree);
  for (auto& c : g.data) {
    const double r = u(rng);
    c = r < p_occ ? kOccupied : (r < p_occ + p_unknown ? kUnknown : kFree);
  }
  return g;
}

/// The small radii these tests were written for (inscribed 0.25 m, inflation 0.55 m,
/// scaling 10), not the robot's defaults.
InflationParams smallRobot() {
  InflationParams p;
  p.inscribed_radius = 0.25;
  p.inflation_radius = 0.55;
  p.cost_scaling_factor = 10.0;
  return p;
}

}  // namespace

TEST(Costmap, DefaultsAreTheRobots) {
  const InflationParams p;
  EXPECT_DOUBLE_EQ(p.inscribed_radius, 0.30);
  EXPECT_DOUBLE_EQ(p.inflation_radius, 0.9);
  EXPECT_DOUBLE_EQ(p.cost_scaling_factor, 5.0);
}

TEST(Costmap, SingleObstacleFalloff) {
  Grid2D g(41, 41, 0.05, 0.0, 0.0, kFree);
  g.at(20, 20) = kOccupied;
  const InflationParams p = smallRobot();
  const Grid2D c = inflate(g, p);
  EXPECT_EQ(c.at(20, 20), kLethalCost);
  EXPECT_EQ(c.at(21, 20), kInscribedCost);
  EXPECT_EQ(c.at(25, 20), kInscribedCost);  // exactly 0.25 m: still inscribed
  EXPECT_EQ(c.at(24, 23), kInscribedCost);  // 5 cells diagonal (3-4-5)
  // 6 cells = 0.30 m: 98 * exp(-10 * 0.05) = 59.4
  EXPECT_EQ(c.at(26, 20), 59);
  EXPECT_EQ(c.at(20, 14), 59);
  // 11 cells = 0.55 m: 98 * exp(-3) = 4.88; 12 cells is beyond the inflation radius
  EXPECT_EQ(c.at(31, 20), 4);
  EXPECT_EQ(c.at(32, 20), kFree);
  EXPECT_EQ(c.at(0, 0), kFree);
  // monotone non-increasing away from the obstacle
  for (int x = 21; x < 41; ++x) EXPECT_LE(c.at(x, 20), c.at(x - 1, 20));
}

TEST(Costmap, MatchesBruteForceEuclidean) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    InflationParams p = smallRobot();
    p.inflate_unknown = seed % 2 == 0;
    p.unknown_is_obstacle = seed == 3;
    const Grid2D g = randomGrid(37, 29, 0.02, 0.2, seed);
    const Grid2D fast = inflate(g, p);
    const Grid2D ref = bruteInflate(g, p);
    ASSERT_EQ(fast.data, ref.data) << "seed " << seed;
  }
}

TEST(Costmap, UnknownHandling) {
  Grid2D g(30, 5, 0.05, 0.0, 0.0, kUnknown);
  g.at(0, 2) = kOccupied;
  InflationParams p = smallRobot();
  Grid2D c = inflate(g, p);
  EXPECT_EQ(c.at(3, 2), kInscribedCost);  // inscribed overwrites unknown
  EXPECT_EQ(c.at(7, 2), kUnknown);        // the falloff does not
  EXPECT_EQ(c.at(20, 2), kUnknown);
  p.inflate_unknown = true;
  c = inflate(g, p);
  EXPECT_EQ(c.at(7, 2), 36);  // 0.35 m: 98 * exp(-1)
  EXPECT_EQ(c.at(20, 2), kUnknown);
  p.unknown_is_obstacle = true;
  c = inflate(g, p);
  EXPECT_EQ(c.at(20, 2), kLethalCost);
}

TEST(Costmap, NoObstacleKeepsGrid) {
  Grid2D g = randomGrid(20, 10, 0.0, 0.3, 7);
  EXPECT_EQ(inflate(g).data, g.data);
  Grid2D empty(0, 0, 0.05, 0, 0);
  EXPECT_TRUE(inflate(empty).data.empty());
}

TEST(Costmap, LethalThresholdAndExistingCosts) {
  Grid2D g(20, 1, 0.05, 0.0, 0.0, kFree);
  g.at(0, 0) = 70;   // an obstacle at threshold 65, not at the default 100
  g.at(19, 0) = 30;  // a cost below threshold is kept (max with the inflation)
  InflationParams p = smallRobot();
  EXPECT_EQ(inflate(g, p).at(0, 0), 70);
  EXPECT_EQ(inflate(g, p).at(1, 0), 0);
  p.lethal_threshold = 65;
  const Grid2D c = inflate(g, p);
  EXPECT_EQ(c.at(0, 0), kLethalCost);
  EXPECT_EQ(c.at(1, 0), kInscribedCost);
  EXPECT_EQ(c.at(19, 0), 30);
}

TEST(Costmap, RegionUpdateEqualsFull) {
  std::mt19937 rng(11);
  InflationParams p = smallRobot();
  Grid2D g = randomGrid(120, 80, 0.01, 0.3, 5);
  Grid2D cost = inflate(g, p);
  for (int it = 0; it < 30; ++it) {
    const int x0 = int(rng() % 120), y0 = int(rng() % 80);
    const CellBox box = CellBox{x0, y0, x0 + int(rng() % 15), y0 + int(rng() % 15)}.clipped(120, 80);
    for (int y = box.y0; y <= box.y1; ++y)
      for (int x = box.x0; x <= box.x1; ++x) g.at(x, y) = int8_t(std::array<int, 3>{-1, 0, 100}[rng() % 3]);
    const CellBox out = inflateRegion(g, box, cost, p);
    EXPECT_TRUE(out.contains(box.x0, box.y0) && out.contains(box.x1, box.y1));
    ASSERT_EQ(cost.data, inflate(g, p).data) << "iteration " << it;
  }
  EXPECT_TRUE(inflateRegion(g, CellBox{}, cost, p).empty());
  Grid2D small(3, 3, 0.05, 0, 0);
  EXPECT_THROW(inflateRegion(g, g.bounds(), small, p), std::invalid_argument);
}

TEST(Costmap, RejectsBadParameters) {
  Grid2D g(5, 5, 0.05, 0, 0, kFree);
  InflationParams p;
  p.inscribed_radius = -0.1;
  EXPECT_THROW(inflate(g, p), std::invalid_argument);
  p = InflationParams();
  p.inflation_radius = 0.1;  // < inscribed
  EXPECT_THROW(inflate(g, p), std::invalid_argument);
  p = InflationParams();
  p.cost_scaling_factor = 0;
  EXPECT_THROW(inflate(g, p), std::invalid_argument);
  p = InflationParams();
  p.lethal_threshold = 0;
  EXPECT_THROW(inflate(g, p), std::invalid_argument);
  p = InflationParams();
  p.inflation_radius = std::nan("");
  EXPECT_THROW(inflate(g, p), std::invalid_argument);
}

TEST(Costmap, FastOnAFloorSizedGrid) {
  const Grid2D g = randomGrid(1200, 500, 0.02, 0.3, 3);
  const auto t0 = std::chrono::steady_clock::now();
  const Grid2D c = inflate(g);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("inflate 1200x500: %.2f ms\n", ms);
  EXPECT_EQ(c.width, 1200);
  EXPECT_LT(ms, 200.0);  // generous: the machine is shared; typical figures are in the docs
}
