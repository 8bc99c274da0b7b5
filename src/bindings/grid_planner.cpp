// Global planner (grid_planner.hpp): cells cross the boundary as (N, 2) int32 arrays of (x, y).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "placard_discovery/grid_planner.hpp"
#include "registry.hpp"

namespace py = pybind11;
using placard_discovery::Cell;
using placard_discovery::Grid2D;
using placard_discovery::GridPath;
using placard_discovery::PlannerOptions;

namespace {

using CellArray = py::array_t<int32_t, py::array::c_style | py::array::forcecast>;

std::vector<Cell> cellsFromArray(const CellArray& a) {
  if (a.ndim() != 2 || a.shape(1) != 2) throw std::invalid_argument("cells must be an (N, 2) array of (x, y)");
  std::vector<Cell> out(size_t(a.shape(0)));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[size_t(i)] = Cell{r(i, 0), r(i, 1)};
  return out;
}

CellArray cellsToArray(const std::vector<Cell>& cells) {
  CellArray out({py::ssize_t(cells.size()), py::ssize_t(2)});
  auto w = out.mutable_unchecked<2>();
  for (size_t i = 0; i < cells.size(); ++i) {
    w(py::ssize_t(i), 0) = cells[i].x;
    w(py::ssize_t(i), 1) = cells[i].y;
  }
  return out;
}

Cell cellFrom(const std::pair<int, int>& c) { return Cell{c.first, c.second}; }

}  // namespace

PD_BINDING(grid_planner) {
  py::class_<PlannerOptions>(m, "PlannerOptions", "Options of the grid planner (see grid_planner.hpp).")
      .def(py::init<>())
      .def(py::init([](int lethal_cost, bool allow_unknown, int unknown_cost, double cost_weight,
                       double shortcut_cost_slack, int start_escape_cells, int pocket_max_cells) {
             PlannerOptions o;
             o.lethal_cost = lethal_cost;
             o.allow_unknown = allow_unknown;
             o.unknown_cost = unknown_cost;
             o.cost_weight = cost_weight;
             o.shortcut_cost_slack = shortcut_cost_slack;
             o.start_escape_cells = start_escape_cells;
             o.pocket_max_cells = pocket_max_cells;
             return o;
           }),
           py::arg("lethal_cost") = 99, py::arg("allow_unknown") = false, py::arg("unknown_cost") = 50,
           py::arg("cost_weight") = 3.0, py::arg("shortcut_cost_slack") = 0.0,
           py::arg("start_escape_cells") = 10, py::arg("pocket_max_cells") = 800)
      .def_readwrite("lethal_cost", &PlannerOptions::lethal_cost)
      .def_readwrite("allow_unknown", &PlannerOptions::allow_unknown)
      .def_readwrite("unknown_cost", &PlannerOptions::unknown_cost)
      .def_readwrite("cost_weight", &PlannerOptions::cost_weight)
      .def_readwrite("shortcut_cost_slack", &PlannerOptions::shortcut_cost_slack)
      .def_readwrite("start_escape_cells", &PlannerOptions::start_escape_cells)
      .def_readwrite("pocket_max_cells", &PlannerOptions::pocket_max_cells);

  py::class_<GridPath>(m, "GridPath", "A planned path of cells, or why there is none.")
      .def_readonly("found", &GridPath::found)
      .def_readonly("cost", &GridPath::cost)
      .def_readonly("expanded", &GridPath::expanded)
      .def_readonly("reason", &GridPath::reason)
      .def_property_readonly("cells", [](const GridPath& p) { return cellsToArray(p.cells); },
                             "(N, 2) int32 cells (x, y), start to goal");

  m.def("plan_path",
        [](const Grid2D& g, std::pair<int, int> start, std::pair<int, int> goal, const PlannerOptions& o) {
          py::gil_scoped_release release;
          return placard_discovery::planPath(g, cellFrom(start), cellFrom(goal), o);
        },
        py::arg("costmap"), py::arg("start"), py::arg("goal"), py::arg("options") = PlannerOptions(),
        "8-connected cost-aware A* from cell start (x, y) to cell goal (x, y).");
  m.def("shortcut_path",
        [](const Grid2D& g, const CellArray& cells, const PlannerOptions& o) {
          return cellsToArray(placard_discovery::shortcutPath(g, cellsFromArray(cells), o));
        },
        py::arg("costmap"), py::arg("cells"), py::arg("options") = PlannerOptions(),
        "Line-of-sight shortcutting of an (N, 2) cell path; returns the kept vertices.");
  m.def("line_of_sight",
        [](const Grid2D& g, std::pair<int, int> a, std::pair<int, int> b, int max_cost,
           const PlannerOptions& o) {
          return placard_discovery::lineOfSight(g, cellFrom(a), cellFrom(b), max_cost, o);
        },
        py::arg("costmap"), py::arg("a"), py::arg("b"), py::arg("max_cost") = 98,
        py::arg("options") = PlannerOptions(),
        "True when the segment between two cell centres crosses only traversable cells <= max_cost.");
  m.def("path_clear",
        [](const Grid2D& g, const CellArray& cells, const PlannerOptions& o) {
          return placard_discovery::pathClear(g, cellsFromArray(cells), o);
        },
        py::arg("costmap"), py::arg("cells"), py::arg("options") = PlannerOptions(),
        "True when every segment of the polyline is traversable in this costmap.");
  m.def("traversable",
        [](const Grid2D& g, std::pair<int, int> c, const PlannerOptions& o) {
          return placard_discovery::traversable(g, cellFrom(c), o);
        },
        py::arg("costmap"), py::arg("cell"), py::arg("options") = PlannerOptions());
  m.def("path_length",
        [](const Grid2D& g, const CellArray& cells) {
          return placard_discovery::pathLength(g, cellsFromArray(cells));
        },
        py::arg("costmap"), py::arg("cells"), "Length of a cell polyline [m].");
}
