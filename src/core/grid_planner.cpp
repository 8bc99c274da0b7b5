#include "placard_discovery/grid_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>

namespace placard_discovery {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = 1.41421356237309504880;
constexpr int8_t kLethal = 100;

/// The cell's value with unknown replaced by its cost; -1 when unknown is not allowed.
int effectiveValue(const Grid2D& g, int x, int y, const PlannerOptions& o) {
  const int v = g.at(x, y);
  if (v < 0) return o.allow_unknown ? o.unknown_cost : -1;
  return v;
}

/// Octile distance between cells [cells]: the exact 8-connected length on an empty grid.
double octile(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return (kSqrt2 - 1.0) * std::min(dx, dy) + std::max(dx, dy);
}

struct Node {
  double f;
  double g;
  long index;
  // Smallest f first; on ties the deeper node (larger g) first, which expands fewer cells.
  bool operator<(const Node& o) const { return f > o.f || (f == o.f && g < o.g); }
};

}  // namespace

bool traversable(const Grid2D& g, Cell c, const PlannerOptions& o) {
  if (!g.inBounds(c.x, c.y)) return false;
  const int v = effectiveValue(g, c.x, c.y, o);
  return v >= 0 && v < o.lethal_cost;
}

double cellCostFactor(const Grid2D& g, Cell c, const PlannerOptions& o) {
  if (!traversable(g, c, o)) return kInf;
  return 1.0 + o.cost_weight * double(effectiveValue(g, c.x, c.y, o)) / 98.0;
}

GridPath planPath(const Grid2D& g, Cell start, Cell goal, const PlannerOptions& o) {
  GridPath out;
  if (!g.inBounds(start.x, start.y)) {
    out.reason = "start outside the costmap";
    return out;
  }
  if (!g.inBounds(goal.x, goal.y)) {
    out.reason = "goal outside the costmap";
    return out;
  }
  if (!traversable(g, goal, o)) {
    const int v = g.at(goal.x, goal.y);
    out.reason = v < 0 ? "goal in unknown space" : (v >= kLethal ? "goal in an obstacle"
                                                                  : "goal too close to an obstacle");
    return out;
  }

  // The start may sit in the inscribed zone, or in unknown space (a camera does not see the
  // floor right around the robot); while the search is still in such cells near the start,
  // it may cross any non-lethal cell (escape), at the highest step cost. With `pocket`, a
  // search that starts in a sliver of traversable cells sealed by the inscribed zone (a
  // speck on a doorway the robot drove through) may escape from traversable cells too,
  // over known cells only.
  const double escape_factor = 1.0 + o.cost_weight * 99.0 / 98.0;
  auto escapable = [&](int x, int y, bool pocket) {
    if (std::max(std::abs(x - start.x), std::abs(y - start.y)) > o.start_escape_cells) return false;
    const int v = g.at(x, y);
    return v < kLethal && (!pocket || v >= 0);
  };
  // Step-cost factor of entering (x, y) from a node that is (or is not) still escaping.
  auto factor = [&](int x, int y, bool escaping, bool pocket) {
    const double f = cellCostFactor(g, Cell{x, y}, o);
    if (f < kInf) return f;
    return escaping && escapable(x, y, pocket) ? escape_factor : kInf;
  };

  const long n = long(g.width) * g.height;
  std::vector<double> cost_so_far;
  std::vector<int32_t> parent;
  std::vector<uint8_t> closed;
  const long s = g.index(start.x, start.y);
  const long t = g.index(goal.x, goal.y);
  auto search = [&](bool pocket) {
    cost_so_far.assign(size_t(n), kInf);
    parent.assign(size_t(n), -1);
    closed.assign(size_t(n), 0);
    long expanded = 0;
    std::priority_queue<Node> open;
    cost_so_far[size_t(s)] = 0.0;
    open.push(Node{octile(goal.x - start.x, goal.y - start.y), 0.0, s});
    static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    while (!open.empty()) {
      const Node cur = open.top();
      open.pop();
      if (closed[size_t(cur.index)]) continue;
      closed[size_t(cur.index)] = 1;
      ++expanded;
      if (cur.index == t) break;
      const int cx = int(cur.index % g.width);
      const int cy = int(cur.index / g.width);
      const bool escaping = !traversable(g, Cell{cx, cy}, o) || (pocket && escapable(cx, cy, true));
      for (int k = 0; k < 8; ++k) {
        const int nx = cx + kDx[k];
        const int ny = cy + kDy[k];
        if (!g.inBounds(nx, ny)) continue;
        const long ni = g.index(nx, ny);
        if (closed[size_t(ni)]) continue;
        const double fac = factor(nx, ny, escaping, pocket);
        if (fac == kInf) continue;
        double len = 1.0;
        if (k >= 4) {
          // A diagonal step may not cut the corner of a blocked cell.
          if (factor(cx + kDx[k], cy, escaping, pocket) == kInf ||
              factor(cx, cy + kDy[k], escaping, pocket) == kInf)
            continue;
          len = kSqrt2;
        }
        const double ng = cur.g + len * fac;
        if (ng < cost_so_far[size_t(ni)]) {
          cost_so_far[size_t(ni)] = ng;
          parent[size_t(ni)] = int32_t(cur.index);
          open.push(Node{ng + octile(goal.x - nx, goal.y - ny), ng, ni});
        }
      }
    }
    return expanded;
  };
  out.expanded = search(false);
  if (!closed[size_t(t)] && o.pocket_max_cells > 0 && out.expanded <= o.pocket_max_cells &&
      traversable(g, start, o))
    out.expanded += search(true);
  if (!closed[size_t(t)]) {
    out.reason = "no path: the goal is not reachable from the start";
    return out;
  }
  out.found = true;
  out.cost = cost_so_far[size_t(t)];
  for (long i = t; i != -1; i = parent[size_t(i)])
    out.cells.push_back(Cell{int(i % g.width), int(i / g.width)});
  std::reverse(out.cells.begin(), out.cells.end());
  return out;
}

