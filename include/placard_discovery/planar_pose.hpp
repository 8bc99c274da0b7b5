// Planar pose of a placard from its four image corners (paper: "Homography Computation").
//
// A homography maps the placard model plane (metres, z = 0) to the image (pixels): for the
// four corners of the rectangle in closed form (Heckbert's square-to-quad map), for N points
// by the DLT with Hartley normalization; Zhang's decomposition K^-1 H = lambda [r1 r2 t] gives the pose,
// R is orthonormalized by SVD and the sign of lambda puts the placard in front of the camera.
// An optional Gauss-Newton refinement minimizes the reprojection error of the corners.
//
// References: Hartley & Zisserman, Multiple View Geometry, 2nd ed., Alg. 4.2 (normalized DLT);
// Z. Zhang, "A flexible new technique for camera calibration", PAMI 2000, Sec. 3.1 / App. C.
//
// Placard frame (the one of placard_discovery/Placard.msg): origin at the centre, x along
// the width (to the right as seen from the front), y up along the height, z along the
// normal out of the wall, towards the viewer. Camera frame: the optical frame (REP 103
// suffix _optical: x right, y down, z forward).
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace placard_discovery {

/// Why a planar pose is invalid (kValid when it is usable).
enum class PlanarPoseStatus {
  kValid = 0,
  kBadInput,       ///< fewer than 4 corners, non-finite values or a bad K
  kDegenerate,     ///< collinear / self-intersecting corners, or a rank-deficient homography
  kBehindCamera,   ///< the placard would lie behind the camera or show its back
  kImplausible,    ///< distance, viewing angle or reprojection error out of the allowed range
};

/// Text of a status ("valid", "bad_input", "degenerate", "behind_camera", "implausible").
const char* toString(PlanarPoseStatus status);

/// Options of solvePlanarPose.
struct PlanarPoseOptions {
  double width_m = 0.151;              ///< placard width [m]
  double height_m = 0.051;             ///< placard height [m]
  bool refine = true;                  ///< Gauss-Newton refinement of the reprojection error
  int max_iterations = 20;             ///< Gauss-Newton iterations at most
  double min_distance_m = 0.1;         ///< nearest plausible placard centre [m]
  double max_distance_m = 10.0;        ///< farthest plausible placard centre [m]
  double max_view_angle_deg = 65.0;    ///< largest plausible angle between normal and line of sight [deg]
  double max_reprojection_error_px = 8.0;  ///< largest plausible RMS corner error [px]
};

/// A planar pose: T_camera_placard plus the homography and the fit quality.
struct PlanarPose {
  PlanarPoseStatus status = PlanarPoseStatus::kBadInput;
  Eigen::Matrix3d R_camera_placard = Eigen::Matrix3d::Identity();  ///< rotation placard -> camera
  Eigen::Vector3d t_camera_placard = Eigen::Vector3d::Zero();      ///< placard centre in camera [m]
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();  ///< model [m] -> image [px] homography, H(2,2) = 1
  double reprojection_error_px = -1.0;  ///< RMS corner reprojection error [px] (-1 when not computed)
  double scale_ratio = 0.0;             ///< ||K^-1 h1|| / ||K^-1 h2|| of Zhang's decomposition (1 when exact)
  double view_angle_deg = 0.0;          ///< angle between the placard normal and the line of sight [deg]
  int iterations = 0;                   ///< Gauss-Newton iterations run

  /// True when the pose is usable.
  bool valid() const { return status == PlanarPoseStatus::kValid; }
};

/// Model corners of a width x height placard [m] in the placard frame, z = 0, in the
/// order top-left, top-right, bottom-right, bottom-left as seen from its front.
std::vector<Eigen::Vector2d> placardModelCorners(double width_m, double height_m);

/// Normalized DLT homography (Hartley & Zisserman Alg. 4.2) with dst ~ H src, scaled to
/// H(2,2) = 1 where possible. Needs >= 4 pairs; returns false (H untouched) when the
/// input is degenerate or non-finite.
bool homographyDLT(const std::vector<Eigen::Vector2d>& src, const std::vector<Eigen::Vector2d>& dst,
                   Eigen::Matrix3d& H);

/// Pose of the placard from its image corners [px] (top-left, top-right, bottom-right,
/// bottom-left as seen from the front; more points may follow when model_points is given
/// through solvePlanarPosePoints) and the camera matrix K. Never throws, never NaN: an
/// unusable input gives a status other than kValid.
PlanarPose solvePlanarPose(const std::vector<Eigen::Vector2d>& corners_px, const Eigen::Matrix3d& K,
                           const PlanarPoseOptions& options = {});

/// The same for exactly 4 corners in a caller's array (no allocation): the homography of
/// the width x height rectangle to the corners in closed form (exact, like the DLT).
PlanarPose solvePlanarPose(const Eigen::Vector2d* corners_px, const Eigen::Matrix3d& K,
                           const PlanarPoseOptions& options = {});

/// General form: any >= 4 model points (placard frame, z = 0) [m] and their image points [px].
PlanarPose solvePlanarPosePoints(const std::vector<Eigen::Vector2d>& model_m,
                                 const std::vector<Eigen::Vector2d>& image_px,
                                 const Eigen::Matrix3d& K, const PlanarPoseOptions& options = {});

/// Projects placard-frame points (z = 0) [m] through a pose and K to pixels.
std::vector<Eigen::Vector2d> projectPlanar(const std::vector<Eigen::Vector2d>& model_m,
                                           const Eigen::Matrix3d& R_camera_placard,
                                           const Eigen::Vector3d& t_camera_placard,
                                           const Eigen::Matrix3d& K);

}  // namespace placard_discovery
