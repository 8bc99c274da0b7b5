// Frontier blobs and goal selection (paper Sec. III-A, after Quin et al., ACRA 2014, and
// explore_lite): frontier cells grouped 8-connected, blobs smaller than min_blob_cells (10
// in the paper) pruned, one centroid per blob; the goal is the nearest centroid, by
// straight-line distance (the paper's rule) or, as an option, by path length over the
// costmap, for which the path distance field is computed here.
#pragma once

#include <cstdint>
#include <vector>

#include "placard_discovery/grid.hpp"

namespace placard_discovery {

/// An 8-connected group of frontier cells.
struct FrontierBlob {
  std::vector<long> cells;    ///< linear indices, ascending
  double centroid_x = 0.0;    ///< mean of the cell centres, map x [m]
  double centroid_y = 0.0;    ///< mean of the cell centres, map y [m]
  long closest_cell = -1;     ///< the blob's cell nearest its centroid (a free cell)
};

/// Groups frontier cells into blobs and drops blobs smaller than min_blob_cells. Two
/// frontier cells belong to one blob when they lie within link_cells of each other in
/// both x and y (Chebyshev distance): 1 is 8-connectivity (the paper's); 2 also joins
/// cells across a one-cell gap, as a stray occupied speck of a SLAM map cuts a frontier
/// into pieces that are each below min_blob_cells. Blobs come in ascending order of their
/// first cell.
class FrontierBlobber {
 public:
  std::vector<FrontierBlob> blobs(const Grid2D& grid, const std::vector<long>& frontier,
                                  int min_blob_cells = 10, int link_cells = 1);

 private:
  std::vector<uint32_t> mark_;
  uint32_t epoch_ = 0;
};

/// Path length [m] from start (a linear index) to every cell over cells with
/// 0 <= value <= traversable_max, 8-connected (diagonals cost sqrt(2) cells, no corner
/// cutting past blocked cells), by Dijkstra; +infinity where unreachable. Row-major.
std::vector<float> pathDistanceField(const Grid2D& grid, long start, int traversable_max);

/// Cells (linear indices) of a shortest path from the field's start to goal, descending
/// a field of pathDistanceField; empty when goal is unreachable.
std::vector<long> descendPath(const Grid2D& grid, const std::vector<float>& field, long goal);

}  // namespace placard_discovery
