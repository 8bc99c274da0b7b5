// Planar pose from a homography: closed-form rectangle homography (4 corners) or normalized DLT
// (N points), Zhang's decomposition, Gauss-Newton refinement.
// GCC 12 reports false -Wmaybe-uninitialized inside Eigen 3.4's fixed-size eigen solver.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "placard_discovery/planar_pose.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace placard_discovery {

namespace {

using Vec2 = Eigen::Vector2d;
using Mat3 = Eigen::Matrix3d;

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Hartley normalization: centroid to the origin, mean distance sqrt(2). False when the
// points all coincide (no scale).
bool normalization(const std::vector<Vec2>& pts, Mat3& T) {
  Vec2 c = Vec2::Zero();
  for (const auto& p : pts) c += p;
  c /= double(pts.size());
  double mean_dist = 0.0;
  for (const auto& p : pts) mean_dist += (p - c).norm();
  mean_dist /= double(pts.size());
  if (!(mean_dist > 1e-12) || !std::isfinite(mean_dist)) return false;
  const double s = std::sqrt(2.0) / mean_dist;
  T << s, 0, -s * c.x(), 0, s, -s * c.y(), 0, 0, 1;
  return true;
}

// Sine of the angle at each corner of a quad, signed (positive: counter-clockwise in a
// y-up frame). Returns false when the quad has a (near) straight or reflex corner, i.e. it
// is collinear or not convex.
bool convexQuad(const Vec2* q, double min_abs_sine) {
  int sign = 0;
  for (int i = 0; i < 4; ++i) {
    const Vec2 a = q[(i + 1) % 4] - q[i];
    const Vec2 b = q[(i + 2) % 4] - q[(i + 1) % 4];
    const double la = a.norm(), lb = b.norm();
    if (!(la > 1e-9 && lb > 1e-9)) return false;
    const double s = (a.x() * b.y() - a.y() * b.x()) / (la * lb);
    if (std::abs(s) < min_abs_sine) return false;
    const int si = s > 0 ? 1 : -1;
    if (sign != 0 && si != sign) return false;
    sign = si;
  }
  return true;
}

Vec2 project(const Mat3& K, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = K * p;
  return Vec2(q.x() / q.z(), q.y() / q.z());
}

// Sum of squared reprojection errors [px^2] of n planar points; infinity when a point is
// not in front of the camera.
double reprojectionCost(const Vec2* model, const Vec2* image, int n, const Mat3& R,
                        const Eigen::Vector3d& t, const Mat3& K) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = R.col(0) * model[i].x() + R.col(1) * model[i].y() + t;
    if (!(p.z() > 0)) return std::numeric_limits<double>::infinity();
    sum += (project(K, p) - image[i]).squaredNorm();
  }
  return sum;
}

double rmsError(const Vec2* model, const Vec2* image, int n, const Mat3& R, const Eigen::Vector3d& t,
                const Mat3& K) {
  return std::sqrt(reprojectionCost(model, image, n, R, t, K) / double(n));
}

// Solves A x = b for a symmetric positive definite 6 x 6 A by an unrolled Cholesky
// factorization (Eigen's generic LLT costs ~5x more at this size). False when A is not
// positive definite.
bool solveCholesky6(const Eigen::Matrix<double, 6, 6>& A, const Eigen::Matrix<double, 6, 1>& b,
                    Eigen::Matrix<double, 6, 1>& x) {
  double L[6][6] = {};
  for (int j = 0; j < 6; ++j) {
    double d = A(j, j);
    for (int k = 0; k < j; ++k) d -= L[j][k] * L[j][k];
    if (!(d > 1e-300)) return false;
    L[j][j] = std::sqrt(d);
    const double inv = 1.0 / L[j][j];
    for (int i = j + 1; i < 6; ++i) {
      double v = A(i, j);
      for (int k = 0; k < j; ++k) v -= L[i][k] * L[j][k];
      L[i][j] = v * inv;
    }
  }
  double y[6];
  for (int i = 0; i < 6; ++i) {
    double v = b(i);
    for (int k = 0; k < i; ++k) v -= L[i][k] * y[k];
    y[i] = v / L[i][i];
  }
  for (int i = 5; i >= 0; --i) {
    double v = y[i];
    for (int k = i + 1; k < 6; ++k) v -= L[k][i] * x(k);
    x(i) = v / L[i][i];
  }
  return x.allFinite();
}

