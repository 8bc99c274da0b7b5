#include "placard_discovery/costmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace placard_discovery {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

bool isObstacle(int8_t v, const InflationParams& p) {
  return v >= p.lethal_threshold || (p.unknown_is_obstacle && v == kUnknown);
}

// Lower envelope of the parabolas (q - p)^2 + f[p] over the finite f[p] (1-D exact squared
// distance, Felzenszwalb & Huttenlocher). f and d hold n values with the given strides.
void envelope1d(const float* f, float* d, int n, std::vector<int>& v, std::vector<double>& z) {
  v.resize(n);
  z.resize(n + 1);
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;  // no parabola: keeps infinities out of the arithmetic
    const double fq = double(f[q]) + double(q) * q;
    double s = -std::numeric_limits<double>::infinity();
    while (k >= 0) {
      const int p = v[k];
      s = (fq - (double(f[p]) + double(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -std::numeric_limits<double>::infinity() : s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) {
    std::fill(d, d + n, kInf);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = double(q) - v[j];
    d[q] = float(dq * dq + f[v[j]]);
  }
}

// Cost by integer squared distance [cells^2], 0..max_sq; beyond max_sq the cost is 0.
std::vector<int8_t> costTable(double resolution, const InflationParams& p, long& max_sq) {
  const double r_cells = p.inflation_radius / resolution;
  max_sq = long(std::floor(r_cells * r_cells + 1e-9));
  std::vector<int8_t> table(size_t(max_sq) + 1, 0);
  for (long s = 0; s <= max_sq; ++s) {
    const double d_m = std::sqrt(double(s)) * resolution;
    if (s == 0)
      table[s] = kLethalCost;
    else if (d_m <= p.inscribed_radius + 1e-9)
      table[s] = kInscribedCost;
    else
      table[s] = inflationCost(d_m, p);
  }
  return table;
}

// Writes the costs of the cells of `out` (a box of grid) from the distance transform of
// `window` (a box holding out grown by the inflation radius).
void writeCosts(const Grid2D& grid, const CellBox& window, const CellBox& out,
                const InflationParams& p, Grid2D& costmap) {
  const std::vector<float> sq = squaredDistanceTransform(grid, window, p);
  long max_sq = 0;
  const std::vector<int8_t> table = costTable(grid.resolution, p, max_sq);
  const int ww = window.x1 - window.x0 + 1;
  for (int y = out.y0; y <= out.y1; ++y) {
    const float* srow = sq.data() + size_t(y - window.y0) * ww - window.x0;
    const int8_t* in = &grid.data[grid.index(0, y)];
    int8_t* dst = &costmap.data[costmap.index(0, y)];
    for (int x = out.x0; x <= out.x1; ++x) {
      const float s = srow[x];
      const int8_t c = s <= float(max_sq) ? table[long(s)] : int8_t(0);
      const int8_t v = in[x];
      if (c == kLethalCost)
        dst[x] = kLethalCost;
      else if (v == kUnknown)
        dst[x] = (c >= kInscribedCost || (p.inflate_unknown && c > 0)) ? c : kUnknown;
      else
        dst[x] = std::max(v, c);
    }
  }
}

int radiusCells(const Grid2D& grid, const InflationParams& p) {
  return int(std::ceil(p.inflation_radius / grid.resolution - 1e-9));
}

}  // namespace

void InflationParams::validate() const {
  if (!(inscribed_radius >= 0.0) || !std::isfinite(inscribed_radius))
    throw std::invalid_argument("inflation: inscribed_radius must be a finite value >= 0");
  if (!(inflation_radius >= inscribed_radius) || !std::isfinite(inflation_radius))
    throw std::invalid_argument("inflation: inflation_radius must be finite and >= inscribed_radius");
  if (!(cost_scaling_factor > 0.0) || !std::isfinite(cost_scaling_factor))
    throw std::invalid_argument("inflation: cost_scaling_factor must be a finite value > 0");
  if (lethal_threshold < 1 || lethal_threshold > 100)
    throw std::invalid_argument("inflation: lethal_threshold must lie in 1..100");
}

int8_t inflationCost(double distance_m, const InflationParams& p) {
  if (distance_m > p.inflation_radius) return 0;
  const double factor = std::exp(-p.cost_scaling_factor * (distance_m - p.inscribed_radius));
  return int8_t(std::clamp(std::floor(kMaxInflatedCost * factor), 0.0, double(kMaxInflatedCost)));
}

std::vector<float> squaredDistanceTransform(const Grid2D& grid, const CellBox& window,
                                            const InflationParams& p) {
  const CellBox w = window.clipped(grid.width, grid.height);
  if (w.empty()) return {};
  const int ww = w.x1 - w.x0 + 1, wh = w.y1 - w.y0 + 1;
  std::vector<float> col(size_t(ww) * wh);
  // Pass 1, along y: exact distance to the nearest obstacle in the same column, by two
  // sweeps (the obstacle set is binary, so no envelope is needed here).
  std::vector<int> last(ww, -1);
  for (int j = 0; j < wh; ++j) {
    const int8_t* in = &grid.data[grid.index(w.x0, w.y0 + j)];
    float* row = &col[size_t(j) * ww];
    for (int i = 0; i < ww; ++i) {
      if (isObstacle(in[i], p)) last[i] = j;
      row[i] = last[i] < 0 ? kInf : float(j - last[i]);
    }
  }
  std::fill(last.begin(), last.end(), -1);
  for (int j = wh - 1; j >= 0; --j) {
    float* row = &col[size_t(j) * ww];
    for (int i = 0; i < ww; ++i) {
      if (row[i] == 0.0f) last[i] = j;
      if (last[i] >= 0) row[i] = std::min(row[i], float(last[i] - j));
      if (row[i] != kInf) row[i] *= row[i];
    }
  }
  // Pass 2, along x: the lower envelope of parabolas over each row.
  std::vector<float> out(col.size());
  std::vector<int> v;
  std::vector<double> z;
  for (int j = 0; j < wh; ++j)
    envelope1d(&col[size_t(j) * ww], &out[size_t(j) * ww], ww, v, z);
  return out;
}

Grid2D inflate(const Grid2D& grid, const InflationParams& params) {
  params.validate();
  Grid2D costmap = grid;
  if (grid.data.empty()) return costmap;
  writeCosts(grid, grid.bounds(), grid.bounds(), params, costmap);
  return costmap;
}

CellBox inflateRegion(const Grid2D& grid, const CellBox& changed, Grid2D& costmap,
                      const InflationParams& params) {
  params.validate();
  if (costmap.width != grid.width || costmap.height != grid.height ||
      costmap.data.size() != grid.data.size())
    throw std::invalid_argument("inflateRegion: costmap and grid differ in size");
  const CellBox box = changed.clipped(grid.width, grid.height);
  if (box.empty()) return CellBox{};
  const int r = radiusCells(grid, params);
  const CellBox out = box.grown(r, grid.width, grid.height);
  // Every obstacle within the inflation radius of a cell of out lies in out grown by r.
  const CellBox window = out.grown(r, grid.width, grid.height);
  writeCosts(grid, window, out, params, costmap);
  return out;
}

}  // namespace placard_discovery
