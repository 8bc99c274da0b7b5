#include "placard_discovery/octomap_mapper.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace placard_discovery {

namespace {

// Guarded parts of rays (from -> to, map frame): their voxels are not cleared this frame.
struct GuardRays {
  octomap::Pointcloud from, to;
};

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("OctoMapper: ") + what);
}

bool finite(double v) { return std::isfinite(v); }

bool isProbability(double p) { return finite(p) && p > 0.0 && p < 1.0; }

uint64_t packKey(const octomap::OcTreeKey& k) {
  return (uint64_t(k[0]) << 32) | (uint64_t(k[1]) << 16) | uint64_t(k[2]);
}

octomap::OcTreeKey unpackKey(uint64_t v) {
  return octomap::OcTreeKey(octomap::key_type(v >> 32), octomap::key_type((v >> 16) & 0xffff),
                            octomap::key_type(v & 0xffff));
}

// Open-addressing set of packed keys; cleared in time proportional to its contents.
class FlatKeySet {
 public:
  void clear() {
    for (size_t slot : used_) slots_[slot] = kEmpty;
    used_.clear();
    keys_.clear();
  }
  bool insert(uint64_t k) {
    if ((keys_.size() + 1) * 2 > slots_.size()) grow();
    const size_t i = slotOf(k);
    if (slots_[i] == k) return false;
    slots_[i] = k;
    used_.push_back(i);
    keys_.push_back(k);
    return true;
  }
  bool contains(uint64_t k) const { return !slots_.empty() && slots_[slotOf(k)] == k; }
  const std::vector<uint64_t>& keys() const { return keys_; }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t(0);  // no key packs to this (z < 2^16)
  size_t slotOf(uint64_t k) const {  // the slot holding k, or the empty slot where it goes
    const size_t mask = slots_.size() - 1;
    size_t i = size_t((k * 0x9E3779B97F4A7C15ull) >> 24) & mask;
    while (slots_[i] != kEmpty && slots_[i] != k) i = (i + 1) & mask;
    return i;
  }
  void grow() {
    slots_.assign(std::max<size_t>(size_t(1) << 16, slots_.size() * 2), kEmpty);
    used_.clear();
    for (uint64_t k : keys_) {
      const size_t i = slotOf(k);
      slots_[i] = k;
      used_.push_back(i);
    }
  }
  std::vector<uint64_t> slots_;  // power-of-two size, at most half full
  std::vector<size_t> used_;     // the slots holding keys (cleared without probing)
  std::vector<uint64_t> keys_;   // insertion order
};

constexpr int kCacheZKeys = 128;   // z keys per column in the clamped-free bitmap
constexpr double kCacheZ0 = -0.5;  // lowest z of the bitmap [m] (below the floor)

}  // namespace

struct OctoMapper::Workspace {
  FlatKeySet free_keys, occupied_keys, endpoints, guarded_keys;
  octomap::KeyRay ray;
};

void OctoMapperParams::validate() const {
  require(finite(resolution) && resolution > 0.0, "resolution must be > 0");
  require(finite(max_range) && max_range > 0.0, "max_range must be > 0");
  require(finite(min_range) && min_range >= 0.0 && min_range < max_range,
          "min_range must lie in [0, max_range)");
  require(finite(hit_offset) && hit_offset >= 0.0 && hit_offset < max_range,
          "sensor_model/hit_offset must lie in [0, max_range)");
  require(isProbability(hit) && hit > 0.5, "sensor_model/hit must lie in (0.5, 1)");
  require(isProbability(miss) && miss < 0.5, "sensor_model/miss must lie in (0, 0.5)");
  require(isProbability(clamp_min) && isProbability(clamp_max) && clamp_min < 0.5 &&
              clamp_max > 0.5,
          "sensor_model/min must lie in (0, 0.5) and sensor_model/max in (0.5, 1)");
  require(finite(occupancy_min_z) && finite(occupancy_max_z) &&
              occupancy_max_z >= occupancy_min_z,
          "occupancy_max_z must be >= occupancy_min_z");
  require(std::floor(occupancy_max_z / resolution - 0.5) >=
              std::ceil(occupancy_min_z / resolution - 0.5),
          "[occupancy_min_z, occupancy_max_z] holds no voxel centre");
  require(finite(invalid_guard_range) && invalid_guard_range >= 0.0 &&
              invalid_guard_range < max_range,
          "sensor_model/invalid_guard_range must lie in [0, max_range)");
  require(finite(guard_frustum_edge_from) && guard_frustum_edge_from >= 0.0,
          "sensor_model/guard_frustum_edge_from must be >= 0");
  require(pixel_stride >= 1, "pixel_stride must be >= 1");
  require(finite(bound_min_x) && finite(bound_min_y) && finite(bound_max_x) &&
              finite(bound_max_y),
          "bounds must be finite");
  require(finite(grow_margin) && grow_margin >= 0.0, "grow_margin must be >= 0");
}

