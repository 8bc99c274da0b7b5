// The OctoMap mapper (octomap_mapper.hpp): depth frames in, the projected Grid2D out.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>

#include "placard_discovery/octomap_mapper.hpp"
#include "registry.hpp"

namespace py = pybind11;
using placard_discovery::CellBox;
using placard_discovery::Grid2D;
using placard_discovery::InsertResult;
using placard_discovery::OctoMapper;
using placard_discovery::OctoMapperParams;
using placard_discovery::PinholeIntrinsics;

namespace {

// K as a 3x3 matrix (CameraInfo.K reshaped) or as (fx, fy, cx, cy).
PinholeIntrinsics intrinsicsFrom(const py::array_t<double, py::array::c_style | py::array::forcecast>& k) {
  PinholeIntrinsics K;
  if (k.ndim() == 2 && k.shape(0) == 3 && k.shape(1) == 3) {
    K.fx = k.at(0, 0);
    K.fy = k.at(1, 1);
    K.cx = k.at(0, 2);
    K.cy = k.at(1, 2);
  } else if (k.size() == 9) {
    const double* d = k.data();
    K.fx = d[0], K.fy = d[4], K.cx = d[2], K.cy = d[5];
  } else if (k.size() == 4) {
    const double* d = k.data();
    K.fx = d[0], K.fy = d[1], K.cx = d[2], K.cy = d[3];
  } else {
    throw std::invalid_argument("K must be a 3x3 matrix, 9 values (CameraInfo.K) or (fx, fy, cx, cy)");
  }
  return K;
}

Eigen::Isometry3d poseFrom(const Eigen::Matrix4d& T) {
  if (!T.allFinite()) throw std::invalid_argument("OctoMapper: camera pose is not finite");
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    throw std::invalid_argument("OctoMapper: T_map_camera's last row must be (0, 0, 0, 1)");
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.linear() = T.topLeftCorner<3, 3>();
  iso.translation() = T.topRightCorner<3, 1>();
  return iso;
}

}  // namespace

