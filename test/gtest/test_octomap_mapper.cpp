#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <octomap/OcTree.h>

#include "placard_discovery/octomap_mapper.hpp"

using namespace placard_discovery;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kW = 640, kH = 480;

// A Kinect-like camera: 640 x 480, 58 deg horizontal field of view.
PinholeIntrinsics kinect() {
  PinholeIntrinsics K;
  K.fx = K.fy = (kW / 2.0) / std::tan(29.0 * kPi / 180.0);
  K.cx = (kW - 1) / 2.0;
  K.cy = (kH - 1) / 2.0;
  return K;
}

// Optical frame (z forward, x right, y down) at (x, y, z) looking along yaw [rad].
Eigen::Isometry3d cameraPose(double x, double y, double z, double yaw) {
  Eigen::Matrix3d R;
  R.col(2) = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0);   // forward
  R.col(0) = Eigen::Vector3d(std::sin(yaw), -std::cos(yaw), 0);  // right
  R.col(1) = Eigen::Vector3d(0, 0, -1);                          // down
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// Depth image of a closed box room [-ax, ax] x [-ay, ay] x [0, height] by ray casting.
std::vector<float> boxRoomDepth(const Eigen::Isometry3d& T, double ax, double ay, double height) {
  const PinholeIntrinsics K = kinect();
  std::vector<float> depth(size_t(kW) * kH);
  const Eigen::Vector3d o = T.translation();
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) {
      const Eigen::Vector3d d = T.linear() * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      double t = std::numeric_limits<double>::infinity();
      auto plane = [&](double pos, double dir, double origin) {
        if (std::abs(dir) < 1e-12) return;
        const double s = (pos - origin) / dir;
        if (s > 0) t = std::min(t, s);
      };
      plane(d.x() > 0 ? ax : -ax, d.x(), o.x());
      plane(d.y() > 0 ? ay : -ay, d.y(), o.y());
      plane(d.z() > 0 ? height : 0.0, d.z(), o.z());
      depth[size_t(v) * kW + u] = float(t);  // depth = t: the ray has unit optical z
    }
  return depth;
}

struct Tally {
  long n = 0, occupied = 0, free = 0, unknown = 0;
};

}  // namespace

TEST(OctoMapper, BoxRoomWallsInteriorOutside) {
  OctoMapper mapper;  // defaults: 0.05 m, 4.5 m, stride 8, hit offset 0.025 m, band [0.10, 1.50] m
  const double ax = 2.01, ay = 1.51;  // walls 1 cm into voxels (hits move <= 2.5 cm deeper)
  for (int i = 0; i < 8; ++i) {
    const Eigen::Isometry3d T = cameraPose(0.2, -0.1, 0.5, i * kPi / 4);
    const auto depth = boxRoomDepth(T, ax, ay, 2.5);
    const Grid2D before = mapper.grid();
    const InsertResult r = mapper.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
    EXPECT_EQ(r.points_hit, (kW / 8) * (kH / 8));  // every sampled pixel sees a wall
    EXPECT_EQ(r.points_dropped, 0);
    const Grid2D full = mapper.projectFull();
    ASSERT_EQ(full.data, mapper.grid().data) << "frame " << i;
    if (!r.resized) {
      const CellBox diff = changedBox(before, mapper.grid());
      EXPECT_EQ(r.changed.merged(diff), r.changed) << "changed box misses a change, frame " << i;
    }
  }
  const Grid2D& g = mapper.grid();
  Tally wall, inside, outside;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      double mx, my;
      g.cellToWorld(x, y, mx, my);
      const double dx = std::abs(mx) - ax, dy = std::abs(my) - ay;
      const double out = std::max(dx, dy);  // signed distance outside the room's box [m]
      Tally* t = nullptr;
      if (std::abs(out) < 0.025) t = &wall;  // the cell the wall plane runs through
      else if (out < -0.15) t = &inside;
      else if (out > 0.10) t = &outside;
      if (!t) continue;
      ++t->n;
      const int8_t c = g.at(x, y);
      (c == kOccupied ? t->occupied : c == kFree ? t->free : t->unknown)++;
    }
  ASSERT_GT(wall.n, 200);
  EXPECT_GE(double(wall.occupied) / wall.n, 0.95) << wall.occupied << "/" << wall.n;
  EXPECT_GE(double(inside.free) / inside.n, 0.99) << inside.free << "/" << inside.n;
  EXPECT_EQ(inside.occupied, 0);
  EXPECT_EQ(outside.free + outside.occupied, 0);
}