bool lineOfSight(const Grid2D& g, Cell a, Cell b, int max_cost, const PlannerOptions& o) {
  auto ok = [&](int x, int y) {
    if (!g.inBounds(x, y)) return false;
    const int v = effectiveValue(g, x, y, o);
    return v >= 0 && v < o.lethal_cost && v <= max_cost;
  };
  // Integer grid traversal between the two cell centres (every cell the segment enters;
  // where it passes exactly through a corner, both side cells are checked as well).
  int x = a.x, y = a.y;
  int dx = std::abs(b.x - a.x), dy = std::abs(b.y - a.y);
  const int sx = b.x > a.x ? 1 : -1, sy = b.y > a.y ? 1 : -1;
  int n = 1 + dx + dy;
  long err = long(dx) - long(dy);
  dx *= 2;
  dy *= 2;
  for (; n > 0; --n) {
    if (!ok(x, y)) return false;
    if (err > 0) {
      x += sx;
      err -= dy;
    } else if (err < 0) {
      y += sy;
      err += dx;
    } else {
      if (n > 1 && (!ok(x + sx, y) || !ok(x, y + sy))) return false;
      x += sx;
      y += sy;
      err += dx - dy;
      --n;
    }
  }
  return true;
}

std::vector<Cell> shortcutPath(const Grid2D& g, const std::vector<Cell>& cells, const PlannerOptions& o) {
  if (cells.size() <= 2) return cells;
  auto cost = [&](Cell c) {
    if (!g.inBounds(c.x, c.y)) return 1000;
    const int v = effectiveValue(g, c.x, c.y, o);
    return v < 0 ? 1000 : v;
  };
  // Visibility is not monotone along the path: keep looking a little past the first
  // blocked cell before settling for the farthest visible one.
  constexpr size_t kLookPast = 40;
  std::vector<Cell> out{cells.front()};
  size_t i = 0;
  const size_t last = cells.size() - 1;
  while (i < last) {
    size_t best = i + 1;
    int stretch_max = std::max(cost(cells[i]), cost(cells[i + 1]));
    for (size_t j = i + 2; j <= last; ++j) {
      stretch_max = std::max(stretch_max, cost(cells[j]));
      const int allowed = stretch_max + int(std::lround(o.shortcut_cost_slack));
      if (lineOfSight(g, cells[i], cells[j], allowed, o))
        best = j;
      else if (j - best > kLookPast)
        break;
    }
    out.push_back(cells[best]);
    i = best;
  }
  return out;
}

bool pathClear(const Grid2D& g, const std::vector<Cell>& v, const PlannerOptions& o) {
  if (v.empty()) return true;
  if (v.size() == 1) return traversable(g, v.front(), o);
  for (size_t i = 0; i + 1 < v.size(); ++i)
    if (!lineOfSight(g, v[i], v[i + 1], 1000, o)) return false;
  return true;
}

double pathLength(const Grid2D& g, const std::vector<Cell>& v) {
  double len = 0.0;
  for (size_t i = 0; i + 1 < v.size(); ++i)
    len += std::hypot(double(v[i + 1].x - v[i].x), double(v[i + 1].y - v[i].y));
  return len * g.resolution;
}

}  // namespace placard_discovery