PD_BINDING(octomap_mapper) {
  py::class_<OctoMapperParams>(m, "OctoMapperParams",
                               "Mapper parameters (metres, probabilities; octomap_server's names).")
      .def(py::init<>())
      .def_readwrite("resolution", &OctoMapperParams::resolution)
      .def_readwrite("max_range", &OctoMapperParams::max_range)
      .def_readwrite("min_range", &OctoMapperParams::min_range)
      .def_readwrite("hit_offset", &OctoMapperParams::hit_offset)
      .def_readwrite("hit", &OctoMapperParams::hit)
      .def_readwrite("miss", &OctoMapperParams::miss)
      .def_readwrite("clamp_min", &OctoMapperParams::clamp_min)
      .def_readwrite("clamp_max", &OctoMapperParams::clamp_max)
      .def_readwrite("occupancy_min_z", &OctoMapperParams::occupancy_min_z)
      .def_readwrite("occupancy_max_z", &OctoMapperParams::occupancy_max_z)
      .def_readwrite("pixel_stride", &OctoMapperParams::pixel_stride)
      .def_readwrite("no_return_clears", &OctoMapperParams::no_return_clears)
      .def_readwrite("nan_is_no_return", &OctoMapperParams::nan_is_no_return)
      .def_readwrite("invalid_guard_range", &OctoMapperParams::invalid_guard_range)
      .def_readwrite("guard_frustum_edge", &OctoMapperParams::guard_frustum_edge)
      .def_readwrite("guard_frustum_edge_from", &OctoMapperParams::guard_frustum_edge_from)
      .def_readwrite("discretize", &OctoMapperParams::discretize)
      .def_readwrite("reference_insert", &OctoMapperParams::reference_insert)
      .def_readwrite("band_only", &OctoMapperParams::band_only)
      .def_readwrite("bound_min_x", &OctoMapperParams::bound_min_x)
      .def_readwrite("bound_min_y", &OctoMapperParams::bound_min_y)
      .def_readwrite("bound_max_x", &OctoMapperParams::bound_max_x)
      .def_readwrite("bound_max_y", &OctoMapperParams::bound_max_y)
      .def_readwrite("grow_margin", &OctoMapperParams::grow_margin)
      .def("validate", &OctoMapperParams::validate);

  py::class_<InsertResult>(m, "InsertResult", "What one insertion did.")
      .def_readonly("changed", &InsertResult::changed)
      .def_readonly("resized", &InsertResult::resized)
      .def_readonly("points_hit", &InsertResult::points_hit)
      .def_readonly("rays_free", &InsertResult::rays_free)
      .def_readonly("points_dropped", &InsertResult::points_dropped)
      .def_readonly("rays_guarded", &InsertResult::rays_guarded)
      .def_readonly("voxels_changed", &InsertResult::voxels_changed)
      .def_readonly("update_ms", &InsertResult::update_ms)
      .def_readonly("project_ms", &InsertResult::project_ms);

  py::class_<OctoMapper>(m, "OctoMapper",
                         "Depth frames -> octomap::OcTree -> incrementally projected 2-D grid.")
      .def(py::init<const OctoMapperParams&>(), py::arg("params") = OctoMapperParams())
      .def(
          "insert_depth",
          [](OctoMapper& self, py::array_t<float, py::array::c_style | py::array::forcecast> depth_m,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& K,
             const Eigen::Matrix4d& T_map_camera) {
            if (depth_m.ndim() != 2)
              throw std::invalid_argument("depth must be a 2-D (height, width) float32 array [m]");
            const PinholeIntrinsics k = intrinsicsFrom(K);
            const Eigen::Isometry3d T = poseFrom(T_map_camera);
            const int h = int(depth_m.shape(0)), w = int(depth_m.shape(1));
            const float* data = depth_m.data();
            py::gil_scoped_release release;
            return self.insertDepth(data, w, h, w, k, T);
          },
          py::arg("depth_m"), py::arg("K"), py::arg("T_map_camera"),
          "Insert a depth image [m] (NaN invalid, +inf no return) seen with K (3x3 or "
          "fx, fy, cx, cy) from the 4x4 camera (optical frame) pose in map.")
      .def(
          "insert_points",
          [](OctoMapper& self, const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>& p_map,
             const Eigen::Vector3d& origin_map) {
            std::vector<Eigen::Vector3d> pts(size_t(p_map.rows()));
            for (Eigen::Index i = 0; i < p_map.rows(); ++i) pts[size_t(i)] = p_map.row(i).transpose();
            py::gil_scoped_release release;
            return self.insertPoints(pts, origin_map);
          },
          py::arg("p_map"), py::arg("origin_map"),
          "Insert an (N, 3) point cloud in map seen from origin_map (ray casting).")
      .def("grid", &OctoMapper::grid, "The incrementally projected grid (a copy).")
      .def("grid_array",
           [](const OctoMapper& self) {
             const Grid2D& g = self.grid();
             py::array_t<int8_t> out({g.height, g.width});
             if (!g.data.empty()) std::memcpy(out.mutable_data(), g.data.data(), g.data.size());
             return out;
           },
           "The grid's cells as a new (height, width) int8 array.")
      .def(
          "project_full",
          [](const OctoMapper& self) {
            py::gil_scoped_release release;
            return self.projectFull();
          },
          "A fresh projection of the whole tree onto the current grid geometry.")
      .def("reset", &OctoMapper::reset, "Forget everything.")
      .def("clear_box", &OctoMapper::clearBox, py::arg("min"), py::arg("max"),
           "octomap_server's clear_bbx: every leaf inside the box [min, max] (map frame [m]) "
           "set free at the clamping minimum, the projection rebuilt; the leaves changed.")
      .def_property_readonly("params", &OctoMapper::params)
      .def("num_leaves", &OctoMapper::numLeaves)
      .def("occupancy_at", &OctoMapper::occupancyAt, py::arg("x"), py::arg("y"), py::arg("z"),
           "Occupancy probability of the voxel holding a map point [m]; -1 when unknown.")
      .def("write_binary", &OctoMapper::writeBinary, py::arg("path"),
           "Write the tree as an OctoMap .bt file.")
      .def("write", &OctoMapper::write, py::arg("path"),
           "Write the whole tree with its log-odds (.ot); read() restores it.")
      .def("read", &OctoMapper::read, py::arg("path"),
           "Replace the map by a tree written with write() (same resolution): tree, grid and "
           "incremental counts. False, the map unchanged, when the file is not such a tree.");
}
