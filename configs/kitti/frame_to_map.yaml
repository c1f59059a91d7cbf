# Frame-to-map ICP for KITTI's Velodyne scans, deskewed like kitti/frame_to_frame.yaml.
base: ../frame_to_map.yaml
preprocess: {deskew: azimuth, deskew_reference: 0.5, sweep_period: 0.1}
