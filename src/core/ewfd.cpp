// WFD and EWFD frontier detection (see ewfd.hpp for the method and its references).
#include "placard_discovery/ewfd.hpp"

#include <algorithm>

namespace placard_discovery {
namespace {

/// Calls f(neighbour) for each 4-neighbour of linear cell i inside a w x h grid.
template <class F>
inline void forNeighbours4(long i, int w, int h, F&& f) {
  const int x = int(i % w);
  const int y = int(i / w);
  if (x > 0) f(i - 1);
  if (x + 1 < w) f(i + 1);
  if (y > 0) f(i - w);
  if (y + 1 < h) f(i + w);
}

/// Advances a search epoch, clearing the stamps when the counter wraps.
inline uint32_t nextEpoch(uint32_t& epoch, std::vector<uint32_t>& stamps, size_t n) {
  if (stamps.size() != n) {
    stamps.assign(n, 0);
    epoch = 0;
  }
  if (++epoch == 0) {
    std::fill(stamps.begin(), stamps.end(), 0);
    epoch = 1;
  }
  return epoch;
}

}  // namespace

// ---------------------------------------------------------------------------------------
long StartCellFinder::find(const Grid2D& grid, int robot_x, int robot_y,
                           const FrontierParams& params) {
  if (!grid.inBounds(robot_x, robot_y)) return -1;
  const long s = grid.index(robot_x, robot_y);
  if (classifyCell(grid.data[s], params) == CellClass::kFree) return s;
  // explore_lite's nearestCell: breadth-first over all cells, 8-connected.
  const uint32_t e = nextEpoch(epoch_, visit_, grid.data.size());
  const int w = grid.width, h = grid.height;
  queue_.clear();
  queue_.push_back(s);
  visit_[s] = e;
  for (size_t head = 0; head < queue_.size(); ++head) {
    const long i = queue_[head];
    if (classifyCell(grid.data[i], params) == CellClass::kFree) return i;
    const int x = int(i % w), y = int(i / w);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const long nb = long(ny) * w + nx;
        if (visit_[nb] != e) {
          visit_[nb] = e;
          queue_.push_back(nb);
        }
      }
  }
  return -1;
}

// ---------------------------------------------------------------------------------------
void WavefrontFrontierDetector::update(const Grid2D& grid, int robot_x, int robot_y) {
  const uint32_t e = nextEpoch(epoch_, visit_, grid.data.size());
  frontier_.clear();
  queue_.clear();
  searched_ = 0;
  const long s = start_cell_ = start_.find(grid, robot_x, robot_y, params_);
  if (s < 0) return;
  const int8_t* d = grid.data.data();
  const int w = grid.width, h = grid.height, free_max = params_.free_max;
  visit_[s] = e;
  queue_.push_back(s);
  for (size_t head = 0; head < queue_.size(); ++head) {
    const long i = queue_[head];
    bool frontier = false;
    forNeighbours4(i, w, h, [&](long nb) {
      const int8_t v = d[nb];
      if (v < 0) {
        frontier = true;
      } else if (v <= free_max && visit_[nb] != e) {
        visit_[nb] = e;
        queue_.push_back(nb);
      }
    });
    if (frontier) frontier_.push_back(i);
  }
  searched_ = long(queue_.size());
}

std::vector<long> WavefrontFrontierDetector::sortedFrontier() const {
  std::vector<long> out = frontier_;
  std::sort(out.begin(), out.end());
  return out;
}

// ---------------------------------------------------------------------------------------
void ExpandingWavefrontFrontierDetector::reset() {
  initialized_ = false;
  frontier_.clear();
  reached_ = 0;
}

std::vector<long> ExpandingWavefrontFrontierDetector::sortedFrontier() const {
  std::vector<long> out = frontier_;
  std::sort(out.begin(), out.end());
  return out;
}

bool ExpandingWavefrontFrontierDetector::hasUnknownNeighbour(long i) const {
  bool unknown = false;
  forNeighbours4(i, width_, height_, [&](long nb) { unknown |= class_[nb] == CellClass::kUnknown; });
  return unknown;
}