// Residuals (2n) and the normal equations J^T J, J^T r of the reprojection error at a
// pose, for a left rotation increment and a translation increment. Returns the cost
// (sum of squared pixel errors), infinity when a point is not in front of the camera.
// Each point gives two Jacobian rows [X_r x a, a] with a a row of d(pixel)/d(p_camera)
// (d p / d omega = -[X_r]_x, so a (-[X_r]_x) = X_r x a); only the upper triangle of J^T J
// is accumulated (symmetric), 2 x 21 products per point.
double linearize(const Vec2* model, const Vec2* image, int n, const Mat3& K, const Mat3& R,
                 const Eigen::Vector3d& t, Eigen::Matrix<double, 6, 6>& JtJ,
                 Eigen::Matrix<double, 6, 1>& Jtr) {
  const double fx = K(0, 0), s = K(0, 1), fy = K(1, 1), cx = K(0, 2), cy = K(1, 2);
  double A[21] = {}, g[6] = {};
  double cost = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d Xr = R.col(0) * model[i].x() + R.col(1) * model[i].y();
    const Eigen::Vector3d p = Xr + t;
    if (!(p.z() > 0)) return std::numeric_limits<double>::infinity();
    const double iz = 1.0 / p.z();
    const double u = fx * p.x() + s * p.y(), v = fy * p.y();
    const double eu = u * iz + cx - image[i].x(), ev = v * iz + cy - image[i].y();
    cost += eu * eu + ev * ev;
    // d(pixel)/d(p_camera) rows for K = [fx s cx; 0 fy cy; 0 0 1]
    const Eigen::Vector3d a(fx * iz, s * iz, -u * iz * iz), b(0.0, fy * iz, -v * iz * iz);
    const Eigen::Vector3d wa = Xr.cross(a), wb = Xr.cross(b);
    const double ja[6] = {wa.x(), wa.y(), wa.z(), a.x(), a.y(), a.z()};
    const double jb[6] = {wb.x(), wb.y(), wb.z(), b.x(), b.y(), b.z()};
    for (int r = 0, k = 0; r < 6; ++r) {
      g[r] += ja[r] * eu + jb[r] * ev;
      for (int c = r; c < 6; ++c, ++k) A[k] += ja[r] * ja[c] + jb[r] * jb[c];
    }
  }
  for (int r = 0, k = 0; r < 6; ++r) {
    Jtr(r) = g[r];
    for (int c = r; c < 6; ++c, ++k) JtJ(r, c) = JtJ(c, r) = A[k];
  }
  return cost;
}

// Gauss-Newton on the 6-DoF pose (left rotation increment, translation), with Levenberg
// damping only when a full step fails to lower the cost. A candidate pose is linearized
// (its normal equations give the next step) only while the quadratic model predicts a
// gain of more than 1e-3 of the cost; a last, smaller step is checked by its cost alone
// and the iteration stops: the RMS then moves by < 0.05 %. Returns the iterations run;
// cost = the final sum of squared errors [px^2].
int refinePose(const Vec2* model, const Vec2* image, int n, const Mat3& K, int max_iterations,
               Mat3& R, Eigen::Vector3d& t, double& cost) {
  Eigen::Matrix<double, 6, 6> JtJ, JtJ_new;
  Eigen::Matrix<double, 6, 1> Jtr, Jtr_new;
  cost = linearize(model, image, n, K, R, t, JtJ, Jtr);
  if (!std::isfinite(cost)) return 0;
  double lambda = 0.0;
  int it = 0;
  while (it < max_iterations) {
    Eigen::Matrix<double, 6, 6> A = JtJ;
    A.diagonal() *= (1.0 + lambda);
    Eigen::Matrix<double, 6, 1> delta;
    if (!solveCholesky6(A, -Jtr, delta)) break;
    ++it;
    const Eigen::Vector3d w = delta.head<3>();
    const double angle = w.norm();
    const Mat3 R_new =
        (angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Mat3::Identity()) * R;
    const Eigen::Vector3d t_new = t + delta.tail<3>();
    const double step = delta.lpNorm<Eigen::Infinity>();
    // gain the linearized model predicts: -(2 Jtr.delta + delta' JtJ delta)
    const double predicted = -(2.0 * Jtr.dot(delta) + delta.dot(JtJ * delta));
    const bool last = predicted <= 1e-3 * cost + 1e-10 || step < 1e-8 || it == max_iterations;
    const double cost_new = last ? reprojectionCost(model, image, n, R_new, t_new, K)
                                 : linearize(model, image, n, K, R_new, t_new, JtJ_new, Jtr_new);
    if (cost_new < cost) {
      const double gain = cost - cost_new;
      R = R_new;
      t = t_new;
      cost = cost_new;
      if (last || gain <= 1e-3 * cost + 1e-10) break;  // converged
      JtJ = JtJ_new;
      Jtr = Jtr_new;
      lambda *= 0.1;
    } else {
      if (last && lambda == 0.0 && predicted <= 1e-3 * cost + 1e-10) break;  // at the minimum
      if (step < 1e-8) break;
      lambda = lambda == 0.0 ? 1e-4 : lambda * 10.0;
    }
  }
  return it;
}

