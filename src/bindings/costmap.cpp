// The inflated costmap (costmap.hpp): Grid2D in, Grid2D of costs out.
#include <pybind11/pybind11.h>

#include "placard_discovery/costmap.hpp"
#include "registry.hpp"

namespace py = pybind11;
using placard_discovery::CellBox;
using placard_discovery::Grid2D;
using placard_discovery::InflationParams;

PD_BINDING(costmap) {
  py::class_<InflationParams>(m, "InflationParams",
                              "Inflation parameters, costmap_2d's names (metres, 1/m).")
      .def(py::init([](double inscribed_radius, double inflation_radius, double cost_scaling_factor,
                       int lethal_threshold, bool inflate_unknown, bool unknown_is_obstacle) {
             InflationParams p;
             p.inscribed_radius = inscribed_radius;
             p.inflation_radius = inflation_radius;
             p.cost_scaling_factor = cost_scaling_factor;
             p.lethal_threshold = lethal_threshold;
             p.inflate_unknown = inflate_unknown;
             p.unknown_is_obstacle = unknown_is_obstacle;
             p.validate();
             return p;
           }),
           py::arg("inscribed_radius") = InflationParams().inscribed_radius,
           py::arg("inflation_radius") = InflationParams().inflation_radius,
           py::arg("cost_scaling_factor") = InflationParams().cost_scaling_factor,
           py::arg("lethal_threshold") = InflationParams().lethal_threshold,
           py::arg("inflate_unknown") = InflationParams().inflate_unknown,
           py::arg("unknown_is_obstacle") = InflationParams().unknown_is_obstacle)
      .def_readwrite("inscribed_radius", &InflationParams::inscribed_radius)
      .def_readwrite("inflation_radius", &InflationParams::inflation_radius)
      .def_readwrite("cost_scaling_factor", &InflationParams::cost_scaling_factor)
      .def_readwrite("lethal_threshold", &InflationParams::lethal_threshold)
      .def_readwrite("inflate_unknown", &InflationParams::inflate_unknown)
      .def_readwrite("unknown_is_obstacle", &InflationParams::unknown_is_obstacle)
      .def("validate", &InflationParams::validate);

  m.attr("LETHAL_COST") = int(placard_discovery::kLethalCost);
  m.attr("INSCRIBED_COST") = int(placard_discovery::kInscribedCost);

  m.def("inflate",
        [](const Grid2D& grid, const InflationParams& params) {
          py::gil_scoped_release release;
          return placard_discovery::inflate(grid, params);
        },
        py::arg("grid"), py::arg("params") = InflationParams(),
        "Inflated costmap of an occupancy grid: 100 on obstacles, 99 within the inscribed "
        "radius, 98*exp(-k (d - inscribed)) out to the inflation radius, else the cell's value.");
  m.def("inflate_region",
        [](const Grid2D& grid, const CellBox& changed, Grid2D& costmap,
           const InflationParams& params) {
          py::gil_scoped_release release;
          return placard_discovery::inflateRegion(grid, changed, costmap, params);
        },
        py::arg("grid"), py::arg("changed"), py::arg("costmap"), py::arg("params") = InflationParams(),
        "Updates costmap (= inflate(old grid)) in place after the cells of `changed` changed; "
        "returns the box of costmap cells recomputed.");
  m.def("inflation_cost", &placard_discovery::inflationCost, py::arg("distance_m"),
        py::arg("params") = InflationParams(),
        "The falloff cost 0..98 at a distance [m] beyond the inscribed radius.");
}
