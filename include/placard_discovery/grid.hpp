// Occupancy grid shared by the mapper, the frontier detectors and the planner.
//
// Values follow nav_msgs/OccupancyGrid: -1 unknown, 0 free, 100 occupied (1..99 are
// costs in an inflated costmap). Row-major, cell (x, y) at data[y * width + x], cell
// (0, 0) has its lower-left corner at the origin (REP 103: x forward/east, y left/north).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace placard_discovery {

constexpr int8_t kUnknown = -1;
constexpr int8_t kFree = 0;
constexpr int8_t kOccupied = 100;

/// Inclusive cell box [x0, x1] x [y0, y1]; empty when x0 > x1 or y0 > y1.
struct CellBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;

  /// True when the box holds no cell.
  bool empty() const { return x0 > x1 || y0 > y1; }
  /// Number of cells in the box.
  long area() const { return empty() ? 0 : long(x1 - x0 + 1) * long(y1 - y0 + 1); }
  /// True when cell (x, y) lies in the box.
  bool contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  /// Smallest box holding both this box and other.
  CellBox merged(const CellBox& other) const;
  /// This box grown by margin cells on every side and clipped to [0,w) x [0,h).
  CellBox grown(int margin, int width, int height) const;
  /// Intersection with [0,w) x [0,h).
  CellBox clipped(int width, int height) const;
  bool operator==(const CellBox& o) const {
    return (empty() && o.empty()) || (x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1);
  }
};

/// A 2-D occupancy grid with its geometry.
struct Grid2D {
  int width = 0;              ///< cells along x
  int height = 0;             ///< cells along y
  double resolution = 0.05;   ///< cell size [m]
  double origin_x = 0.0;      ///< map x of the lower-left corner of cell (0, 0) [m]
  double origin_y = 0.0;      ///< map y of the lower-left corner of cell (0, 0) [m]
  std::vector<int8_t> data;   ///< row-major cell values

  Grid2D() = default;
  /// A grid of width x height cells, every cell set to fill.
  Grid2D(int width, int height, double resolution, double origin_x, double origin_y,
         int8_t fill = kUnknown);

  /// True when (x, y) is a cell of the grid.
  bool inBounds(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// Linear index of cell (x, y).
  long index(int x, int y) const { return long(y) * width + x; }
  int8_t at(int x, int y) const { return data[index(x, y)]; }
  int8_t& at(int x, int y) { return data[index(x, y)]; }
  /// Cell holding map point (mx, my); false when it lies outside the grid.
  bool worldToCell(double mx, double my, int& x, int& y) const;
  /// Map coordinates of the centre of cell (x, y) [m].
  void cellToWorld(int x, int y, double& mx, double& my) const;
  /// The whole grid as a box.
  CellBox bounds() const { return CellBox{0, 0, width - 1, height - 1}; }
};

/// Cell-wise difference of two grids of equal size: the smallest box holding every
/// changed cell (empty when they are equal). Throws std::invalid_argument on a size mismatch.
CellBox changedBox(const Grid2D& before, const Grid2D& after);

}  // namespace placard_discovery
