// Frontier blobs and path distances for goal selection (see frontier_goal.hpp).
#include "placard_discovery/frontier_goal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace placard_discovery {

std::vector<FrontierBlob> FrontierBlobber::blobs(const Grid2D& grid,
                                                 const std::vector<long>& frontier,
                                                 int min_blob_cells, int link_cells) {
  if (link_cells < 1) throw std::invalid_argument("link_cells must be >= 1");
  const size_t n = grid.data.size();
  if (mark_.size() != n || epoch_ > 0xFFFFFFF0u) {
    mark_.assign(n, 0);
    epoch_ = 0;
  }
  const uint32_t member = ++epoch_, visited = ++epoch_;
  std::vector<long> sorted = frontier;
  std::sort(sorted.begin(), sorted.end());
  for (long i : sorted) {
    if (i < 0 || i >= long(n)) throw std::out_of_range("frontier cell outside the grid");
    mark_[i] = member;
  }
  const int w = grid.width, h = grid.height;
  std::vector<FrontierBlob> out;
  std::vector<long> queue;
  for (long seed : sorted) {
    if (mark_[seed] != member) continue;
    queue.clear();
    queue.push_back(seed);
    mark_[seed] = visited;
    for (size_t head = 0; head < queue.size(); ++head) {
      const long i = queue[head];
      const int x = int(i % w), y = int(i / w);
      for (int dy = -link_cells; dy <= link_cells; ++dy)
        for (int dx = -link_cells; dx <= link_cells; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const long nb = long(ny) * w + nx;
          if (mark_[nb] == member) {
            mark_[nb] = visited;
            queue.push_back(nb);
          }
        }
    }
    if (long(queue.size()) < min_blob_cells) continue;
    FrontierBlob blob;
    blob.cells = queue;
    std::sort(blob.cells.begin(), blob.cells.end());
    double sx = 0, sy = 0;
    for (long c : blob.cells) {
      double mx, my;
      grid.cellToWorld(int(c % w), int(c / w), mx, my);
      sx += mx;
      sy += my;
    }
    blob.centroid_x = sx / double(blob.cells.size());
    blob.centroid_y = sy / double(blob.cells.size());
    double best = std::numeric_limits<double>::infinity();
    for (long c : blob.cells) {
      double mx, my;
      grid.cellToWorld(int(c % w), int(c / w), mx, my);
      const double d2 = (mx - blob.centroid_x) * (mx - blob.centroid_x) +
                        (my - blob.centroid_y) * (my - blob.centroid_y);
      if (d2 < best) {
        best = d2;
        blob.closest_cell = c;
      }
    }
    out.push_back(std::move(blob));
  }
  return out;
}

std::vector<float> pathDistanceField(const Grid2D& grid, long start, int traversable_max) {
  const size_t n = grid.data.size();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> dist(n, inf);
  if (start < 0 || start >= long(n)) return dist;
  const int w = grid.width, h = grid.height;
  const float step = float(grid.resolution), diag = float(grid.resolution * std::sqrt(2.0));
  auto ok = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= w || y >= h) return false;
    const int8_t v = grid.data[size_t(y) * w + x];
    return v >= 0 && v <= traversable_max;
  };
  using Item = std::pair<float, long>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[start] = 0.0f;
  open.push({0.0f, start});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const int x = int(i % w), y = int(i / w);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx, ny = y + dy;
        if (!ok(nx, ny)) continue;
        if (dx != 0 && dy != 0 && !(ok(x + dx, y) && ok(x, y + dy))) continue;  // no corner cutting
        const float nd = d + ((dx != 0 && dy != 0) ? diag : step);
        const long nb = long(ny) * w + nx;
        if (nd < dist[nb]) {
          dist[nb] = nd;
          open.push({nd, nb});
        }
      }
  }
  return dist;
}

std::vector<long> descendPath(const Grid2D& grid, const std::vector<float>& field, long goal) {
  std::vector<long> path;
  if (field.size() != grid.data.size())
    throw std::invalid_argument("descendPath: field and grid differ in size");
  if (goal < 0 || goal >= long(field.size()) || !std::isfinite(field[goal])) return path;
  const int w = grid.width, h = grid.height;
  long i = goal;
  path.push_back(i);
  while (field[i] > 0.0f && path.size() <= field.size()) {
    const int x = int(i % w), y = int(i / w);
    long best = i;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const long nb = long(ny) * w + nx;
        // diagonal steps only where the search could take them (both sides passable)
        if (dx != 0 && dy != 0 &&
            !(std::isfinite(field[long(y) * w + nx]) && std::isfinite(field[long(ny) * w + x])))
          continue;
        if (field[nb] < field[best]) best = nb;
      }
    if (best == i) break;  // cannot happen on a Dijkstra field; guards a foreign one
    i = best;
    path.push_back(i);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace placard_discovery
