// OctoMap mapper: depth frames into an octomap::OcTree (Hornung et al., "OctoMap: an
// efficient probabilistic 3D mapping framework based on octrees", Autonomous Robots 2013),
// projected to the 2-D occupancy grid the explorer and the planner read, with
// octomap_server's semantics (the paper's occupancy grid, 0.05 m).
//
// Projection: a grid cell is occupied (100) when an occupied voxel of its column has its
// centre in [occupancy_min_z, occupancy_max_z], free (0) when only free voxels were seen
// there, unknown (-1) otherwise.
//
// Insertion: the same ray keys and updates as octomap::OcTree::insertPointCloud (its
// computeRayKeys, occupied endpoints preferred over free space, max_range cut), with two
// savings that do not change the result: ray keys are merged in a flat hash set instead
// of std::unordered_set, and voxels already clamped free are skipped before the tree is
// searched (a bitmap over the grid's columns; octomap itself would find them and change
// nothing). reference_insert = true calls insertPointCloud itself (the baseline).
//
// Incremental: the tree reports (change detection) every leaf voxel that was created or
// changed occupied/free state in an insertion. The mapper keeps, for every grid column,
// the number of known and of occupied voxels in the band, updates them from those keys
// alone and recomputes only the touched cells; each insertion returns the box of the
// cells whose value changed. projectFull() re-projects the whole tree independently
// (walking its leaves) and must give the same grid.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "placard_discovery/grid.hpp"

namespace octomap {
class OcTree;
}

namespace placard_discovery {

/// Mapper parameters; octomap_server's names where it has them.
struct OctoMapperParams {
  double resolution = 0.05;         ///< voxel and grid cell size [m]
  double max_range = 4.5;           ///< sensor_model/max_range: rays are cut here [m]
  double min_range = 0.0;           ///< points closer than this (Euclidean) are dropped [m]
  /// sensor_model/hit_offset: each return is moved this far further along its ray before
  /// insertion [m] (kept within max_range), so that zero-mean depth noise on a surface
  /// lands its hits in the voxel behind the surface, not in the free voxel in front.
  double hit_offset = 0.025;
  double hit = 0.7;                 ///< sensor_model/hit probability
  double miss = 0.4;                ///< sensor_model/miss probability
  double clamp_min = 0.12;          ///< sensor_model/min clamping probability
  double clamp_max = 0.97;          ///< sensor_model/max clamping probability
  double occupancy_min_z = 0.10;    ///< lowest voxel centre projected [m] (above the floor)
  double occupancy_max_z = 1.50;    ///< highest voxel centre projected [m] (robot height)
  int pixel_stride = 8;             ///< use every n-th pixel along rows and columns
  bool no_return_clears = true;     ///< +inf or beyond-max_range depth: free up to max_range
  bool nan_is_no_return = false;    ///< treat NaN depth as "no return" too (else dropped)
  /// sensor_model/invalid_guard_range: a sampled pixel without a valid reading (NaN, zero,
  /// closer than min_range) may look at a surface too near to measure. The voxels along its
  /// ray up to this distance [m] from the camera are not cleared by the frame's other rays
  /// (which graze them); they keep their state. 0: off (octomap_server). Default: a
  /// Kinect-class camera's minimum range.
  double invalid_guard_range = 0.5;
  /// sensor_model/guard_frustum_edge: the rays of the first and last sampled column are
  /// guarded the same way up to invalid_guard_range: a voxel the image's side edge cuts
  /// through may hold a surface just outside the image (a post beside the robot), which the
  /// rays through its part inside the image would clear. (Not the top and bottom rows: they
  /// cut the same voxels ahead of a standing robot whatever its yaw, which then stay unknown.)
  bool guard_frustum_edge = true;
  /// sensor_model/guard_frustum_edge_from: ... from this distance on [m] (nearer is the
  /// robot itself: the footprint's radius for a camera above the base's centre).
  double guard_frustum_edge_from = 0.25;
  bool discretize = false;          ///< merge endpoints in one voxel before ray casting
  bool reference_insert = false;    ///< use octomap's own insertPointCloud (slower, same map)
  /// Keep only the voxels of the projected band (one voxel margin) in the tree: the grid is
  /// the same, the floor, the ceiling and the space above the robot are not stored.
  bool band_only = true;
  /// Fixed grid bounds [m] (map frame); all zero: the grid grows with the map.
  double bound_min_x = 0.0, bound_min_y = 0.0, bound_max_x = 0.0, bound_max_y = 0.0;
  double grow_margin = 2.0;         ///< extra room added on each growth [m]