OctoMapper::OctoMapper(const OctoMapperParams& params)
    : params_(params), ws_(std::make_unique<Workspace>()) {
  params_.validate();
  useTree(std::make_unique<octomap::OcTree>(params_.resolution));
  // Voxel keys whose centre lies in the band: centre z = (k - max_val + 0.5) * resolution.
  const int max_val = int(tree_->coordToKey(0.0));
  key_z_min_ = int(std::ceil(params_.occupancy_min_z / params_.resolution - 0.5)) + max_val;
  key_z_max_ = int(std::floor(params_.occupancy_max_z / params_.resolution - 0.5)) + max_val;
  key_cache_z0_ = int(tree_->coordToKey(kCacheZ0));
  reset();
}

OctoMapper::~OctoMapper() = default;

void OctoMapper::useTree(std::unique_ptr<octomap::OcTree> tree) {
  tree_ = std::move(tree);
  tree_->setProbHit(params_.hit);
  tree_->setProbMiss(params_.miss);
  tree_->setClampingThresMin(params_.clamp_min);
  tree_->setClampingThresMax(params_.clamp_max);
  tree_->enableChangeDetection(true);
  tree_->resetChangeDetection();
}

void OctoMapper::reset() {
  tree_->clear();
  tree_->resetChangeDetection();
  clearProjection();
}

void OctoMapper::clearProjection() {
  grid_ = Grid2D(0, 0, params_.resolution, 0.0, 0.0);
  known_count_.clear();
  occupied_count_.clear();
  clamped_free_.clear();
  key_x0_ = key_y0_ = 0;
  if (params_.bounded()) initBoundedGrid();
}

void OctoMapper::initBoundedGrid() {
  const octomap::key_type kx0 = tree_->coordToKey(params_.bound_min_x);
  const octomap::key_type ky0 = tree_->coordToKey(params_.bound_min_y);
  const octomap::key_type kx1 = tree_->coordToKey(params_.bound_max_x - 1e-9);
  const octomap::key_type ky1 = tree_->coordToKey(params_.bound_max_y - 1e-9);
  key_x0_ = kx0;
  key_y0_ = ky0;
  const double res = params_.resolution;
  const int max_val = int(tree_->coordToKey(0.0));
  grid_ = Grid2D(int(kx1) - kx0 + 1, int(ky1) - ky0 + 1, res, (key_x0_ - max_val) * res,
                 (key_y0_ - max_val) * res);
  known_count_.assign(grid_.data.size(), 0);
  occupied_count_.assign(grid_.data.size(), 0);
  clamped_free_.assign(grid_.data.size() * 2, 0);
}