TEST(OctoMapper, ChangedBoxAndGrowth) {
  OctoMapper mapper;
  EXPECT_EQ(mapper.grid().width, 0);
  const Eigen::Isometry3d T = cameraPose(0, 0, 0.5, 0);
  const auto depth = boxRoomDepth(T, 2.0, 1.5, 2.5);
  InsertResult r = mapper.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
  EXPECT_TRUE(r.resized);
  EXPECT_FALSE(r.changed.empty());
  // The same frame again changes (almost) nothing: no resize, a small or empty box.
  r = mapper.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
  EXPECT_FALSE(r.resized);
  EXPECT_EQ(mapper.projectFull().data, mapper.grid().data);
  // Far away: the grid grows and keeps what it had.
  const Grid2D before = mapper.grid();
  const Eigen::Isometry3d T2 = cameraPose(30, 0, 0.5, 0);
  const auto depth2 = boxRoomDepth(Eigen::Isometry3d(Eigen::Translation3d(-30, 0, 0)) * T2, 2.0, 1.5, 2.5);
  r = mapper.insertDepth(depth2.data(), kW, kH, kW, kinect(), T2);
  EXPECT_TRUE(r.resized);
  EXPECT_GT(mapper.grid().width, before.width + 500);
  EXPECT_EQ(mapper.projectFull().data, mapper.grid().data);
  double mx, my;
  long kept = 0, total = 0;
  for (int y = 0; y < before.height; ++y)
    for (int x = 0; x < before.width; ++x) {
      before.cellToWorld(x, y, mx, my);
      int nx, ny;
      ASSERT_TRUE(mapper.grid().worldToCell(mx, my, nx, ny));
      ++total;
      kept += mapper.grid().at(nx, ny) == before.at(x, y);
    }
  EXPECT_EQ(kept, total);
  mapper.reset();
  EXPECT_EQ(mapper.grid().width, 0);
  EXPECT_EQ(mapper.numLeaves(), 0u);
}

TEST(OctoMapper, BoundedGridKeepsItsSize) {
  OctoMapperParams p;
  p.bound_min_x = -1.0;
  p.bound_min_y = -1.0;
  p.bound_max_x = 1.0;
  p.bound_max_y = 1.0;
  OctoMapper mapper(p);
  ASSERT_EQ(mapper.grid().width, 40);
  ASSERT_EQ(mapper.grid().height, 40);
  EXPECT_NEAR(mapper.grid().origin_x, -1.0, 1e-9);
  const Eigen::Isometry3d T = cameraPose(0, 0, 0.5, 0);
  const auto depth = boxRoomDepth(T, 2.0, 1.5, 2.5);
  const InsertResult r = mapper.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
  EXPECT_FALSE(r.resized);
  EXPECT_EQ(mapper.grid().width, 40);
  EXPECT_EQ(mapper.projectFull().data, mapper.grid().data);
  EXPECT_EQ(mapper.grid().at(39, 20), kFree);  // 1 m ahead, inside the bound
}

