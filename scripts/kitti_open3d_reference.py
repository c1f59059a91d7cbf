#!/usr/bin/python3
"""Reference frame-to-frame point-to-plane ICP with Open3D on KITTI frames, for the test fixture.

Writes the chained LiDAR-frame poses (KITTI 3x4, first = identity) that lidarmesh's own
frame-to-frame ICP is compared against in tests/integration/kitti_odometry_test.cpp.
Settings fixed by the test's specification: voxel 0.25 m, max correspondence 1 m, Huber 0.5,
constant-velocity initial guess. Run once with Debian's interpreter (python3-open3d):

    /usr/bin/python3 scripts/kitti_open3d_reference.py ../shared/data/hdl64_clip0-7 \
        tests/fixtures/hdl64_clip0-7_open3d_f2f.txt
"""
import sys
from pathlib import Path

import numpy as np
import open3d as o3d

VOXEL = 0.25
MAX_CORRESPONDENCE = 1.0
HUBER = 0.5


def load(path):
    xyz = np.fromfile(path, dtype=np.float32).reshape(-1, 4)[:, :3].astype(np.float64)
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(xyz))
    cloud = cloud.voxel_down_sample(VOXEL)
    cloud.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=1.0, max_nn=20))
    return cloud


def main(sequence_dir, out_path):
    scans = sorted(Path(sequence_dir, "velodyne").glob("*.bin"))
    estimation = o3d.pipelines.registration.TransformationEstimationPointToPlane(
        o3d.pipelines.registration.HuberLoss(k=HUBER))
    criteria = o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=30)
    poses = [np.eye(4)]
    motion = np.eye(4)
    previous = load(scans[0])
    for scan in scans[1:]:
        current = load(scan)
        # current -> previous, started from the last motion (constant velocity).
        result = o3d.pipelines.registration.registration_icp(
            current, previous, MAX_CORRESPONDENCE, motion, estimation, criteria)
        motion = result.transformation
        poses.append(poses[-1] @ motion)
        previous = current
    with open(out_path, "w") as f:
        for T in poses:
            f.write(" ".join(f"{v:.9e}" for v in T[:3, :].reshape(-1)) + "\n")
    steps = [np.linalg.norm((np.linalg.inv(a) @ b)[:3, 3]) for a, b in zip(poses, poses[1:])]
    print(f"wrote {len(poses)} poses to {out_path}; metres per frame: "
          + " ".join(f"{s:.3f}" for s in steps))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
