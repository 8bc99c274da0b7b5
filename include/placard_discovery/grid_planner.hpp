// Global planner on an inflated costmap: 8-connected A* with cost-aware edges, then
// line-of-sight shortcutting (Hart, Nilsson & Raphael 1968, "A Formal Basis for the
// Heuristic Determination of Minimum Cost Paths"; shortcutting as in Theta*-style
// post-smoothing, Botea et al. 2004). DESIGN: "grid path planning" is a hot loop in C++.
//
// Costmap values (nav_msgs/OccupancyGrid after inflation): -1 unknown, 0 free, 1..98 a cost
// that rises towards obstacles, 99 inscribed (the robot's centre there touches an obstacle),
// 100 lethal. Cells with a value >= PlannerOptions::lethal_cost are never traversed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "placard_discovery/grid.hpp"

namespace placard_discovery {

/// A grid cell (x along the grid's columns, y along its rows).
struct Cell {
  int x = 0;
  int y = 0;
  bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
  bool operator!=(const Cell& o) const { return !(*this == o); }
};

/// Options of the planner; defaults suit a 0.05 m costmap of a 0.25 m robot.
struct PlannerOptions {
  int lethal_cost = 99;          ///< values >= this are not traversable (99 inscribed, 100 lethal)
  bool allow_unknown = false;    ///< traverse unknown (-1) cells
  int unknown_cost = 50;         ///< cost given to unknown cells when allow_unknown
  double cost_weight = 3.0;      ///< a step into a cell of cost c costs len * (1 + w * c / 98)
  double shortcut_cost_slack = 0; ///< a shortcut may cross cells up to this much costlier than the stretch it replaces
  int start_escape_cells = 10;   ///< a start in the inscribed zone or unknown space may first leave it within this many cells
  int pocket_max_cells = 800;    ///< a search from a traversable start that fails after expanding at most this many cells
                                 ///< (a pocket sealed by the inscribed zone) is run again escaping over known non-lethal cells within start_escape_cells; 0: never
};

/// The result of a plan.
struct GridPath {
  bool found = false;
  std::vector<Cell> cells;  ///< start .. goal, 8-connected (or the shortcut vertices)
  double cost = 0.0;        ///< A* cost of the path [cells, weighted]
  long expanded = 0;        ///< cells expanded by the search
  std::string reason;       ///< why no path was found (empty when found)
};

/// True when cell c may be traversed under the options.
bool traversable(const Grid2D& costmap, Cell c, const PlannerOptions& options);

/// Step cost of entering cell c (>= 1 per unit length); infinity when not traversable.
double cellCostFactor(const Grid2D& costmap, Cell c, const PlannerOptions& options);

/// 8-connected A* from start to goal, never cutting the corner of an untraversable cell.
/// The start may lie in the inscribed zone (the robot was pushed against a wall) or in unknown
/// space (unseen floor around the robot): the search then leaves it through non-lethal cells
/// (unknown included) within start_escape_cells; so may a start in a pocket of at most
/// pocket_max_cells traversable cells sealed by the inscribed zone. Returns found = false with
/// a reason for a start or goal outside the grid, a goal in an obstacle, or no path.
GridPath planPath(const Grid2D& costmap, Cell start, Cell goal, const PlannerOptions& options);

/// True when every cell the segment between the centres of a and b passes through (corner
/// touches included) is traversable and costs at most max_cost (the cost of unknown cells is
/// the options' unknown_cost).
bool lineOfSight(const Grid2D& costmap, Cell a, Cell b, int max_cost, const PlannerOptions& options);

/// Greedy shortcutting: from each kept vertex, jump to the farthest later cell in line of sight
/// whose segment crosses no cell costlier than the costliest cell of the stretch it replaces
/// (plus shortcut_cost_slack), so a shortcut never runs closer to a wall than the search did.
std::vector<Cell> shortcutPath(const Grid2D& costmap, const std::vector<Cell>& cells,
                               const PlannerOptions& options);

/// True when every segment of the polyline is still traversable in the (new) costmap.
bool pathClear(const Grid2D& costmap, const std::vector<Cell>& vertices, const PlannerOptions& options);

/// Length of a polyline of cells [m].
double pathLength(const Grid2D& costmap, const std::vector<Cell>& vertices);

}  // namespace placard_discovery
