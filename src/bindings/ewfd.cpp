// placard_discovery._core: WFD / EWFD frontier detectors, frontier blobs, path distances.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>

#include "grid_numpy.hpp"
#include "placard_discovery/ewfd.hpp"
#include "placard_discovery/frontier_goal.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace placard_discovery;

namespace {

py::array_t<int64_t> cellArray(const std::vector<long>& cells) {
  py::array_t<int64_t> out(py::ssize_t(cells.size()));
  auto* p = out.mutable_data();
  for (size_t i = 0; i < cells.size(); ++i) p[i] = cells[i];
  return out;
}

std::vector<long> cellVector(const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 1) throw std::invalid_argument("cells must be a 1-D array of linear indices");
  return std::vector<long>(a.data(), a.data() + a.shape(0));
}

}  // namespace

PD_BINDING(ewfd) {
  py::class_<WavefrontFrontierDetector>(
      m, "WavefrontFrontierDetector",
      "WFD as explore_lite runs it: a full breadth-first search from the robot's cell over "
      "free space on every update. Frontier cell: reachable free cell with an unknown "
      "4-neighbour.")
      .def(py::init([](int free_max) { return WavefrontFrontierDetector(FrontierParams{free_max}); }),
           py::arg("free_max") = 0)
      .def("update", &WavefrontFrontierDetector::update, py::arg("grid"), py::arg("robot_x"),
           py::arg("robot_y"), "Search the grid from the robot's cell (x, y).")
      .def("frontier", [](const WavefrontFrontierDetector& d) { return cellArray(d.sortedFrontier()); },
           "Frontier cells as ascending linear indices (y * width + x).")
      .def_property_readonly("searched_cells", &WavefrontFrontierDetector::searchedCells)
      .def_property_readonly("start_cell", &WavefrontFrontierDetector::startCell,
                             "Start cell (linear index) of the last update; -1: none (no free cell)")
      .def_property_readonly("free_max", [](const WavefrontFrontierDetector& d) { return d.params().free_max; });

  py::class_<ExpandingWavefrontFrontierDetector>(
      m, "ExpandingWavefrontFrontierDetector",
      "EWFD (Quin et al., ACRA 2014): keeps the searched space and the frontier and only "
      "searches the changed box of each update; same frontier set as WFD.")
      .def(py::init([](int free_max) {
             return ExpandingWavefrontFrontierDetector(FrontierParams{free_max});
           }),
           py::arg("free_max") = 0)
      .def("update", &ExpandingWavefrontFrontierDetector::update, py::arg("grid"),
           py::arg("changed"), py::arg("robot_x"), py::arg("robot_y"),
           "Update after the cells of the box `changed` changed (all others as before).")
      .def("reset", &ExpandingWavefrontFrontierDetector::reset)
      .def("frontier",
           [](const ExpandingWavefrontFrontierDetector& d) { return cellArray(d.sortedFrontier()); },
           "Frontier cells as ascending linear indices (y * width + x).")
      .def("is_frontier", &ExpandingWavefrontFrontierDetector::isFrontier, py::arg("index"))
      .def_property_readonly("searched_cells", &ExpandingWavefrontFrontierDetector::searchedCells)
      .def_property_readonly("start_cell", &ExpandingWavefrontFrontierDetector::startCell,
                             "Start cell (linear index) of the last update; -1: none (no free cell)")
      .def_property_readonly("last_update_full", &ExpandingWavefrontFrontierDetector::lastUpdateFull)
      .def_property_readonly("reached_cells", &ExpandingWavefrontFrontierDetector::reachedCells)
      .def_property_readonly("free_max", [](const ExpandingWavefrontFrontierDetector& d) { return d.params().free_max; });

  py::class_<FrontierBlob>(m, "FrontierBlob", "An 8-connected group of frontier cells.")
      .def_property_readonly("cells", [](const FrontierBlob& b) { return cellArray(b.cells); })
      .def_property_readonly("size", [](const FrontierBlob& b) { return b.cells.size(); })
      .def_readonly("centroid_x", &FrontierBlob::centroid_x)
      .def_readonly("centroid_y", &FrontierBlob::centroid_y)
      .def_readonly("closest_cell", &FrontierBlob::closest_cell);

  py::class_<FrontierBlobber>(m, "FrontierBlobber",
                              "Groups frontier cells into blobs (8-connected or across small gaps), pruning small ones.")
      .def(py::init<>())
      .def("blobs",
           [](FrontierBlobber& b, const Grid2D& grid,
              const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& frontier,
              int min_blob_cells, int link_cells) {
             return b.blobs(grid, cellVector(frontier), min_blob_cells, link_cells);
           },
           py::arg("grid"), py::arg("frontier"), py::arg("min_blob_cells") = 10,
           py::arg("link_cells") = 1,
           "Blobs of at least min_blob_cells frontier cells; cells within link_cells of each "
           "other (Chebyshev) are joined (1: 8-connected).");

  m.def("path_distance_field",
        [](const Grid2D& grid, int x, int y, int traversable_max) {
          if (!grid.inBounds(x, y)) throw std::invalid_argument("start cell outside the grid");
          const std::vector<float> f = pathDistanceField(grid, grid.index(x, y), traversable_max);
          py::array_t<float> out({grid.height, grid.width});
          std::memcpy(out.mutable_data(), f.data(), f.size() * sizeof(float));
          return out;
        },
        py::arg("grid"), py::arg("x"), py::arg("y"), py::arg("traversable_max") = 0,
        "Path length [m] from cell (x, y) to every cell over cells 0..traversable_max, "
        "8-connected, no corner cutting; inf where unreachable. A (height, width) float32 array.");

  m.def("descend_path",
        [](const Grid2D& grid, const py::array_t<float, py::array::c_style | py::array::forcecast>& field,
           long goal) {
          if (field.ndim() != 2 || field.shape(0) != grid.height || field.shape(1) != grid.width)
            throw std::invalid_argument("field must be a (height, width) array of the grid");
          std::vector<float> f(field.data(), field.data() + field.size());
          return cellArray(descendPath(grid, f, goal));
        },
        py::arg("grid"), py::arg("field"), py::arg("goal"),
        "Linear cells of a shortest path from the field's start to goal (empty: unreachable).");

  m.def("grid_values",
        [](const Grid2D& grid, const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& cells) {
          const std::vector<long> idx = cellVector(cells);
          py::array_t<int8_t> out(py::ssize_t(idx.size()));
          auto* p = out.mutable_data();
          for (size_t i = 0; i < idx.size(); ++i) {
            if (idx[i] < 0 || idx[i] >= long(grid.data.size()))
              throw std::out_of_range("cell index outside the grid");
            p[i] = grid.data[idx[i]];
          }
          return out;
        },
        py::arg("grid"), py::arg("cells"), "Values of the cells (linear indices) of a grid.");

  m.def("patch_grid",
        [](Grid2D& grid, int x0, int y0, const bindings::GridArray& cells) {
          if (cells.ndim() != 2) throw std::invalid_argument("patch must be a 2-D (height, width) array");
          const int pw = int(cells.shape(1)), ph = int(cells.shape(0));
          if (x0 < 0 || y0 < 0 || x0 + pw > grid.width || y0 + ph > grid.height)
            throw std::invalid_argument("patch does not fit in the grid");
          for (int r = 0; r < ph; ++r)
            std::memcpy(&grid.data[grid.index(x0, y0 + r)], cells.data(r, 0), size_t(pw));
          return CellBox{x0, y0, x0 + pw - 1, y0 + ph - 1};
        },
        py::arg("grid"), py::arg("x0"), py::arg("y0"), py::arg("cells"),
        "Write a (h, w) int8 patch into the grid at cell (x0, y0) in place; returns its box.");
}
