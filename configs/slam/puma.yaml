# PUMA (../puma.yaml) with the loop closure of frame_to_map.yaml. Only the pose graph is
# corrected (rebuild_map: false): poses_optimized.txt follows the loops, but the local and
# global meshes, the tiles and mesh.ply stay at the online poses, and the odometry continues
# against them (see ../README.md, configs/slam/). Not measured yet.
base: ../puma.yaml
loop_closure:
  keyframe_distance: 2.0
  optimize_above: 0.05
  rebuild_map: false
  detector: {type: scan_context, rings: 20, sectors: 60, max_range: 80.0, candidates: 10,
             max_distance: 0.25, exclude_recent: 50}
  verifier: {type: icp, voxel: 0.5, neighbours: 5, max_distance: 2.0, inlier_distance: 0.3,
             min_inlier_ratio: 0.5, max_rmse: 0.1, max_offset: 3.0, max_offset_per_metre: 0.02}
  optimizer: {type: ceres_pose_graph, loop_loss: cauchy, loop_loss_scale: 1.0}
