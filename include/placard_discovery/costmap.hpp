// Inflated costmap: an occupancy grid turned into navigation costs, the way costmap_2d's
// inflation layer does it (ROS navigation stack, costmap_2d/inflation_layer; Marder-Eppstein
// et al., "The Office Marathon", ICRA 2010), on the 0..100 scale of nav_msgs/OccupancyGrid.
//
// For every cell at Euclidean distance d [m] (cell centre to the nearest obstacle cell's
// centre, exact, from a two-pass squared distance transform) the cost is
//
//   d == 0                      -> kLethalCost     (100, the obstacle itself)
//   0 < d <= inscribed_radius   -> kInscribedCost  (99, the robot's centre here collides)
//   inscribed < d <= inflation  -> floor(98 * exp(-cost_scaling_factor * (d - inscribed)))
//   d > inflation_radius        -> the cell's own value (0 free, -1 unknown)
//
// Unknown cells (-1) stay unknown unless the new cost is at least kInscribedCost, as
// costmap_2d does with inflate_unknown = false; with inflate_unknown = true any positive
// cost overwrites them. With unknown_is_obstacle = true unknown cells are themselves
// lethal obstacles (a conservative planner that never enters or skirts unseen space).
#pragma once

#include <cstdint>
#include <vector>

#include "placard_discovery/grid.hpp"

namespace placard_discovery {

constexpr int8_t kLethalCost = 100;     ///< an obstacle cell
constexpr int8_t kInscribedCost = 99;   ///< within the robot's inscribed radius of one
constexpr int8_t kMaxInflatedCost = 98; ///< the falloff starts at this cost

/// Parameters of the inflation, costmap_2d's names.
struct InflationParams {
  // The robot's defaults, in one place for every part (the nodes, the runner and the
  // explorer's goal clearance read them from here): radius 0.25 m + 0.05 m padding.
  double inscribed_radius = 0.30;     ///< closer than this to an obstacle is a collision [m]
  double inflation_radius = 0.9;      ///< costs fall to 0 beyond this distance [m]
  double cost_scaling_factor = 5.0;   ///< exponential falloff rate [1/m]
  int lethal_threshold = 100;         ///< input cells >= this are obstacles (1..100)
  bool inflate_unknown = false;       ///< let any positive cost overwrite unknown cells
  bool unknown_is_obstacle = false;   ///< treat unknown cells as lethal obstacles

  /// Throws std::invalid_argument when a value is out of range (negative radius,
  /// inflation < inscribed, non-positive scaling, threshold outside 1..100).
  void validate() const;
};

/// The cost [0..98] of a cell at distance_m from the nearest obstacle, for
/// inscribed_radius < distance_m <= inflation_radius (the falloff part).
int8_t inflationCost(double distance_m, const InflationParams& params);

/// The inflated costmap of a whole occupancy grid (same size and geometry): lethal 100
/// on obstacles, 99 inside the inscribed radius, the exponential falloff out to the
/// inflation radius, free and unknown cells otherwise kept. O(width * height).
Grid2D inflate(const Grid2D& grid, const InflationParams& params = InflationParams());

/// Incremental update after the cells of `changed` (a box of grid) changed: recomputes
/// costmap (which must be inflate(old grid) of the same size) on `changed` grown by the
/// inflation radius and returns that box, the only cells that can differ. Afterwards
/// costmap equals inflate(grid). Throws std::invalid_argument on a size mismatch.
CellBox inflateRegion(const Grid2D& grid, const CellBox& changed, Grid2D& costmap,
                      const InflationParams& params = InflationParams());

/// Exact squared Euclidean distance [cells^2] from every cell of the box `window` of grid
/// to the nearest cell for which is_obstacle holds inside window (Felzenszwalb &
/// Huttenlocher, "Distance Transforms of Sampled Functions", 2012). Row-major over the
/// window; a window with no obstacle gives +infinity everywhere.
std::vector<float> squaredDistanceTransform(const Grid2D& grid, const CellBox& window,
                                            const InflationParams& params);

}  // namespace placard_discovery