// Nearest rotation to Q in the Frobenius norm, U V^T of the SVD Q = U S V^T (Zhang 2000,
// App. C). The SVD comes from the symmetric eigenproblem of Q^T Q = V S^2 V^T (Jacobi
// sweeps on a 3 x 3, a few hundred ns), so U V^T = Q V S^-1 V^T; a reflection (det < 0)
// flips the axis of the smallest singular value.
Mat3 nearestRotation(const Mat3& Q) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(Q.transpose() * Q);
  const Eigen::Vector3d s2 = eig.eigenvalues();  // ascending
  const Mat3& V = eig.eigenvectors();
  if (!(s2(0) > 1e-12 * s2(2)) || !V.allFinite()) {
    Eigen::JacobiSVD<Mat3> svd(Q, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Mat3 D = Mat3::Identity();
    D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    return svd.matrixU() * D * svd.matrixV().transpose();
  }
  const Eigen::Vector3d inv_s = s2.cwiseSqrt().cwiseInverse();
  Mat3 U = Q * V * inv_s.asDiagonal();  // columns: left singular vectors
  Eigen::Vector3d d(1.0, 1.0, 1.0);
  if ((U * V.transpose()).determinant() < 0) d(0) = -1.0;  // smallest singular value first
  return U * d.asDiagonal() * V.transpose();
}

// Denormalizes H = Td^-1 Hn Ts, scales it to H(2,2) = 1 and rejects a rank-deficient one
// (three or more points collinear on one side only).
bool finishHomography(const Mat3& Hn, const Mat3& Ts, const Mat3& Td, Mat3& H) {
  // Td^-1 in closed form: Td = [s 0 a; 0 s b; 0 0 1].
  Mat3 Td_inv;
  Td_inv << 1.0 / Td(0, 0), 0, -Td(0, 2) / Td(0, 0), 0, 1.0 / Td(1, 1), -Td(1, 2) / Td(1, 1), 0, 0, 1;
  Mat3 Hd = Td_inv * Hn * Ts;
  const double scale = std::abs(Hd(2, 2)) > 1e-12 * Hd.norm() ? Hd(2, 2) : Hd.norm();
  Hd /= scale;
  if (!Hd.allFinite()) return false;
  if (!(std::abs(Hd.determinant()) > 1e-12 * std::pow(Hd.norm(), 3))) return false;
  H = Hd;
  return true;
}

}  // namespace

const char* toString(PlanarPoseStatus status) {
  switch (status) {
    case PlanarPoseStatus::kValid: return "valid";
    case PlanarPoseStatus::kBadInput: return "bad_input";
    case PlanarPoseStatus::kDegenerate: return "degenerate";
    case PlanarPoseStatus::kBehindCamera: return "behind_camera";
    case PlanarPoseStatus::kImplausible: return "implausible";
  }
  return "unknown";
}

std::vector<Vec2> placardModelCorners(double width_m, double height_m) {
  const double w = 0.5 * width_m, h = 0.5 * height_m;
  return {Vec2(-w, h), Vec2(w, h), Vec2(w, -h), Vec2(-w, -h)};
}