TEST(OctoMapper, BadPixelsAreDroppedNotInserted) {
  OctoMapper mapper;
  const Eigen::Isometry3d T = cameraPose(0, 0, 0.5, 0);
  std::vector<float> depth(size_t(kW) * kH, std::numeric_limits<float>::quiet_NaN());
  // Only NaN, -inf, zero and negative values: nothing to insert.
  for (size_t i = 0; i < depth.size(); i += 4) depth[i] = 0.0f;
  for (size_t i = 1; i < depth.size(); i += 4) depth[i] = -1.0f;
  for (size_t i = 2; i < depth.size(); i += 4) depth[i] = -std::numeric_limits<float>::infinity();
  InsertResult r = mapper.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
  EXPECT_EQ(r.points_hit + r.rays_free, 0);
  EXPECT_GT(r.points_dropped, 0);
  EXPECT_EQ(mapper.numLeaves(), 0u);
  EXPECT_TRUE(r.changed.empty());
  // +inf: no return within range, free up to max_range and nothing occupied.
  std::fill(depth.begin(), depth.end(), std::numeric_limits<float>::infinity());
  r = mapper.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
  EXPECT_GT(r.rays_free, 0);
  const Grid2D& g = mapper.grid();
  long occupied = 0, free = 0;
  for (int8_t c : g.data) { occupied += c == kOccupied; free += c == kFree; }
  EXPECT_EQ(occupied, 0);
  EXPECT_GT(free, 1000);
  int x, y;
  ASSERT_TRUE(g.worldToCell(4.3, 0.0, x, y));
  EXPECT_EQ(g.at(x, y), kFree);
  EXPECT_FALSE(g.worldToCell(4.8, 0.0, x, y) && g.at(x, y) != kUnknown);
}

TEST(OctoMapper, BadFramesThrowAndLeaveTheMapAlone) {
  OctoMapper mapper;
  const Eigen::Isometry3d T = cameraPose(0, 0, 0.5, 0);
  const auto depth = boxRoomDepth(T, 2.0, 1.5, 2.5);
  mapper.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
  const Grid2D before = mapper.grid();
  const size_t leaves = mapper.numLeaves();
  PinholeIntrinsics bad = kinect();
  bad.fx = 0;
  EXPECT_THROW(mapper.insertDepth(depth.data(), kW, kH, kW, bad, T), std::invalid_argument);
  bad = kinect();
  bad.cy = std::nan("");
  EXPECT_THROW(mapper.insertDepth(depth.data(), kW, kH, kW, bad, T), std::invalid_argument);
  Eigen::Isometry3d Tbad = T;
  Tbad.translation().x() = std::nan("");
  EXPECT_THROW(mapper.insertDepth(depth.data(), kW, kH, kW, kinect(), Tbad), std::invalid_argument);
  Tbad = T;
  Tbad.linear() *= 2.0;
  EXPECT_THROW(mapper.insertDepth(depth.data(), kW, kH, kW, kinect(), Tbad), std::invalid_argument);
  EXPECT_THROW(mapper.insertDepth(depth.data(), kW, kH, kW - 1, kinect(), T), std::invalid_argument);
  EXPECT_THROW(mapper.insertDepth(nullptr, kW, kH, kW, kinect(), T), std::invalid_argument);
  EXPECT_THROW(mapper.insertDepth(depth.data(), 0, kH, kW, kinect(), T), std::invalid_argument);
  EXPECT_EQ(mapper.grid().data, before.data);
  EXPECT_EQ(mapper.numLeaves(), leaves);
}

TEST(OctoMapper, RejectsBadParameters) {
  OctoMapperParams p;
  p.resolution = 0;
  EXPECT_THROW(OctoMapper{p}, std::invalid_argument);
  p = OctoMapperParams();
  p.hit = 0.4;
  EXPECT_THROW(OctoMapper{p}, std::invalid_argument);
  p = OctoMapperParams();
  p.occupancy_min_z = 1.0;
  p.occupancy_max_z = 0.5;
  EXPECT_THROW(OctoMapper{p}, std::invalid_argument);
  p = OctoMapperParams();
  p.pixel_stride = 0;
  EXPECT_THROW(OctoMapper{p}, std::invalid_argument);
  p = OctoMapperParams();
  p.max_range = std::nan("");
  EXPECT_THROW(OctoMapper{p}, std::invalid_argument);
}