void OctoMapper::ensureGridCovers(int kx0, int ky0, int kx1, int ky1, InsertResult& r) {
  if (params_.bounded()) return;  // fixed grid: voxels outside are not projected
  const int w = grid_.width, h = grid_.height;
  if (w > 0 && kx0 >= key_x0_ && ky0 >= key_y0_ && kx1 < key_x0_ + w && ky1 < key_y0_ + h)
    return;
  const int margin = int(std::ceil(params_.grow_margin / params_.resolution));
  int nx0 = kx0 - margin, ny0 = ky0 - margin, nx1 = kx1 + margin, ny1 = ky1 + margin;
  if (w > 0) {
    nx0 = std::min(nx0, key_x0_);
    ny0 = std::min(ny0, key_y0_);
    nx1 = std::max(nx1, key_x0_ + w - 1);
    ny1 = std::max(ny1, key_y0_ + h - 1);
  }
  nx0 = std::max(nx0, 0);
  ny0 = std::max(ny0, 0);
  const int key_limit = 2 * int(tree_->coordToKey(0.0)) - 1;
  nx1 = std::min(nx1, key_limit);
  ny1 = std::min(ny1, key_limit);
  const double res = params_.resolution;
  const int max_val = int(tree_->coordToKey(0.0));
  Grid2D g(nx1 - nx0 + 1, ny1 - ny0 + 1, res, (nx0 - max_val) * res, (ny0 - max_val) * res);
  std::vector<int32_t> known(g.data.size(), 0), occupied(g.data.size(), 0);
  const int dx = key_x0_ - nx0, dy = key_y0_ - ny0;
  std::vector<uint64_t> cache(g.data.size() * 2, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const long src = grid_.index(x, y), dst = g.index(x + dx, y + dy);
      g.data[dst] = grid_.data[src];
      known[dst] = known_count_[src];
      occupied[dst] = occupied_count_[src];
      cache[2 * dst] = clamped_free_[2 * src];
      cache[2 * dst + 1] = clamped_free_[2 * src + 1];
    }
  clamped_free_ = std::move(cache);
  grid_ = std::move(g);
  known_count_ = std::move(known);
  occupied_count_ = std::move(occupied);
  key_x0_ = nx0;
  key_y0_ = ny0;
  r.resized = true;
}

