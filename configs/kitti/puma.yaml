# PUMA on KITTI's Velodyne scans, deskewed like kitti/frame_to_frame.yaml (the reference does
# not deskew: ../puma.yaml is the paper's exact setting).
base: ../puma.yaml
preprocess: {deskew: azimuth, deskew_reference: 0.5, sweep_period: 0.1}