// Every leaf of a has the same log-odds in b (b's leaf holding its centre).
long compareTrees(const OctoMapper& a, const OctoMapper& b) {
  long leaves = 0;
  for (auto it = a.tree().begin_leafs(), end = a.tree().end_leafs(); it != end; ++it, ++leaves) {
    const octomap::OcTreeNode* other = b.tree().search(it.getCoordinate());
    if (other == nullptr || other->getLogOdds() != it->getLogOdds()) {
      ADD_FAILURE() << "voxel at " << it.getCoordinate() << " differs";
      return -1;
    }
  }
  return leaves;
}

TEST(OctoMapper, SameTreeAsOctomapInsertPointCloud) {
  for (bool discretize : {false, true}) {
    OctoMapperParams p;
    p.discretize = discretize;
    p.band_only = false;  // the whole 3-D map, as insertPointCloud keeps it
    p.guard_frustum_edge = false;  // octomap's ray casting alone (no pixel here lacks a reading)
    p.pixel_stride = 4;
    OctoMapper fast(p);
    p.reference_insert = true;
    OctoMapper reference(p);
    // Overlapping frames so voxels get clamped (6 misses) and the bitmap is used.
    for (int i = 0; i < 10; ++i) {
      const Eigen::Isometry3d T = cameraPose(0.1 * (i % 5), 0.05 * (i % 3), 0.5, i * kPi / 5);
      auto depth = boxRoomDepth(T, 3.02, 2.03, 2.5);
      for (size_t k = 0; k < depth.size(); k += 97) depth[k] = std::numeric_limits<float>::infinity();
      fast.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
      reference.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
      ASSERT_EQ(fast.grid().data, reference.grid().data) << "frame " << i;
    }
    EXPECT_GT(compareTrees(fast, reference), 1000);
    EXPECT_GT(compareTrees(reference, fast), 1000);
  }
}

TEST(OctoMapper, BandOnlyKeepsTheGridAndTheBand) {
  OctoMapperParams p;  // band_only by default
  OctoMapper band(p);
  p.band_only = false;
  OctoMapper whole(p);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Isometry3d T = cameraPose(0.1 * (i % 3), 0.0, 1.25, i * kPi / 4);
    const auto depth = boxRoomDepth(T, 3.01, 2.01, 2.5);
    band.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
    whole.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
    ASSERT_EQ(band.grid().data, whole.grid().data) << "frame " << i;
    ASSERT_EQ(band.projectFull().data, band.grid().data);
  }
  // every band voxel is the same in both; nothing far outside the band is stored
  long in_band = 0;
  for (auto it = whole.tree().begin_leafs(), end = whole.tree().end_leafs(); it != end; ++it) {
    const double z = it.getZ();
    if (z < p.occupancy_min_z || z > p.occupancy_max_z || it.getSize() > p.resolution * 1.01) continue;
    const octomap::OcTreeNode* other = band.tree().search(it.getCoordinate());
    ASSERT_NE(other, nullptr);
    ASSERT_EQ(other->getLogOdds(), it->getLogOdds());
    ++in_band;
  }
  EXPECT_GT(in_band, 1000);
  for (auto it = band.tree().begin_leafs(), end = band.tree().end_leafs(); it != end; ++it)
    ASSERT_LE(it.getZ() - it.getSize() / 2, p.occupancy_max_z + 2 * p.resolution);
  EXPECT_LT(band.numLeaves(), whole.numLeaves());
}

TEST(OctoMapper, InsertTiming) {
  OctoMapper mapper;
  std::vector<double> ms;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Isometry3d T = cameraPose(0.0, 0.0, 0.5, i * kPi / 4);
    const auto depth = boxRoomDepth(T, 3.0, 2.5, 2.5);
    const auto t0 = std::chrono::steady_clock::now();
    mapper.insertDepth(depth.data(), kW, kH, kW, kinect(), T);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("insert 640x480 stride %d: median %.1f ms\n", mapper.params().pixel_stride, ms[4]);
  EXPECT_LT(ms[4], 500.0);  // a sanity bound only; the bench measures the figure
}

