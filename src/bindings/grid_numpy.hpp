// Conversions between Grid2D and numpy arrays, shared by every binding that takes a grid.
#pragma once

#include <pybind11/numpy.h>

#include <cstring>

#include "placard_discovery/grid.hpp"

namespace placard_discovery::bindings {

using GridArray = pybind11::array_t<int8_t, pybind11::array::c_style | pybind11::array::forcecast>;

/// A Grid2D holding a copy of a (height, width) int8 array.
inline Grid2D gridFromArray(const GridArray& cells, double resolution, double origin_x,
                            double origin_y) {
  if (cells.ndim() != 2) throw std::invalid_argument("grid cells must be a 2-D (height, width) array");
  Grid2D g(int(cells.shape(1)), int(cells.shape(0)), resolution, origin_x, origin_y);
  if (!g.data.empty()) std::memcpy(g.data.data(), cells.data(), g.data.size());
  return g;
}

/// A new (height, width) int8 array with the grid's cells.
inline GridArray gridToArray(const Grid2D& g) {
  GridArray out({g.height, g.width});
  if (!g.data.empty()) std::memcpy(out.mutable_data(), g.data.data(), g.data.size());
  return out;
}

}  // namespace placard_discovery::bindings
