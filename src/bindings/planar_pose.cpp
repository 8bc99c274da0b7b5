// Planar pose solver: corners (N, 2) [px] + K (3, 3) -> PlanarPose (numpy matrices).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "placard_discovery/planar_pose.hpp"
#include "registry.hpp"

namespace py = pybind11;
using placard_discovery::PlanarPose;
using placard_discovery::PlanarPoseOptions;
using placard_discovery::PlanarPoseStatus;

namespace {

using PointArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<Eigen::Vector2d> pointsFromArray(const PointArray& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw std::invalid_argument(std::string(name) + " must be an (N, 2) array");
  std::vector<Eigen::Vector2d> pts(size_t(a.shape(0)));
  const double* d = a.data();
  for (size_t i = 0; i < pts.size(); ++i) pts[i] = Eigen::Vector2d(d[2 * i], d[2 * i + 1]);
  return pts;
}

Eigen::Matrix3d matrixFromArray(const PointArray& a) {
  if (a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3)
    throw std::invalid_argument("K must be a (3, 3) array");
  const double* d = a.data();
  Eigen::Matrix3d K;
  K << d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], d[8];
  return K;
}

}  // namespace

PD_BINDING(planar_pose) {
  py::enum_<PlanarPoseStatus>(m, "PlanarPoseStatus", "Why a planar pose is (in)valid.")
      .value("valid", PlanarPoseStatus::kValid)
      .value("bad_input", PlanarPoseStatus::kBadInput)
      .value("degenerate", PlanarPoseStatus::kDegenerate)
      .value("behind_camera", PlanarPoseStatus::kBehindCamera)
      .value("implausible", PlanarPoseStatus::kImplausible);

  py::class_<PlanarPoseOptions>(m, "PlanarPoseOptions", "Options of solve_planar_pose.")
      .def(py::init<>())
      .def_readwrite("width_m", &PlanarPoseOptions::width_m)
      .def_readwrite("height_m", &PlanarPoseOptions::height_m)
      .def_readwrite("refine", &PlanarPoseOptions::refine)
      .def_readwrite("max_iterations", &PlanarPoseOptions::max_iterations)
      .def_readwrite("min_distance_m", &PlanarPoseOptions::min_distance_m)
      .def_readwrite("max_distance_m", &PlanarPoseOptions::max_distance_m)
      .def_readwrite("max_view_angle_deg", &PlanarPoseOptions::max_view_angle_deg)
      .def_readwrite("max_reprojection_error_px", &PlanarPoseOptions::max_reprojection_error_px);

  py::class_<PlanarPose>(m, "PlanarPose",
                         "Pose of a placard in the camera optical frame (T_camera_placard).")
      .def_readonly("status", &PlanarPose::status)
      .def_property_readonly("valid", &PlanarPose::valid)
      .def_property_readonly("reason",
                             [](const PlanarPose& p) { return placard_discovery::toString(p.status); })
      .def_readonly("R_camera_placard", &PlanarPose::R_camera_placard)
      .def_readonly("t_camera_placard", &PlanarPose::t_camera_placard)
      .def_readonly("H", &PlanarPose::H)
      .def_readonly("reprojection_error_px", &PlanarPose::reprojection_error_px)
      .def_readonly("scale_ratio", &PlanarPose::scale_ratio)
      .def_readonly("view_angle_deg", &PlanarPose::view_angle_deg)
      .def_readonly("iterations", &PlanarPose::iterations)
      .def("__repr__", [](const PlanarPose& p) {
        return std::string("PlanarPose(") + placard_discovery::toString(p.status) +
               ", t=[" + std::to_string(p.t_camera_placard.x()) + ", " +
               std::to_string(p.t_camera_placard.y()) + ", " + std::to_string(p.t_camera_placard.z()) +
               "], reprojection_error_px=" + std::to_string(p.reprojection_error_px) + ")";
      });

  // A few microseconds per call: the corners are read from the numpy buffer into a stack
  // array (no std::vector), and the GIL is kept (releasing and re-taking it costs more
  // than the solve could overlap).
  m.def("solve_planar_pose",
        [](const PointArray& corners_px, const PointArray& K, const PlanarPoseOptions* options) {
          if (corners_px.ndim() != 2 || corners_px.shape(1) != 2)
            throw std::invalid_argument("corners_px must be an (N, 2) array");
          static const PlanarPoseOptions kDefaults{};
          const PlanarPoseOptions& opt = options ? *options : kDefaults;
          if (corners_px.shape(0) != 4) return PlanarPose{};  // bad_input
          const double* d = corners_px.data();
          const Eigen::Vector2d corners[4] = {{d[0], d[1]}, {d[2], d[3]}, {d[4], d[5]}, {d[6], d[7]}};
          return placard_discovery::solvePlanarPose(corners, matrixFromArray(K), opt);
        },
        py::arg("corners_px"), py::arg("K"), py::arg("options") = nullptr,
        "Placard pose from its 4 image corners [px] (top-left, top-right, bottom-right, "
        "bottom-left as seen from the front) and the camera matrix K: normalized DLT "
        "homography, Zhang's decomposition, optional Gauss-Newton refinement.");

  m.def("solve_planar_pose_points",
        [](const PointArray& model_m, const PointArray& image_px, const PointArray& K,
           const PlanarPoseOptions* options) {
          const auto model = pointsFromArray(model_m, "model_m");
          const auto image = pointsFromArray(image_px, "image_px");
          const PlanarPoseOptions opt = options ? *options : PlanarPoseOptions{};
          return placard_discovery::solvePlanarPosePoints(model, image, matrixFromArray(K), opt);
        },
        py::arg("model_m"), py::arg("image_px"), py::arg("K"), py::arg("options") = nullptr,
        "Pose from N >= 4 planar model points (placard frame, z = 0) [m] and their pixels.");

  m.def("homography_dlt",
        [](const PointArray& src, const PointArray& dst) -> py::object {
          Eigen::Matrix3d H;
          if (!placard_discovery::homographyDLT(pointsFromArray(src, "src"), pointsFromArray(dst, "dst"), H))
            return py::none();
          return py::cast(H);
        },
        py::arg("src"), py::arg("dst"),
        "Normalized DLT homography with dst ~ H src (None when degenerate).");

  m.def("placard_model_corners",
        [](double width_m, double height_m) {
          const auto c = placard_discovery::placardModelCorners(width_m, height_m);
          py::array_t<double> out({4, 2});
          auto r = out.mutable_unchecked<2>();
          for (int i = 0; i < 4; ++i) {
            r(i, 0) = c[i].x();
            r(i, 1) = c[i].y();
          }
          return out;
        },
        py::arg("width_m") = 0.151, py::arg("height_m") = 0.051,
        "Model corners (4, 2) [m]: top-left, top-right, bottom-right, bottom-left, placard frame.");
}
