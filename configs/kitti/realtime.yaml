# Real-time frame-to-mesh odometry for KITTI's Velodyne scans, deskewed like
# kitti/frame_to_map.yaml: times from each point's azimuth, poses at the middle of the sweep.
base: ../realtime.yaml
preprocess: {deskew: azimuth, deskew_reference: 0.5, sweep_period: 0.1}