InsertResult OctoMapper::insertDepth(const float* depth, int width, int height, long row_stride,
                                     const PinholeIntrinsics& K,
                                     const Eigen::Isometry3d& T_map_camera) {
  require(depth != nullptr && width > 0 && height > 0, "empty depth image");
  require(row_stride >= width, "row stride shorter than the image width");
  require(finite(K.fx) && finite(K.fy) && K.fx > 0.0 && K.fy > 0.0 && finite(K.cx) &&
              finite(K.cy),
          "camera intrinsics must have finite fx, fy > 0 and finite cx, cy");
  const Eigen::Matrix3d R = T_map_camera.linear();
  const Eigen::Vector3d t = T_map_camera.translation();
  require(R.allFinite() && t.allFinite(), "camera pose is not finite");
  require((R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-3 &&
              R.determinant() > 0.0,
          "camera pose rotation is not a rotation");

  const int stride = params_.pixel_stride;
  const double max_range = params_.max_range, min_range = params_.min_range;
  const double no_return_range = max_range + 2.0 * params_.resolution;  // cut to max_range
  const double guard_range = params_.invalid_guard_range;
  octomap::Pointcloud cloud;  // returns / no-return rays
  GuardRays guard;            // guarded near parts of rays
  cloud.reserve(size_t((width + stride - 1) / stride) * size_t((height + stride - 1) / stride));
  long hits = 0, free_rays = 0, dropped = 0;
  // the part of a pixel's ray from `from` to guard_range [m from the camera]
  auto guard_ray = [&](double rx, double ry, double ray_norm, double from) {
    const double s0 = from / ray_norm, s1 = guard_range / ray_norm;
    const Eigen::Vector3d p0 = R * Eigen::Vector3d(rx * s0, ry * s0, s0) + t;
    const Eigen::Vector3d p1 = R * Eigen::Vector3d(rx * s1, ry * s1, s1) + t;
    guard.from.push_back(float(p0.x()), float(p0.y()), float(p0.z()));
    guard.to.push_back(float(p1.x()), float(p1.y()), float(p1.z()));
  };
  // A pixel without a valid reading: dropped, and its near ray guarded when asked.
  auto drop = [&](double rx, double ry, double ray_norm) {
    ++dropped;
    if (guard_range > 0.0) guard_ray(rx, ry, ray_norm, 0.0);
  };
  const int u_first = stride / 2, v_first = stride / 2;
  const int u_last = u_first + (width - 1 - u_first) / stride * stride;
  const int v_last = v_first + (height - 1 - v_first) / stride * stride;
  const double edge_from = params_.guard_frustum_edge_from;
  const bool edge_guard = params_.guard_frustum_edge && guard_range > edge_from;
  for (int v = v_first; v < height; v += stride) {
    const float* row = depth + long(v) * row_stride;
    const double ry = (v - K.cy) / K.fy;
    for (int u = u_first; u < width; u += stride) {
      const double rx = (u - K.cx) / K.fx;
      const float d = row[u];
      const double ray_norm = std::sqrt(rx * rx + ry * ry + 1.0);  // range per metre of depth
      if (edge_guard && (u == u_first || u == u_last))
        guard_ray(rx, ry, ray_norm, edge_from);  // the image's side edges: see guard_frustum_edge
      double scale;  // metres of depth along the pixel ray
      if (std::isfinite(d) && d > 0.0f) {
        const double range = d * ray_norm;
        if (range < min_range) {
          drop(rx, ry, ray_norm);
          continue;
        }
        if (range > max_range) {
          if (!params_.no_return_clears) {
            ++dropped;
            continue;
          }
          ++free_rays;
          scale = d;
        } else {
          ++hits;
          // move the return hit_offset further along its ray, staying (1 mm) inside max_range
          scale = d * std::min(range + params_.hit_offset, std::max(range, max_range - 1e-3)) / range;
        }
      } else if (params_.no_return_clears &&
                 ((std::isinf(d) && d > 0) || (std::isnan(d) && params_.nan_is_no_return))) {
        ++free_rays;
        scale = no_return_range / ray_norm;
      } else {
        drop(rx, ry, ray_norm);  // NaN (unless nan_is_no_return), -inf (too near), zero, < 0
        continue;
      }
      const Eigen::Vector3d p_map = R * Eigen::Vector3d(rx * scale, ry * scale, scale) + t;
      cloud.push_back(float(p_map.x()), float(p_map.y()), float(p_map.z()));
    }
  }
  InsertResult r = integrate(&cloud, &guard, t);
  r.rays_guarded = long(guard.to.size());
  r.points_hit = hits;
  r.rays_free = free_rays;
  r.points_dropped = dropped;
  return r;
}

InsertResult OctoMapper::insertPoints(const std::vector<Eigen::Vector3d>& p_map,
                                      const Eigen::Vector3d& origin_map) {
  require(origin_map.allFinite(), "sensor origin is not finite");
  octomap::Pointcloud cloud;
  cloud.reserve(p_map.size());
  long hits = 0, free_rays = 0, dropped = 0;
  for (const auto& p : p_map) {
    const double range = (p - origin_map).norm();
    if (!p.allFinite() || range < params_.min_range || range == 0.0) {
      ++dropped;
      continue;
    }
    Eigen::Vector3d q = p;
    if (range > params_.max_range) {
      ++free_rays;
    } else {
      ++hits;
      const double shifted =
          std::min(range + params_.hit_offset, std::max(range, params_.max_range - 1e-3));
      q = origin_map + (p - origin_map) * (shifted / range);
    }
    cloud.push_back(float(q.x()), float(q.y()), float(q.z()));
  }
  InsertResult r = integrate(&cloud, nullptr, origin_map);
  r.points_hit = hits;
  r.rays_free = free_rays;
  r.points_dropped = dropped;
  return r;
}

InsertResult OctoMapper::integrate(const void* cloud_ptr, const void* guard_ptr,
                                   const Eigen::Vector3d& origin_map) {
  const auto& cloud = *static_cast<const octomap::Pointcloud*>(cloud_ptr);
  using Clock = std::chrono::steady_clock;
  auto ms_since = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  InsertResult r;
  tree_->resetChangeDetection();
  if (cloud.size() == 0) return r;
  const Clock::time_point t_update = Clock::now();
  if (params_.reference_insert)
    tree_->insertPointCloud(cloud,
                            octomap::point3d(float(origin_map.x()), float(origin_map.y()),
                                             float(origin_map.z())),
                            params_.max_range, /*lazy_eval=*/false, params_.discretize);
  else
    rayCastUpdate(&cloud, guard_ptr, origin_map);
  r.voxels_changed = long(tree_->numChangesDetected());
  r.update_ms = ms_since(t_update);
  const Clock::time_point t_project = Clock::now();

  // The changed leaves of the band, and their key box (the grid may have to grow first).
  struct Change {
    octomap::OcTreeKey key;
    bool created;
  };
  std::vector<Change> band;
  band.reserve(tree_->numChangesDetected());
  int kx0 = std::numeric_limits<int>::max(), ky0 = kx0, kx1 = -1, ky1 = -1;
  for (auto it = tree_->changedKeysBegin(); it != tree_->changedKeysEnd(); ++it) {
    const octomap::OcTreeKey& k = it->first;
    if (int(k[2]) < key_z_min_ || int(k[2]) > key_z_max_) continue;
    band.push_back({k, it->second});
    kx0 = std::min(kx0, int(k[0]));
    kx1 = std::max(kx1, int(k[0]));
    ky0 = std::min(ky0, int(k[1]));
    ky1 = std::max(ky1, int(k[1]));
  }
  tree_->resetChangeDetection();
  if (band.empty()) {
    r.project_ms = ms_since(t_project);
    return r;
  }
  ensureGridCovers(kx0, ky0, kx1, ky1, r);

  std::vector<long> touched;
  touched.reserve(band.size());
  for (const Change& c : band) {
    const int x = int(c.key[0]) - key_x0_, y = int(c.key[1]) - key_y0_;
    if (!grid_.inBounds(x, y)) continue;
    const octomap::OcTreeNode* node = tree_->search(c.key);
    if (node == nullptr) continue;  // cannot happen for a key just updated
    const bool occupied = tree_->isNodeOccupied(node);
    const long i = grid_.index(x, y);
    if (c.created) {
      ++known_count_[i];
      if (occupied) ++occupied_count_[i];
    } else {
      occupied_count_[i] += occupied ? 1 : -1;  // a flip between free and occupied
    }
    touched.push_back(i);
  }
  for (long i : touched) {
    const int8_t value =
        occupied_count_[i] > 0 ? kOccupied : (known_count_[i] > 0 ? kFree : kUnknown);
    if (grid_.data[i] == value) continue;
    grid_.data[i] = value;
    const int x = int(i % grid_.width), y = int(i / grid_.width);
    r.changed = r.changed.merged(CellBox{x, y, x, y});
  }
  r.project_ms = ms_since(t_project);
  return r;
}

bool OctoMapper::clampedFree(const void* key_ptr) const {
  const auto& k = *static_cast<const octomap::OcTreeKey*>(key_ptr);
  const int x = int(k[0]) - key_x0_, y = int(k[1]) - key_y0_, z = int(k[2]) - key_cache_z0_;
  if (!grid_.inBounds(x, y) || z < 0 || z >= kCacheZKeys) return false;
  return (clamped_free_[2 * size_t(grid_.index(x, y)) + (z >> 6)] >> (z & 63)) & 1u;
}

void OctoMapper::setClampedFree(const void* key_ptr, bool on) {
  const auto& k = *static_cast<const octomap::OcTreeKey*>(key_ptr);
  const int x = int(k[0]) - key_x0_, y = int(k[1]) - key_y0_, z = int(k[2]) - key_cache_z0_;
  if (!grid_.inBounds(x, y) || z < 0 || z >= kCacheZKeys) return;
  uint64_t& word = clamped_free_[2 * size_t(grid_.index(x, y)) + (z >> 6)];
  const uint64_t bit = uint64_t(1) << (z & 63);
  word = on ? (word | bit) : (word & ~bit);
}

// octomap's computeUpdate + insert loop (OccupancyOcTreeBase::insertPointCloud), same keys.
void OctoMapper::rayCastUpdate(const void* cloud_ptr, const void* guard_ptr,
                               const Eigen::Vector3d& origin_map) {
  const auto& input = *static_cast<const octomap::Pointcloud*>(cloud_ptr);
  const auto* guard = static_cast<const GuardRays*>(guard_ptr);
  Workspace& ws = *ws_;
  ws.free_keys.clear();
  ws.occupied_keys.clear();
  ws.guarded_keys.clear();
  const octomap::point3d origin(float(origin_map.x()), float(origin_map.y()), float(origin_map.z()));
  octomap::Pointcloud discrete;
  const octomap::Pointcloud* scan = &input;
  if (params_.discretize) {  // computeDiscreteUpdate: one endpoint per voxel, at its centre
    ws.endpoints.clear();
    discrete.reserve(input.size());
    for (size_t i = 0; i < input.size(); ++i) {
      const octomap::OcTreeKey k = tree_->coordToKey(input[i]);
      if (ws.endpoints.insert(packKey(k))) discrete.push_back(tree_->keyToCoord(k));
    }
    scan = &discrete;
  }
  const double max_range = params_.max_range;
  // band_only: the z keys kept in the tree (else all)
  const int z_lo = params_.band_only ? key_z_min_ - 1 : 0;
  const int z_hi = params_.band_only ? key_z_max_ + 1 : std::numeric_limits<int>::max();
  auto inZ = [&](const octomap::OcTreeKey& k) { return int(k[2]) >= z_lo && int(k[2]) <= z_hi; };
  auto addRay = [&](const octomap::point3d& end) {
    if (!tree_->computeRayKeys(origin, end, ws.ray)) return;
    for (const octomap::OcTreeKey& k : ws.ray)
      if (inZ(k) && !clampedFree(&k)) ws.free_keys.insert(packKey(k));
  };
  for (size_t i = 0; i < scan->size(); ++i) {
    const octomap::point3d& p = (*scan)[i];
    if ((p - origin).norm() <= max_range) {
      addRay(p);
      octomap::OcTreeKey key;
      if (tree_->coordToKeyChecked(p, key) && inZ(key)) ws.occupied_keys.insert(packKey(key));
    } else {
      const octomap::point3d direction = (p - origin).normalized();
      addRay(origin + direction * float(max_range));
    }
  }
  // The near rays of pixels without a reading: their voxels (end voxel included) are not
  // cleared by this frame's other rays.
  const bool guarding = guard != nullptr && guard->to.size() > 0;
  if (guarding)
    for (size_t i = 0; i < guard->to.size(); ++i) {
      const octomap::point3d &a = guard->from[i], &p = guard->to[i];
      if (!tree_->computeRayKeys(a, p, ws.ray)) continue;
      for (const octomap::OcTreeKey& k : ws.ray)
        if (inZ(k)) ws.guarded_keys.insert(packKey(k));
      octomap::OcTreeKey key;
      if (tree_->coordToKeyChecked(p, key) && inZ(key)) ws.guarded_keys.insert(packKey(key));
    }
  const float clamp_min_log = tree_->getClampingThresMinLog();
  for (uint64_t packed : ws.free_keys.keys()) {
    if (ws.occupied_keys.contains(packed)) continue;  // occupied endpoints win
    if (guarding && ws.guarded_keys.contains(packed)) continue;  // may hold a too-near surface
    const octomap::OcTreeKey k = unpackKey(packed);
    const octomap::OcTreeNode* node = tree_->updateNode(k, false, false);
    if (node != nullptr && node->getLogOdds() <= clamp_min_log) setClampedFree(&k, true);
  }
  for (uint64_t packed : ws.occupied_keys.keys()) {
    const octomap::OcTreeKey k = unpackKey(packed);
    tree_->updateNode(k, true, false);
    setClampedFree(&k, false);
  }
}

Grid2D OctoMapper::projectFull() const {
  Grid2D g(grid_.width, grid_.height, grid_.resolution, grid_.origin_x, grid_.origin_y, kUnknown);
  if (g.data.empty()) return g;
  const octomap::OcTreeKey kmin(key_x0_, key_y0_, key_z_min_);
  const octomap::OcTreeKey kmax(key_x0_ + g.width - 1, key_y0_ + g.height - 1, key_z_max_);
  const unsigned depth_max = tree_->getTreeDepth();
  for (auto it = tree_->begin_leafs_bbx(kmin, kmax), end = tree_->end_leafs_bbx(); it != end; ++it) {
    const unsigned diff = depth_max - it.getDepth();
    const octomap::OcTreeKey k = it.getKey();
    const int n = 1 << diff;
    // The leaf's span of lowest-level keys, clipped to the band and the grid.
    const int z0 = (int(k[2]) >> diff) << diff;
    if (z0 + n - 1 < key_z_min_ || z0 > key_z_max_) continue;
    const int x0 = std::max(((int(k[0]) >> diff) << diff) - key_x0_, 0);
    const int y0 = std::max(((int(k[1]) >> diff) << diff) - key_y0_, 0);
    const int x1 = std::min(((int(k[0]) >> diff) << diff) + n - 1 - key_x0_, g.width - 1);
    const int y1 = std::min(((int(k[1]) >> diff) << diff) + n - 1 - key_y0_, g.height - 1);
    const bool occupied = tree_->isNodeOccupied(*it);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        int8_t& c = g.at(x, y);
        if (occupied)
          c = kOccupied;
        else if (c == kUnknown)
          c = kFree;
      }
  }
  return g;
}