void ExpandingWavefrontFrontierDetector::setReached(long i, bool on) {
  if (bool(reached_flag_[i]) == on) return;
  reached_flag_[i] = on;
  reached_ += on ? 1 : -1;
  if (!on && pos_[i] >= 0) {  // an unreached cell is never a frontier cell
    const long last = frontier_.back();
    frontier_[pos_[i]] = last;
    pos_[last] = pos_[i];
    frontier_.pop_back();
    pos_[i] = -1;
  }
}

void ExpandingWavefrontFrontierDetector::retest(long i) {
  const bool f = reached_flag_[i] && hasUnknownNeighbour(i);
  if (f && pos_[i] < 0) {
    pos_[i] = int32_t(frontier_.size());
    frontier_.push_back(i);
  } else if (!f && pos_[i] >= 0) {
    const long last = frontier_.back();
    frontier_[pos_[i]] = last;
    pos_[last] = pos_[i];
    frontier_.pop_back();
    pos_[i] = -1;
  }
}

void ExpandingWavefrontFrontierDetector::initialize(const Grid2D& grid, long start) {
  width_ = grid.width;
  height_ = grid.height;
  resolution_ = grid.resolution;
  origin_x_ = grid.origin_x;
  origin_y_ = grid.origin_y;
  const size_t n = grid.data.size();
  class_.resize(n);
  for (size_t i = 0; i < n; ++i) class_[i] = classifyCell(grid.data[i], params_);
  reached_flag_.assign(n, 0);
  pos_.assign(n, -1);
  label_.resize(n);
  frontier_.clear();
  reached_ = 0;
  initialized_ = true;
  full_ = true;
  searched_ = long(n);
  if (start >= 0) searchFrom(start);
}

// Wavefront from one cell over free, unreached cells; every cell it reaches is tested.
void ExpandingWavefrontFrontierDetector::searchFrom(long start) {
  queue_.clear();
  setReached(start, true);
  queue_.push_back(start);
  runWavefront();
}

// The wavefront restarts from the reached cells (the old frontier, in a growing map)
// bordering newly free cells of the changed box, and runs on into all the free space they
// open up, which may reach beyond the box.
void ExpandingWavefrontFrontierDetector::expand(const CellBox& box) {
  queue_.clear();
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x) {
      const long i = long(y) * width_ + x;
      if (class_[i] != CellClass::kFree || reached_flag_[i]) continue;
      bool touches = false;
      forNeighbours4(i, width_, height_, [&](long nb) { touches |= bool(reached_flag_[nb]); });
      if (touches) {
        setReached(i, true);
        queue_.push_back(i);
      }
    }
  runWavefront();
}

// Grows the queued, reached seeds over free, unreached cells; tests every cell reached.
void ExpandingWavefrontFrontierDetector::runWavefront() {
  for (size_t head = 0; head < queue_.size(); ++head) {
    forNeighbours4(queue_[head], width_, height_, [&](long nb) {
      if (class_[nb] == CellClass::kFree && !reached_flag_[nb]) {
        setReached(nb, true);
        queue_.push_back(nb);
      }
    });
  }
  for (long i : queue_) retest(i);
  searched_ += long(queue_.size());
}

