# ../../../baselines/icp_frame_to_map.yaml on the CI experiments' 16-beam sensor.
base: ../../../baselines/icp_frame_to_map.yaml
normals: {width: 500, height: 16}   # the 16-beam CI sensor, 500 firings a turn
tracking: {min_correspondences: 500}