size_t OctoMapper::numLeaves() const { return tree_->getNumLeafNodes(); }

double OctoMapper::occupancyAt(double x, double y, double z) const {
  const octomap::OcTreeNode* node = tree_->search(x, y, z);
  return node == nullptr ? -1.0 : node->getOccupancy();
}

bool OctoMapper::writeBinary(const std::string& path) const {
  return tree_->writeBinaryConst(path);
}

bool OctoMapper::write(const std::string& path) const { return tree_->write(path); }

bool OctoMapper::read(const std::string& path) {
  std::unique_ptr<octomap::AbstractOcTree> read_tree(octomap::AbstractOcTree::read(path));
  auto* tree = dynamic_cast<octomap::OcTree*>(read_tree.get());
  if (tree == nullptr || std::abs(tree->getResolution() - params_.resolution) > 1e-9) return false;
  read_tree.release();
  useTree(std::unique_ptr<octomap::OcTree>(tree));
  rebuildProjection();
  return true;
}

long OctoMapper::clearBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  if (!(min.array() <= max.array()).all() || !min.allFinite() || !max.allFinite())
    throw std::invalid_argument("clearBox: min must be finite and <= max on every axis");
  const float free_log = octomap::logodds(params_.clamp_min);
  long changed = 0;
  const octomap::point3d lo(float(min.x()), float(min.y()), float(min.z()));
  const octomap::point3d hi(float(max.x()), float(max.y()), float(max.z()));
  for (auto it = tree_->begin_leafs_bbx(lo, hi), end = tree_->end_leafs_bbx(); it != end; ++it) {
    if (it->getLogOdds() == free_log) continue;
    it->setLogOdds(free_log);
    ++changed;
  }
  if (changed == 0) return 0;
  tree_->updateInnerOccupancy();
  tree_->resetChangeDetection();
  rebuildProjection();
  return changed;
}

