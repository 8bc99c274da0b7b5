#include "placard_discovery/grid.hpp"

#include <algorithm>
#include <cmath>

namespace placard_discovery {

CellBox CellBox::merged(const CellBox& o) const {
  if (empty()) return o;
  if (o.empty()) return *this;
  return CellBox{std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

CellBox CellBox::clipped(int width, int height) const {
  if (empty()) return CellBox{};
  CellBox b{std::max(x0, 0), std::max(y0, 0), std::min(x1, width - 1), std::min(y1, height - 1)};
  return b.empty() ? CellBox{} : b;
}

CellBox CellBox::grown(int margin, int width, int height) const {
  if (empty()) return CellBox{};
  return CellBox{x0 - margin, y0 - margin, x1 + margin, y1 + margin}.clipped(width, height);
}

Grid2D::Grid2D(int w, int h, double res, double ox, double oy, int8_t fill)
    : width(w), height(h), resolution(res), origin_x(ox), origin_y(oy) {
  if (w < 0 || h < 0) throw std::invalid_argument("Grid2D: negative size");
  if (!(res > 0.0)) throw std::invalid_argument("Grid2D: resolution must be > 0");
  data.assign(size_t(w) * size_t(h), fill);
}

bool Grid2D::worldToCell(double mx, double my, int& x, int& y) const {
  const double fx = std::floor((mx - origin_x) / resolution);
  const double fy = std::floor((my - origin_y) / resolution);
  if (!std::isfinite(fx) || !std::isfinite(fy)) return false;
  if (fx < 0 || fy < 0 || fx >= width || fy >= height) return false;
  x = int(fx);
  y = int(fy);
  return true;
}

void Grid2D::cellToWorld(int x, int y, double& mx, double& my) const {
  mx = origin_x + (x + 0.5) * resolution;
  my = origin_y + (y + 0.5) * resolution;
}

CellBox changedBox(const Grid2D& a, const Grid2D& b) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("changedBox: grids differ in size");
  CellBox box;
  for (int y = 0; y < a.height; ++y) {
    const int8_t* ra = &a.data[a.index(0, y)];
    const int8_t* rb = &b.data[b.index(0, y)];
    for (int x = 0; x < a.width; ++x)
      if (ra[x] != rb[x]) box = box.merged(CellBox{x, y, x, y});
  }
  return box;
}

}  // namespace placard_discovery