TEST(OctoMapper, HitOffsetMovesReturnsBehindTheSurface) {
  OctoMapperParams p;
  p.hit_offset = 0.05;
  OctoMapper mapper(p);
  const Eigen::Vector3d origin(0.0, 0.0, 0.5);
  // a return at 1.01 m is inserted at 1.06 m; one at 4.48 m stays inside max_range (4.5)
  mapper.insertPoints({Eigen::Vector3d(1.01, 0.0, 0.52), Eigen::Vector3d(0.0, 4.48, 0.52)}, origin);
  EXPECT_GT(mapper.occupancyAt(1.06, 0.0, 0.52), 0.5);
  EXPECT_LT(mapper.occupancyAt(1.01, 0.0, 0.52), 0.5);
  EXPECT_GT(mapper.occupancyAt(0.0, 4.49, 0.52), 0.5);
  p.hit_offset = -0.01;
  EXPECT_THROW(OctoMapper{p}, std::invalid_argument);
}

// A thin post nearer than the camera's minimum range reads NaN; the rays beside it cross
// its voxel on their way to the wall behind. Without the guard they clear the voxel, and a
// robot would drive into a post its map holds free; with it the voxel stays unknown.
TEST(OctoMapper, InvalidPixelsGuardTheirNearRay) {
  const Eigen::Isometry3d T = cameraPose(0, 0, 0.5, 0);
  const PinholeIntrinsics K = kinect();
  const double wall_x = 2.01;
  const Eigen::Vector3d lo(0.355, 0.012, 0.0), hi(0.37, 0.03, 2.5);  // the post, in one voxel
  std::vector<float> depth(size_t(kW) * kH);
  long nan_pixels = 0;
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) {
      const Eigen::Vector3d d = T.linear() * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();  // slab test
      for (int a = 0; a < 3; ++a) {
        const double o = T.translation()[a];
        if (std::abs(d[a]) < 1e-12) {
          if (o < lo[a] || o > hi[a]) t0 = t1 + 1;
          continue;
        }
        double s0 = (lo[a] - o) / d[a], s1 = (hi[a] - o) / d[a];
        if (s0 > s1) std::swap(s0, s1);
        t0 = std::max(t0, s0);
        t1 = std::min(t1, s1);
      }
      float& px = depth[size_t(v) * kW + u];
      px = float((wall_x - T.translation().x()) / d.x());  // depth = t: unit optical z
      if (t0 <= t1 && t0 * d.norm() < 0.5) {
        px = std::numeric_limits<float>::quiet_NaN();  // too near to measure
        ++nan_pixels;
      }
    }
  ASSERT_GT(nan_pixels, 100);
  for (double guard : {0.0, 0.5}) {
    OctoMapperParams p;
    p.invalid_guard_range = guard;
    p.pixel_stride = 2;
    OctoMapper mapper(p);
    const InsertResult r = mapper.insertDepth(depth.data(), kW, kH, kW, K, T);
    EXPECT_EQ(r.rays_guarded > 0, guard > 0.0);
    const Grid2D& g = mapper.grid();
    int x, y;
    ASSERT_TRUE(g.worldToCell(0.36, 0.02, x, y));
    EXPECT_EQ(g.at(x, y), guard > 0.0 ? kUnknown : kFree) << "guard " << guard;
    ASSERT_TRUE(g.worldToCell(1.0, 0.0, x, y));
    EXPECT_EQ(g.at(x, y), kFree) << "guard " << guard;     // the open floor ahead
    ASSERT_TRUE(g.worldToCell(2.03, 0.0, x, y));
    EXPECT_EQ(g.at(x, y), kOccupied) << "guard " << guard;  // the wall behind
  }
  OctoMapperParams bad;
  bad.invalid_guard_range = -0.1;
  EXPECT_THROW(OctoMapper{bad}, std::invalid_argument);
}