void OctoMapper::rebuildProjection() {
  clearProjection();
  // The band's lowest-level keys of every leaf: the grid that covers them, then the counts
  // the incremental projection keeps (known and occupied band voxels per cell).
  const unsigned depth_max = tree_->getTreeDepth();
  struct Span {
    int x0, y0, x1, y1, n_z;
    bool occupied;
  };
  std::vector<Span> spans;
  int kx0 = std::numeric_limits<int>::max(), ky0 = kx0, kx1 = -1, ky1 = -1;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    const unsigned diff = depth_max - it.getDepth();
    const octomap::OcTreeKey k = it.getKey();
    const int n = 1 << diff;
    const int z0 = std::max((int(k[2]) >> diff) << diff, key_z_min_);
    const int z1 = std::min(((int(k[2]) >> diff) << diff) + n - 1, key_z_max_);
    if (z1 < z0) continue;
    const int x0 = (int(k[0]) >> diff) << diff, y0 = (int(k[1]) >> diff) << diff;
    spans.push_back({x0, y0, x0 + n - 1, y0 + n - 1, z1 - z0 + 1, tree_->isNodeOccupied(*it)});
    kx0 = std::min(kx0, x0);
    ky0 = std::min(ky0, y0);
    kx1 = std::max(kx1, x0 + n - 1);
    ky1 = std::max(ky1, y0 + n - 1);
  }
  if (spans.empty()) return;
  InsertResult ignored;
  ensureGridCovers(kx0, ky0, kx1, ky1, ignored);
  for (const Span& s : spans)
    for (int y = std::max(s.y0 - key_y0_, 0); y <= std::min(s.y1 - key_y0_, grid_.height - 1); ++y)
      for (int x = std::max(s.x0 - key_x0_, 0); x <= std::min(s.x1 - key_x0_, grid_.width - 1); ++x) {
        const long i = grid_.index(x, y);
        known_count_[i] += s.n_z;
        if (s.occupied) occupied_count_[i] += s.n_z;
      }
  for (size_t i = 0; i < grid_.data.size(); ++i)
    grid_.data[i] = occupied_count_[i] > 0 ? kOccupied : (known_count_[i] > 0 ? kFree : kUnknown);
}

}  // namespace placard_discovery
