// Frontier detection on an occupancy grid: Wavefront Frontier Detection (WFD) as
// explore_lite runs it on every update, and Expanding Wavefront Frontier Detection (EWFD;
// Quin, Alempijevic, Paul, Liu, "Expanding Wavefront Frontier Detection: An Approach for
// Efficiently Detecting Frontier Cells", ACRA 2014), the detector of the paper (Sec. III-A).
//
// A frontier cell is a free cell, reachable from the robot's start cell over free cells
// (4-connected), that has an unknown 4-neighbour (cells beyond the grid edge are not
// unknown). Both detectors compute exactly this set:
//
//  - WFD: a breadth-first search from the start cell over free space on every update,
//    testing each cell it reaches (explore_lite's FrontierSearch::searchFrom).
//  - EWFD: keeps the searched (reached) space and the frontier between updates. On an
//    update it only looks at the changed box: the wavefront restarts from the previous
//    frontier and the searched cells bordering the box, and expands into the newly free
//    cells (and whatever free space they connect to); frontier membership is re-tested only
//    where a cell or its neighbourhood changed. Reached cells that stopped being free are
//    handled exactly by an interleaved search from their neighbours, so that a region cut
//    off by a new obstacle leaves the frontier just as it would leave WFD's.
//
// The start cell is the robot's cell when it is free, else the nearest free cell found by
// an 8-connected breadth-first search from it (explore_lite's nearestCell).
//
// Cell values follow nav_msgs/OccupancyGrid: negative is unknown, 0..free_max is free, the
// rest (obstacles, costs above free_max) blocks the search.
#pragma once

#include <cstdint>
#include <vector>

#include "placard_discovery/grid.hpp"

namespace placard_discovery {

/// What the detectors need to know about a grid.
struct FrontierParams {
  int free_max = 0;  ///< cells with 0 <= value <= free_max are free space
};

/// Class of a cell for frontier detection.
enum class CellClass : uint8_t { kUnknown = 0, kFree = 1, kBlocked = 2 };

/// The class of a cell value under params.
inline CellClass classifyCell(int8_t value, const FrontierParams& params) {
  if (value < 0) return CellClass::kUnknown;
  return value <= params.free_max ? CellClass::kFree : CellClass::kBlocked;
}

/// Breadth-first helper finding the start cell of a frontier search.
class StartCellFinder {
 public:
  /// Linear index of the robot's cell (robot_x, robot_y) when it is free, else of the
  /// nearest free cell by an 8-connected breadth-first search; -1 when the robot is off
  /// the grid or the grid has no free cell.
  long find(const Grid2D& grid, int robot_x, int robot_y, const FrontierParams& params);

 private:
  std::vector<uint32_t> visit_;
  uint32_t epoch_ = 0;
  std::vector<long> queue_;
};

/// WFD, explore_lite's way: a full breadth-first search from the robot on every update.
class WavefrontFrontierDetector {
 public:
  explicit WavefrontFrontierDetector(const FrontierParams& params = FrontierParams())
      : params_(params) {}

  /// Searches the whole reachable free space of grid from the robot's cell.
  void update(const Grid2D& grid, int robot_x, int robot_y);
  /// Frontier cells (linear indices) in search order.
  const std::vector<long>& frontier() const { return frontier_; }
  /// Frontier cells (linear indices), ascending.
  std::vector<long> sortedFrontier() const;
  /// Cells the last update reached (the size of the searched free space).
  long searchedCells() const { return searched_; }
  /// Start cell of the last update (linear index), -1 when there was none.
  long startCell() const { return start_cell_; }
  const FrontierParams& params() const { return params_; }

 private:
  FrontierParams params_;
  StartCellFinder start_;
  long start_cell_ = -1;
  std::vector<uint32_t> visit_;  // cell reached in search epoch_
  uint32_t epoch_ = 0;
  std::vector<long> queue_, frontier_;
  long searched_ = 0;
};

/// EWFD: incremental frontier detection over the changed box of each update.
class ExpandingWavefrontFrontierDetector {
 public:
  explicit ExpandingWavefrontFrontierDetector(const FrontierParams& params = FrontierParams())
      : params_(params) {}

  /// Updates the frontier after the cells of `changed` changed; every cell outside
  /// changed must hold the value it had at the previous update. The first update, and an
  /// update whose grid differs in size or geometry, searches the whole grid.
  void update(const Grid2D& grid, const CellBox& changed, int robot_x, int robot_y);
  /// Forgets everything: the next update searches the whole grid.
  void reset();
  /// Frontier cells (linear indices) in no particular order.
  const std::vector<long>& frontier() const { return frontier_; }
  /// Frontier cells (linear indices), ascending.
  std::vector<long> sortedFrontier() const;
  /// True when linear cell i is a frontier cell.
  bool isFrontier(long i) const { return i >= 0 && i < long(pos_.size()) && pos_[i] >= 0; }
  /// Cells the last update visited (box scan, wavefront and loss searches together).
  long searchedCells() const { return searched_; }
  /// True when the last update searched the whole grid (first update, new geometry, the
  /// robot in another free component, or a cut that kept only the robot's side).
  bool lastUpdateFull() const { return full_; }
  /// Size of the reached free space.
  long reachedCells() const { return reached_; }
  /// Start cell of the last update (linear index), -1 when there was none.
  long startCell() const { return start_cell_; }
  const FrontierParams& params() const { return params_; }

 private:
  void initialize(const Grid2D& grid, long start);
  void searchFrom(long start);
  void handleLoss(long start);
  void expand(const CellBox& ring);
  /// The wavefront from the cells queued (already marked reached); tests every cell reached.
  void runWavefront();
  void setReached(long i, bool on);
  void retest(long i);
  bool hasUnknownNeighbour(long i) const;

  FrontierParams params_;
  StartCellFinder start_;
  long start_cell_ = -1;
  bool initialized_ = false;
  int width_ = 0, height_ = 0;
  double resolution_ = 0, origin_x_ = 0, origin_y_ = 0;
  std::vector<CellClass> class_;   // class of every cell at the last update
  std::vector<uint8_t> reached_flag_;
  std::vector<int32_t> pos_;       // index into frontier_, -1 when not a frontier cell
  std::vector<long> frontier_;
  long reached_ = 0;
  long searched_ = 0;
  bool full_ = false;
  // scratch
  std::vector<long> lost_, touched_, queue_;
  std::vector<uint32_t> label_epoch_;
  std::vector<int32_t> label_;
  uint32_t epoch_ = 0;
};

}  // namespace placard_discovery