  /// Throws std::invalid_argument naming the first bad value.
  void validate() const;
  /// True when the bound_* parameters fix the grid.
  bool bounded() const { return bound_max_x > bound_min_x && bound_max_y > bound_min_y; }
};

/// Pinhole intrinsics [px] (sensor_msgs/CameraInfo K, no distortion: rectified depth).
struct PinholeIntrinsics {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
};

/// What one insertion did.
struct InsertResult {
  CellBox changed;        ///< the cells whose value changed (grid coordinates after any growth)
  bool resized = false;   ///< the grid grew: its origin/size changed, republish it whole
  long points_hit = 0;    ///< rays that ended on a return inside max_range
  long rays_free = 0;     ///< rays without a return, cleared up to max_range
  long points_dropped = 0;///< sampled pixels dropped (NaN, -inf, <= 0, closer than min_range)
  long rays_guarded = 0;  ///< rays whose near part guarded voxels (dropped pixels, the image's edge)
  long voxels_changed = 0;///< leaf voxels created or changed occupied/free state
  double update_ms = 0.0; ///< time spent ray casting and updating the tree [ms]
  double project_ms = 0.0;///< time spent on the incremental 2-D projection [ms]
};

/// Depth frames -> octomap::OcTree -> incrementally projected 2-D grid.
class OctoMapper {
 public:
  explicit OctoMapper(const OctoMapperParams& params = OctoMapperParams());
  ~OctoMapper();
  OctoMapper(const OctoMapper&) = delete;
  OctoMapper& operator=(const OctoMapper&) = delete;

  /// Inserts a depth image (row-major float metres, row_stride floats between rows)
  /// seen with intrinsics K from camera pose T_map_camera (optical frame: z forward,
  /// x right, y down). Bad pixels are dropped; a bad K, pose or size throws
  /// std::invalid_argument before anything changes.
  InsertResult insertDepth(const float* depth_m, int width, int height, long row_stride,
                           const PinholeIntrinsics& K, const Eigen::Isometry3d& T_map_camera);

  /// Inserts points already in map with the sensor at origin_map (ray casting, max_range).
  InsertResult insertPoints(const std::vector<Eigen::Vector3d>& p_map,
                            const Eigen::Vector3d& origin_map);

  /// The incrementally maintained grid.
  const Grid2D& grid() const { return grid_; }
  /// A fresh projection of the whole tree onto the current grid geometry.
  Grid2D projectFull() const;
  /// Forgets everything (empty tree, empty or all-unknown grid).
  void reset();

  /// octomap_server's clear_bbx: every leaf voxel inside the axis-aligned box [min, max]
  /// (map frame [m]) is set free at the clamping minimum (unknown space stays unknown),
  /// and the projection is rebuilt. Returns the number of leaves changed.
  long clearBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max);

  const OctoMapperParams& params() const { return params_; }
  const octomap::OcTree& tree() const { return *tree_; }
  /// Number of leaf nodes in the tree.
  size_t numLeaves() const;
  /// Occupancy probability of the voxel holding a map point; -1 when unknown.
  double occupancyAt(double x, double y, double z) const;
  /// Writes the tree as an OctoMap binary file (.bt, readable by octovis).
  bool writeBinary(const std::string& path) const;
  /// Writes the whole tree with its log-odds (.ot): what read() restores.
  bool write(const std::string& path) const;
  /// Replaces the map by a tree written with write() (same resolution): the tree, the
  /// grid and the incremental projection's counts as if its frames had been inserted
  /// here. False (the map unchanged) when the file cannot be read as an OcTree of this
  /// resolution.
  bool read(const std::string& path);

 private:
  InsertResult integrate(const void* cloud, const void* guard, const Eigen::Vector3d& origin_map);
  void ensureGridCovers(int kx0, int ky0, int kx1, int ky1, InsertResult& r);
  void useTree(std::unique_ptr<octomap::OcTree> tree);  // with this mapper's sensor model
  void clearProjection();                                // empty (or bounded, unknown) grid
  void initBoundedGrid();
  void rebuildProjection();                              // the grid and counts from the tree

  struct Workspace;  // per-insertion scratch: flat key sets, the key ray
  void rayCastUpdate(const void* cloud, const void* guard, const Eigen::Vector3d& origin_map);
  bool clampedFree(const void* key) const;
  void setClampedFree(const void* key, bool on);

  OctoMapperParams params_;
  std::unique_ptr<Workspace> ws_;
  std::vector<uint64_t> clamped_free_;  // 2 words (128 z keys from key_cache_z0_) per grid cell
  int key_cache_z0_ = 0;
  std::unique_ptr<octomap::OcTree> tree_;
  Grid2D grid_;
  int key_x0_ = 0, key_y0_ = 0;         // octree key of grid cell (0, 0)
  int key_z_min_ = 0, key_z_max_ = -1;  // band of projected voxel keys
  std::vector<int32_t> known_count_, occupied_count_;  // per grid cell, voxels in the band
};

}  // namespace placard_discovery
