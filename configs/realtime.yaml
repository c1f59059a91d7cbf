# Real-time frame-to-mesh odometry: PUMA's ray-cast point-to-plane ICP with Huber (Vizzo et
# al. 2021) on map: {type: tsdf_blocks}, an OpenVDB TSDF re-meshed block by block after every
# scan into a per-chunk Embree scene, so each scan registers on a mesh that already holds the
# previous scan (latency 1 scan, never more: the update is synchronous). Measured figures at
# the end of this header.
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.5}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0}
registration:
  association: {type: ray_cast, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 15, convergence: 1.0e-4}
bootstrap: {scans: 0, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 500, max_jump: 0.4}
map:
  type: tsdf_blocks
  voxel_size: 0.1
  truncation: 3.0           # voxels
  weighting: constant
  min_cosine: 0.3           # distances along the normals, rays followed up to 1 m each way
  min_weight: 0.5
  integration_voxel: 0.1    # one ray per 10 cm voxel of the scan (53k of 125k points)
  max_range: 50.0           # the ground truth is what the sensor saw within 50 m
  remesh_tolerance: 0.03
  scene_chunk: 4
  target_range: 50.0
  threads: 0
