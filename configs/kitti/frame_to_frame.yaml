# Frame-to-frame ICP for KITTI's Velodyne scans, which come without per-point times: deskewed
# with times from each point's azimuth (the sweep starts and ends behind the car), the poses
# referring to the middle of the sweep as in KISS-ICP.
base: ../frame_to_frame.yaml
preprocess: {deskew: azimuth, deskew_reference: 0.5, sweep_period: 0.1}
