# Real-time frame-to-mesh odometry (../realtime.yaml) with the loop closure of
# frame_to_map.yaml. The odometry runs on its online map as without loop closure (rebuild_map:
# false); at the end the TSDF block mesh is re-fused from every keyframe at its optimised pose
# (rebuild_mesh: true), so mesh.ply follows poses_optimized.txt and a place the drive returns
# to is one surface (see ../README.md, configs/slam/).
base: ../realtime.yaml
loop_closure:
  keyframe_distance: 2.0
  optimize_above: 0.05
  rebuild_map: false
  rebuild_mesh: true
  detector: {type: scan_context, rings: 20, sectors: 60, max_range: 80.0, candidates: 10,
             max_distance: 0.25, exclude_recent: 50}
  verifier: {type: icp, voxel: 0.5, neighbours: 5, max_distance: 2.0, inlier_distance: 0.3,
             min_inlier_ratio: 0.5, max_rmse: 0.1, max_offset: 3.0, max_offset_per_metre: 0.02}
  optimizer: {type: ceres_pose_graph, loop_loss: cauchy, loop_loss_scale: 1.0}