// A post just outside the image's left edge, 0.47 m away: no pixel sees it, but the image's
// edge cuts through its voxel and the rays through the part inside the image clear it.
// With the edge guard (the outermost sampled rays guard their first 0.5 m) it stays
// unknown; without it a robot turning past would hold the post's cell free.
TEST(OctoMapper, TheImageEdgeGuardsVoxelsItCutsThrough) {
  const Eigen::Isometry3d T = cameraPose(0, 0, 0.5, 0);
  const PinholeIntrinsics K = kinect();
  const double wall_x = 2.01;
  const double edge_y = 0.40 * (K.cx + 0.5) / K.fx;  // 0.2217: the edge at x = 0.40
  ASSERT_GT(edge_y, 0.20);
  ASSERT_LT(edge_y, 0.225);                          // post at y 0.225..0.24: outside the image
  std::vector<float> depth(size_t(kW) * kH);
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) depth[size_t(v) * kW + u] = float(wall_x);  // the wall ahead
  for (bool edge : {false, true}) {
    OctoMapperParams p;
    p.guard_frustum_edge = edge;
    OctoMapper mapper(p);
    mapper.insertDepth(depth.data(), kW, kH, kW, K, T);
    const Grid2D& g = mapper.grid();
    int x, y;
    ASSERT_TRUE(g.worldToCell(0.41, 0.23, x, y));    // the post's cell
    EXPECT_EQ(g.at(x, y), edge ? kUnknown : kFree) << "edge guard " << edge;
    ASSERT_TRUE(g.worldToCell(0.41, 0.0, x, y));     // straight ahead, as near: cleared
    EXPECT_EQ(g.at(x, y), kFree) << "edge guard " << edge;
    ASSERT_TRUE(g.worldToCell(0.9, 0.45, x, y));     // beside the edge farther on: cleared
    EXPECT_EQ(g.at(x, y), kFree) << "edge guard " << edge;
  }
}

// A tree written and read back is the same map, and goes on updating as if its frames had
// been inserted into the reader (a respawned mapper node resumes from its checkpoint).
TEST(OctoMapper, WriteAndReadResumeTheMap) {
  OctoMapper a;
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 6; ++i) poses.push_back(cameraPose(0.1 * (i % 3), 0.05 * i, 1.25, i * kPi / 3));
  for (int i = 0; i < 3; ++i) {
    const auto depth = boxRoomDepth(poses[i], 3.01, 2.01, 2.5);
    a.insertDepth(depth.data(), kW, kH, kW, kinect(), poses[i]);
  }
  const std::string path = ::testing::TempDir() + "mapper_checkpoint.ot";
  ASSERT_TRUE(a.write(path));
  OctoMapper b;
  ASSERT_TRUE(b.read(path));
  EXPECT_EQ(b.grid().data, a.grid().data);
  EXPECT_EQ(b.grid().origin_x, a.grid().origin_x);
  EXPECT_EQ(b.projectFull().data, b.grid().data);
  for (int i = 3; i < 6; ++i) {
    const auto depth = boxRoomDepth(poses[i], 3.01, 2.01, 2.5);
    a.insertDepth(depth.data(), kW, kH, kW, kinect(), poses[i]);
    b.insertDepth(depth.data(), kW, kH, kW, kinect(), poses[i]);
    ASSERT_EQ(b.grid().data, a.grid().data) << "frame " << i;
    ASSERT_EQ(b.projectFull().data, b.grid().data) << "frame " << i;
  }
  OctoMapperParams coarse;
  coarse.resolution = 0.1;
  OctoMapper c(coarse);
  EXPECT_FALSE(c.read(path));                       // another resolution: refused, unchanged
  EXPECT_FALSE(c.read(path + ".missing"));
  EXPECT_EQ(c.numLeaves(), 0u);
}