// Reached cells that stopped being free may cut the reached space in parts. One search
// starts at each reached neighbour of a lost cell; they run interleaved, a cell at a time,
// and merge when they meet. A group of searches that runs out of cells has enumerated a
// whole part: it is dropped unless it holds the start cell. The work is bounded by the
// smaller parts, so an obstacle that cuts nothing costs a few cells around it.
void ExpandingWavefrontFrontierDetector::handleLoss(long start) {
  const uint32_t e = nextEpoch(epoch_, label_epoch_, class_.size());
  std::vector<std::vector<long>> cells;
  std::vector<size_t> head;
  std::vector<int> parent, active_count, active;
  for (long i : lost_)
    forNeighbours4(i, width_, height_, [&](long nb) {
      if (!reached_flag_[nb] || label_epoch_[nb] == e) return;
      const int k = int(cells.size());
      label_epoch_[nb] = e;
      label_[nb] = k;
      cells.push_back({nb});
      head.push_back(0);
      parent.push_back(k);
      active_count.push_back(1);
      active.push_back(k);
    });
  auto find = [&](int k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  int groups = int(cells.size());
  while (groups > 1 && !active.empty()) {
    for (size_t a = 0; a < active.size() && groups > 1;) {
      const int k = active[a];
      const long i = cells[k][head[k]++];
      ++searched_;
      forNeighbours4(i, width_, height_, [&](long nb) {
        if (!reached_flag_[nb]) return;
        if (label_epoch_[nb] != e) {
          label_epoch_[nb] = e;
          label_[nb] = k;
          cells[k].push_back(nb);
        } else {
          const int ra = find(k), rb = find(label_[nb]);
          if (ra != rb) {
            parent[rb] = ra;
            active_count[ra] += active_count[rb];
            --groups;
          }
        }
      });
      if (head[k] < cells[k].size()) {
        ++a;
        continue;
      }
      active[a] = active.back();
      active.pop_back();
      const int r = find(k);
      if (--active_count[r] > 0 || groups <= 1) continue;
      // Group r is a whole part of the reached space.
      const bool has_start = start >= 0 && reached_flag_[start] && label_epoch_[start] == e &&
                             find(label_[start]) == r;
      if (has_start) {
        // Only the robot's side stays: drop every other reached cell (rare; O(grid)).
        for (long j = 0; j < long(reached_flag_.size()); ++j)
          if (reached_flag_[j] && !(label_epoch_[j] == e && find(label_[j]) == r)) setReached(j, false);
        full_ = true;
        searched_ += long(reached_flag_.size());
        return;
      }
      for (int m = 0; m < int(cells.size()); ++m)
        if (find(m) == r)
          for (long c : cells[m]) setReached(c, false);
      --groups;
    }
  }
}

void ExpandingWavefrontFrontierDetector::update(const Grid2D& grid, const CellBox& changed,
                                                int robot_x, int robot_y) {
  searched_ = 0;
  full_ = false;
  const long start = start_cell_ = start_.find(grid, robot_x, robot_y, params_);
  const bool same_geometry = initialized_ && grid.width == width_ && grid.height == height_ &&
                             grid.resolution == resolution_ && grid.origin_x == origin_x_ &&
                             grid.origin_y == origin_y_;
  if (!same_geometry) {
    initialize(grid, start);
    return;
  }
  const CellBox box = changed.clipped(width_, height_);
  lost_.clear();
  for (int y = box.y0; y <= box.y1 && !box.empty(); ++y) {
    const int8_t* row = &grid.data[grid.index(0, y)];
    for (int x = box.x0; x <= box.x1; ++x) {
      const long i = long(y) * width_ + x;
      const CellClass c = classifyCell(row[x], params_);
      if (c == class_[i]) continue;
      class_[i] = c;
      if (reached_flag_[i] && c != CellClass::kFree) {
        setReached(i, false);
        lost_.push_back(i);
      }
    }
  }
  searched_ += box.area();
  if (!lost_.empty()) handleLoss(start);

  if (start < 0) {  // no free cell to start from: no frontier, as WFD
    std::fill(reached_flag_.begin(), reached_flag_.end(), 0);
    std::fill(pos_.begin(), pos_.end(), -1);
    frontier_.clear();
    reached_ = 0;
    full_ = true;
    return;
  }
  if (reached_ == 0) {
    searchFrom(start);
  } else {
    expand(box);
    if (!reached_flag_[start]) {
      // The robot is in another free component than the one searched so far.
      std::fill(reached_flag_.begin(), reached_flag_.end(), 0);
      std::fill(pos_.begin(), pos_.end(), -1);
      frontier_.clear();
      reached_ = 0;
      full_ = true;
      searchFrom(start);
    }
  }
  // Cells whose neighbourhood changed: the box and its one-cell rim.
  const CellBox ring = box.grown(1, width_, height_);
  for (int y = ring.y0; y <= ring.y1 && !ring.empty(); ++y)
    for (int x = ring.x0; x <= ring.x1; ++x) retest(long(y) * width_ + x);
}

}  // namespace placard_discovery
