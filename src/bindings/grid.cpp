// Grid2D <-> numpy: grids cross the boundary as (height, width) int8 arrays plus geometry.
#include "grid_numpy.hpp"

#include <pybind11/numpy.h>

#include "registry.hpp"

namespace py = pybind11;
using placard_discovery::CellBox;
using placard_discovery::Grid2D;

PD_BINDING(grid) {
  py::class_<CellBox>(m, "CellBox", "Inclusive cell box [x0, x1] x [y0, y1].")
      .def(py::init<>())
      .def(py::init([](int x0, int y0, int x1, int y1) { return CellBox{x0, y0, x1, y1}; }),
           py::arg("x0"), py::arg("y0"), py::arg("x1"), py::arg("y1"))
      .def_readwrite("x0", &CellBox::x0)
      .def_readwrite("y0", &CellBox::y0)
      .def_readwrite("x1", &CellBox::x1)
      .def_readwrite("y1", &CellBox::y1)
      .def("empty", &CellBox::empty)
      .def("area", &CellBox::area)
      .def("contains", &CellBox::contains, py::arg("x"), py::arg("y"))
      .def("merged", &CellBox::merged, py::arg("other"))
      .def("grown", &CellBox::grown, py::arg("margin"), py::arg("width"), py::arg("height"))
      .def("__eq__", &CellBox::operator==)
      .def("__repr__", [](const CellBox& b) {
        return b.empty() ? std::string("CellBox(empty)")
                         : "CellBox(x0=" + std::to_string(b.x0) + ", y0=" + std::to_string(b.y0) +
                               ", x1=" + std::to_string(b.x1) + ", y1=" + std::to_string(b.y1) + ")";
      });

  py::class_<Grid2D>(m, "Grid2D", "Occupancy grid: -1 unknown, 0 free, 100 occupied.")
      .def(py::init([](py::array_t<int8_t, py::array::c_style | py::array::forcecast> cells,
                       double resolution, double origin_x, double origin_y) {
             return placard_discovery::bindings::gridFromArray(cells, resolution, origin_x,
                                                               origin_y);
           }),
           py::arg("cells"), py::arg("resolution"), py::arg("origin_x") = 0.0,
           py::arg("origin_y") = 0.0)
      .def_readonly("width", &Grid2D::width)
      .def_readonly("height", &Grid2D::height)
      .def_readonly("resolution", &Grid2D::resolution)
      .def_readonly("origin_x", &Grid2D::origin_x)
      .def_readonly("origin_y", &Grid2D::origin_y)
      .def("to_array", &placard_discovery::bindings::gridToArray,
           "The cells as a new (height, width) int8 array.")
      .def("world_to_cell",
           [](const Grid2D& g, double mx, double my) -> py::object {
             int x, y;
             if (!g.worldToCell(mx, my, x, y)) return py::none();
             return py::make_tuple(x, y);
           },
           py::arg("mx"), py::arg("my"), "Cell (x, y) holding a map point, or None outside.")
      .def("cell_to_world",
           [](const Grid2D& g, int x, int y) {
             double mx, my;
             g.cellToWorld(x, y, mx, my);
             return py::make_tuple(mx, my);
           },
           py::arg("x"), py::arg("y"), "Map coordinates [m] of a cell's centre.");

  m.def("changed_box", &placard_discovery::changedBox, py::arg("before"), py::arg("after"),
        "Smallest box holding every cell that differs between two grids of equal size.");
}
