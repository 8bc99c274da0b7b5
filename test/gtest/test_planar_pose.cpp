#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "placard_discovery/planar_pose.hpp"

using namespace placard_discovery;

namespace {

Eigen::Matrix3d kinectK() {
  Eigen::Matrix3d K;
  K << 575.8, 0, 319.5, 0, 575.8, 239.5, 0, 0, 1;
  return K;
}

// A camera looking at the placard from `distance_m` along a direction `yaw_deg` off its
// normal (about the placard's y axis), with the placard `offset` [m] off the optical axis.
void viewPose(double distance_m, double yaw_deg, const Eigen::Vector3d& offset, Eigen::Matrix3d& R,
              Eigen::Vector3d& t) {
  // Facing the camera: placard x = camera x, placard y = -camera y, placard z = -camera z.
  Eigen::Matrix3d R_facing;
  R_facing << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  R = R_facing * Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  t = Eigen::Vector3d(0, 0, distance_m) + offset;
}

double rotationErrorDeg(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  // ||A - B||_F = 2 sqrt(2) sin(angle / 2): accurate for small angles, unlike acos.
  const double s = std::min(1.0, (A - B).norm() / (2.0 * std::sqrt(2.0)));
  return 2.0 * std::asin(s) * 180.0 / M_PI;
}

bool allFinite(const PlanarPose& p) {
  return p.R_camera_placard.allFinite() && p.t_camera_placard.allFinite() && p.H.allFinite() &&
         std::isfinite(p.reprojection_error_px);
}

}  // namespace

TEST(PlanarPose, ExactCornersGiveExactPose) {
  const auto K = kinectK();
  const auto model = placardModelCorners(0.151, 0.051);
  for (double dist : {0.6, 1.2, 2.5}) {
    for (double yaw : {-50.0, -20.0, 0.0, 35.0, 50.0}) {
      Eigen::Matrix3d R;
      Eigen::Vector3d t;
      viewPose(dist, yaw, Eigen::Vector3d(0.05, -0.1, 0.0), R, t);
      const auto corners = projectPlanar(model, R, t, K);
      for (bool refine : {false, true}) {
        PlanarPoseOptions opt;
        opt.refine = refine;
        const PlanarPose pose = solvePlanarPose(corners, K, opt);
        ASSERT_TRUE(pose.valid()) << toString(pose.status) << " dist " << dist << " yaw " << yaw;
        EXPECT_LT((pose.t_camera_placard - t).norm(), 1e-8);
        EXPECT_LT(rotationErrorDeg(pose.R_camera_placard, R), 1e-6);
        EXPECT_LT(pose.reprojection_error_px, 1e-6);
        EXPECT_NEAR(pose.R_camera_placard.determinant(), 1.0, 1e-12);
      }
    }
  }
}

TEST(PlanarPose, HomographyMapsModelToImage) {
  const auto K = kinectK();
  const auto model = placardModelCorners(0.151, 0.051);
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  viewPose(1.5, 30, Eigen::Vector3d(-0.2, 0.1, 0), R, t);
  const auto corners = projectPlanar(model, R, t, K);
  Eigen::Matrix3d H;
  ASSERT_TRUE(homographyDLT(model, corners, H));
  EXPECT_NEAR(H(2, 2), 1.0, 1e-12);
  for (size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d q = H * Eigen::Vector3d(model[i].x(), model[i].y(), 1.0);
    EXPECT_NEAR(q.x() / q.z(), corners[i].x(), 1e-9);
    EXPECT_NEAR(q.y() / q.z(), corners[i].y(), 1e-9);
  }
}

// The 4-corner solver's closed-form rectangle homography (no DLT) agrees with the
// normalized DLT on noisy, non-exact quads, and the pointer overload with the vector one.
TEST(PlanarPose, ClosedFormHomographyMatchesDLT) {
  const auto K = kinectK();
  const auto model = placardModelCorners(0.151, 0.051);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);  // [px]
  std::uniform_real_distribution<double> u_dist(0.6, 2.5), u_yaw(-50, 50);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    viewPose(u_dist(rng), u_yaw(rng), Eigen::Vector3d(0.1, 0.05, 0), R, t);
    auto corners = projectPlanar(model, R, t, K);
    for (auto& c : corners) c += Eigen::Vector2d(noise(rng), noise(rng));
    Eigen::Matrix3d H_dlt;
    ASSERT_TRUE(homographyDLT(model, corners, H_dlt));
    const PlanarPose pose = solvePlanarPose(corners, K);
    ASSERT_NE(pose.status, PlanarPoseStatus::kDegenerate);
    EXPECT_LT((pose.H - H_dlt).norm(), 1e-9 * H_dlt.norm());
    const PlanarPose same = solvePlanarPose(corners.data(), K);
    EXPECT_EQ(same.status, pose.status);
    EXPECT_EQ((same.t_camera_placard - pose.t_camera_placard).norm(), 0.0);
  }
}