bool homographyDLT(const std::vector<Vec2>& src, const std::vector<Vec2>& dst, Mat3& H) {
  const size_t n = src.size();
  if (n < 4 || dst.size() != n) return false;
  for (size_t i = 0; i < n; ++i)
    if (!finite(src[i]) || !finite(dst[i])) return false;
  Mat3 Ts, Td;
  if (!normalization(src, Ts) || !normalization(dst, Td)) return false;
  if (n == 4) {
    // Minimal case: the 8 x 9 system has a one-dimensional null space; with both point
    // sets normalized, the model centroid maps near the image centroid, so h9 is far from
    // 0 and fixing it to 1 leaves a well-conditioned 8 x 8 system.
    Eigen::Matrix<double, 8, 8> A;
    Eigen::Matrix<double, 8, 1> b;
    for (int i = 0; i < 4; ++i) {
      const double x = Ts(0, 0) * src[i].x() + Ts(0, 2), y = Ts(1, 1) * src[i].y() + Ts(1, 2);
      const double u = Td(0, 0) * dst[i].x() + Td(0, 2), v = Td(1, 1) * dst[i].y() + Td(1, 2);
      A.row(2 * i) << x, y, 1, 0, 0, 0, -u * x, -u * y;
      A.row(2 * i + 1) << 0, 0, 0, x, y, 1, -v * x, -v * y;
      b(2 * i) = u;
      b(2 * i + 1) = v;
    }
    // Normalized coordinates are O(1), so a (near) zero determinant means degenerate input.
    Eigen::PartialPivLU<Eigen::Matrix<double, 8, 8>> lu(A);
    if (!(std::abs(lu.determinant()) > 1e-12)) return false;
    const Eigen::Matrix<double, 8, 1> h = lu.solve(b);
    Mat3 Hn;
    Hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0;
    return finishHomography(Hn, Ts, Td, H);
  }
  // A^T A of the 2n x 9 DLT system, accumulated row by row; its eigenvector of the
  // smallest eigenvalue is the normalized homography.
  Eigen::Matrix<double, 9, 9> AtA = Eigen::Matrix<double, 9, 9>::Zero();
  for (size_t i = 0; i < n; ++i) {
    const double x = Ts(0, 0) * src[i].x() + Ts(0, 2), y = Ts(1, 1) * src[i].y() + Ts(1, 2);
    const double u = Td(0, 0) * dst[i].x() + Td(0, 2), v = Td(1, 1) * dst[i].y() + Td(1, 2);
    Eigen::Matrix<double, 9, 1> r1, r2;
    r1 << 0, 0, 0, -x, -y, -1, v * x, v * y, v;
    r2 << x, y, 1, 0, 0, 0, -u * x, -u * y, -u;
    AtA.noalias() += r1 * r1.transpose() + r2 * r2.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eig(AtA);
  if (eig.info() != Eigen::Success) return false;
  const auto& ev = eig.eigenvalues();
  // A second (near) null direction means the correspondences do not fix H.
  if (!(ev(1) > 1e-14 * ev(8))) return false;
  const Eigen::Matrix<double, 9, 1> h = eig.eigenvectors().col(0);
  Mat3 Hn;
  Hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  return finishHomography(Hn, Ts, Td, H);
}

std::vector<Vec2> projectPlanar(const std::vector<Vec2>& model_m, const Mat3& R_camera_placard,
                                const Eigen::Vector3d& t_camera_placard, const Mat3& K) {
  std::vector<Vec2> out;
  out.reserve(model_m.size());
  for (const auto& X : model_m)
    out.push_back(project(K, R_camera_placard.col(0) * X.x() + R_camera_placard.col(1) * X.y() +
                                 t_camera_placard));
  return out;
}

namespace {

bool badCameraOrOptions(const Mat3& K, const PlanarPoseOptions& options) {
  return !K.allFinite() || !(K(0, 0) > 0 && K(1, 1) > 0) || K(1, 0) != 0 || K(2, 0) != 0 ||
         K(2, 1) != 0 || K(2, 2) != 1 || !(options.width_m > 0 && options.height_m > 0);
}

// Homography of the width x height rectangle centred at the origin (the placard model,
// corners TL, TR, BR, BL = (-w/2, h/2), (w/2, h/2), (w/2, -h/2), (-w/2, -h/2)) to a convex
// image quad q, in closed form: the projective map of the unit square to q (Heckbert,
// "Fundamentals of Texture Mapping and Image Warping", 1989, Sec. 2.2.3) after the affine
// map of the rectangle to the unit square. Exact for 4 points, like the DLT, without its
// 8 x 8 solve. False when the result is not finite or rank deficient.
bool rectangleHomography(const Vec2* q, double width_m, double height_m, Mat3& H) {
  const double x0 = q[0].x(), y0 = q[0].y(), x1 = q[1].x(), y1 = q[1].y();
  const double x2 = q[2].x(), y2 = q[2].y(), x3 = q[3].x(), y3 = q[3].y();
  const double sx = x0 - x1 + x2 - x3, sy = y0 - y1 + y2 - y3;
  const double dx1 = x1 - x2, dx2 = x3 - x2, dy1 = y1 - y2, dy2 = y3 - y2;
  const double den = dx1 * dy2 - dx2 * dy1;
  if (!(std::abs(den) > 0)) return false;
  const double g = (sx * dy2 - dx2 * sy) / den, h = (dx1 * sy - sx * dy1) / den;
  Mat3 S;  // unit square (u, v) -> q: (0,0) -> q0, (1,0) -> q1, (1,1) -> q2, (0,1) -> q3
  S << x1 - x0 + g * x1, x3 - x0 + h * x3, x0,
       y1 - y0 + g * y1, y3 - y0 + h * y3, y0,
       g, h, 1.0;
  Mat3 A;  // rectangle (X, Y) -> unit square: u = X / w + 1/2, v = 1/2 - Y / h
  A << 1.0 / width_m, 0, 0.5, 0, -1.0 / height_m, 0.5, 0, 0, 1;
  Mat3 Hd = S * A;
  if (!(std::abs(Hd(2, 2)) > 1e-12 * Hd.norm())) return false;
  Hd /= Hd(2, 2);
  if (!Hd.allFinite()) return false;
  if (!(std::abs(Hd.determinant()) > 1e-12 * std::pow(Hd.norm(), 3))) return false;
  H = Hd;
  return true;
}

PlanarPose poseFromHomography(const Vec2* model_m, const Vec2* image_px, int n, const Mat3& H,
                              const Mat3& K, const PlanarPoseOptions& options);

}  // namespace

PlanarPose solvePlanarPose(const std::vector<Vec2>& corners_px, const Mat3& K,
                           const PlanarPoseOptions& options) {
  PlanarPose pose;
  if (corners_px.size() != 4) return pose;  // kBadInput
  return solvePlanarPose(corners_px.data(), K, options);
}

PlanarPose solvePlanarPose(const Vec2* corners_px, const Mat3& K, const PlanarPoseOptions& options) {
  PlanarPose pose;
  for (int i = 0; i < 4; ++i)
    if (!finite(corners_px[i])) return pose;  // kBadInput
  if (badCameraOrOptions(K, options)) return pose;
  if (!convexQuad(corners_px, 5e-3)) {
    pose.status = PlanarPoseStatus::kDegenerate;
    return pose;
  }
  Mat3 H;
  if (!rectangleHomography(corners_px, options.width_m, options.height_m, H)) {
    pose.status = PlanarPoseStatus::kDegenerate;
    return pose;
  }
  const double w = 0.5 * options.width_m, h = 0.5 * options.height_m;
  const Vec2 model[4] = {Vec2(-w, h), Vec2(w, h), Vec2(w, -h), Vec2(-w, -h)};
  return poseFromHomography(model, corners_px, 4, H, K, options);
}

PlanarPose solvePlanarPosePoints(const std::vector<Vec2>& model_m, const std::vector<Vec2>& image_px,
                                 const Mat3& K, const PlanarPoseOptions& options) {
  PlanarPose pose;
  if (model_m.size() < 4 || image_px.size() != model_m.size() || badCameraOrOptions(K, options))
    return pose;  // kBadInput
  Mat3 H;
  if (!homographyDLT(model_m, image_px, H)) {
    pose.status = PlanarPoseStatus::kDegenerate;
    return pose;
  }
  return poseFromHomography(model_m.data(), image_px.data(), int(model_m.size()), H, K, options);
}

namespace {

// Zhang's decomposition of H, the optional refinement (both branches) and the validity
// checks, for n model points [m] and their pixels.
PlanarPose poseFromHomography(const Vec2* model_m, const Vec2* image_px, int n, const Mat3& H,
                              const Mat3& K, const PlanarPoseOptions& options) {
  PlanarPose pose;
  pose.H = H;

  // Zhang: K^-1 H = lambda [r1 r2 t]
  const Mat3 M = K.triangularView<Eigen::Upper>().solve(H);
  const double n1 = M.col(0).norm(), n2 = M.col(1).norm();
  if (!(n1 > 0 && n2 > 0)) {
    pose.status = PlanarPoseStatus::kDegenerate;
    return pose;
  }
  pose.scale_ratio = n1 / n2;
  double lambda = 2.0 / (n1 + n2);
  if (M(2, 2) < 0) lambda = -lambda;  // the placard centre must have positive depth
  Mat3 Q;
  Q.col(0) = lambda * M.col(0);
  Q.col(1) = lambda * M.col(1);
  Q.col(2) = Q.col(0).cross(Q.col(1));
  Eigen::Vector3d t = lambda * M.col(2);
  // Nearest rotation in the Frobenius norm (Zhang, App. C): R = U V^T of Q = U S V^T.
  Mat3 R = nearestRotation(Q);
  if (!R.allFinite() || !t.allFinite()) {
    pose.status = PlanarPoseStatus::kDegenerate;
    return pose;
  }

  double rms = rmsError(model_m, image_px, n, R, t, K);
  if (options.refine && std::isfinite(rms)) {
    double cost = 0.0;
    pose.iterations = refinePose(model_m, image_px, n, K, options.max_iterations, R, t, cost);
    rms = std::sqrt(cost / double(n));
    // A small or distant plane has two poses that fit its corners about equally well
    // (the normal mirrored about the line of sight); Gauss-Newton can stop in the other
    // one's basin. Refine from the mirrored normal too and keep the better fit.
    const Eigen::Vector3d v = t.normalized();
    const Eigen::Vector3d normal = R.col(2);
    const Eigen::Vector3d normal_alt = 2.0 * normal.dot(v) * v - normal;
    if ((normal_alt - normal).norm() > 1e-6) {
      Mat3 R_alt = Eigen::Quaterniond::FromTwoVectors(normal, normal_alt).toRotationMatrix() * R;
      Eigen::Vector3d t_alt = t;
      double cost_alt = reprojectionCost(model_m, image_px, n, R_alt, t_alt, K);
      if (std::isfinite(cost_alt)) {
        // Most often the mirrored start falls back into the same basin: give it a few
        // iterations, and run it to convergence only when it is already the better fit.
        constexpr int kProbeIterations = 1;
        int it_alt = refinePose(model_m, image_px, n, K, std::min(kProbeIterations, options.max_iterations),
                                R_alt, t_alt, cost_alt);
        double rms_alt = std::sqrt(cost_alt / double(n));
        if (rms_alt < rms && it_alt == kProbeIterations) {
          it_alt += refinePose(model_m, image_px, n, K, options.max_iterations - kProbeIterations, R_alt,
                               t_alt, cost_alt);
          rms_alt = std::sqrt(cost_alt / double(n));
        }
        pose.iterations += it_alt;
        if (rms_alt < rms) {
          R = R_alt;
          t = t_alt;
          rms = rms_alt;
        }
      }
    }
  }
  pose.R_camera_placard = R;
  pose.t_camera_placard = t;
  pose.reprojection_error_px = std::isfinite(rms) ? rms : -1.0;

  // Every point in front of the camera, and the placard's front (+z) facing it.
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = R.col(0) * model_m[i].x() + R.col(1) * model_m[i].y() + t;
    if (!(p.z() > 0)) {
      pose.status = PlanarPoseStatus::kBehindCamera;
      return pose;
    }
  }
  if (!(R.col(2).dot(t) < 0)) {
    pose.status = PlanarPoseStatus::kBehindCamera;
    return pose;
  }
  const double dist = t.norm();
  pose.view_angle_deg = std::acos(std::clamp(-R.col(2).dot(t) / dist, -1.0, 1.0)) * 180.0 / M_PI;
  if (!(dist >= options.min_distance_m && dist <= options.max_distance_m) ||
      !(pose.view_angle_deg <= options.max_view_angle_deg) ||
      !(pose.reprojection_error_px >= 0 &&
        pose.reprojection_error_px <= options.max_reprojection_error_px)) {
    pose.status = PlanarPoseStatus::kImplausible;
    return pose;
  }
  pose.status = PlanarPoseStatus::kValid;
  return pose;
}

}  // namespace

}  // namespace placard_discovery