TEST(PlanarPose, NoisyCornersGiveBoundedError) {
  const auto K = kinectK();
  const auto model = placardModelCorners(0.151, 0.051);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);  // [px]
  std::uniform_real_distribution<double> u_dist(0.6, 2.5), u_yaw(-50, 50);
  std::vector<double> pos_err, rot_err;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    const double dist = u_dist(rng);
    viewPose(dist, u_yaw(rng), Eigen::Vector3d(0, 0, 0), R, t);
    auto corners = projectPlanar(model, R, t, K);
    for (auto& c : corners) c += Eigen::Vector2d(noise(rng), noise(rng));
    const PlanarPose pose = solvePlanarPose(corners, K);
    ASSERT_TRUE(allFinite(pose));
    ASSERT_TRUE(pose.valid()) << toString(pose.status) << " ratio " << pose.scale_ratio << " rms "
                              << pose.reprojection_error_px << " dist " << dist;
    // Depth error grows with distance^2 / (f * size): bound it relative to distance.
    pos_err.push_back((pose.t_camera_placard - t).norm() / dist);
    rot_err.push_back(rotationErrorDeg(pose.R_camera_placard, R));
    EXPECT_LT(pose.reprojection_error_px, 2.0);
  }
  std::sort(pos_err.begin(), pos_err.end());
  std::sort(rot_err.begin(), rot_err.end());
  EXPECT_LT(pos_err[150], 0.02);   // median relative position error
  // 0.5 px on a 12 px tall placard at 2.5 m leaves the tilt poorly fixed: a loose bound.
  EXPECT_LT(rot_err[150], 8.0);    // median rotation error [deg]
}

TEST(PlanarPose, RefinementDoesNotIncreaseReprojectionError) {
  const auto K = kinectK();
  const auto model = placardModelCorners(0.151, 0.051);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    viewPose(1.0 + 0.02 * trial, -40 + 1.6 * trial, Eigen::Vector3d(0.1, 0, 0), R, t);
    auto corners = projectPlanar(model, R, t, K);
    for (auto& c : corners) c += Eigen::Vector2d(noise(rng), noise(rng));
    PlanarPoseOptions raw;
    raw.refine = false;
    const PlanarPose a = solvePlanarPose(corners, K, raw);
    const PlanarPose b = solvePlanarPose(corners, K);
    EXPECT_LE(b.reprojection_error_px, a.reprojection_error_px + 1e-12);
  }
}

TEST(PlanarPose, DegenerateInputIsInvalidNotNaN) {
  const auto K = kinectK();
  using V = Eigen::Vector2d;
  // Three corners on one line.
  PlanarPose p = solvePlanarPose({V(100, 100), V(200, 100), V(300, 100), V(100, 150)}, K);
  EXPECT_EQ(p.status, PlanarPoseStatus::kDegenerate);
  EXPECT_TRUE(allFinite(p));
  // All four on one line.
  p = solvePlanarPose({V(100, 100), V(200, 100), V(300, 100), V(400, 100)}, K);
  EXPECT_FALSE(p.valid());
  EXPECT_TRUE(allFinite(p));
  // Coincident corners.
  p = solvePlanarPose({V(100, 100), V(100, 100), V(100, 100), V(100, 100)}, K);
  EXPECT_FALSE(p.valid());
  EXPECT_TRUE(allFinite(p));
  // Self-intersecting (bow tie).
  p = solvePlanarPose({V(100, 100), V(300, 150), V(300, 100), V(100, 150)}, K);
  EXPECT_EQ(p.status, PlanarPoseStatus::kDegenerate);
  // NaN, wrong count, bad K.
  p = solvePlanarPose({V(100, 100), V(std::nan(""), 100), V(300, 150), V(100, 150)}, K);
  EXPECT_EQ(p.status, PlanarPoseStatus::kBadInput);
  EXPECT_TRUE(allFinite(p));
  p = solvePlanarPose({V(100, 100), V(300, 100), V(300, 150)}, K);
  EXPECT_EQ(p.status, PlanarPoseStatus::kBadInput);
  Eigen::Matrix3d badK = K;
  badK(0, 0) = 0;
  p = solvePlanarPose({V(100, 100), V(300, 100), V(300, 150), V(100, 150)}, badK);
  EXPECT_EQ(p.status, PlanarPoseStatus::kBadInput);
}

TEST(PlanarPose, BackFacingOrImplausibleIsInvalid) {
  const auto K = kinectK();
  const auto model = placardModelCorners(0.151, 0.051);
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  viewPose(1.0, 10, Eigen::Vector3d::Zero(), R, t);
  auto corners = projectPlanar(model, R, t, K);
  // Mirrored order: the camera would see the placard's back.
  const PlanarPose mirrored = solvePlanarPose({corners[1], corners[0], corners[3], corners[2]}, K);
  EXPECT_EQ(mirrored.status, PlanarPoseStatus::kBehindCamera);
  EXPECT_TRUE(allFinite(mirrored));
  // A 30 x 30 px square cannot be a 151 x 51 mm placard seen from the front...
  using V = Eigen::Vector2d;
  const PlanarPose square = solvePlanarPose({V(300, 200), V(330, 200), V(330, 230), V(300, 230)}, K);
  EXPECT_FALSE(square.valid());
  EXPECT_TRUE(allFinite(square));
  // ...and a 4 px wide placard would be 20 m away.
  const PlanarPose tiny = solvePlanarPose({V(300, 200), V(304, 200), V(304, 201.35), V(300, 201.35)}, K);
  EXPECT_EQ(tiny.status, PlanarPoseStatus::kImplausible);
}
