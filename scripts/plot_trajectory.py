#!/usr/bin/python3
"""Top view of estimated trajectories against the ground truth, as a PNG.

Each --est is a pose file (KITTI 3x4 or TUM) or a `lidarmesh run` folder (its poses.txt);
the ground truth defaults to the first run folder's ground_truth.txt. Both are plotted as
they are (lidarmesh writes them relative to the first frame, so they start together); the
legend gives each estimate's end-point error.

    scripts/plot_trajectory.py --est results/f2m results/puma --gt results/f2m/ground_truth.txt \
        --out trajectory.png

lidarmesh writes LiDAR-frame poses (x forward, z up): the top view is x-y. KITTI's own
ground truth (poses/NN.txt) is in the camera frame (y down): use --plane xz.
"""
import argparse
import os
import sys

import numpy as np

from plot_common import fail, pyplot


AXES = {"xy": (0, 1), "xz": (0, 2), "yz": (1, 2)}


def read_positions(path):
    """Positions (N x 3) of a KITTI 3x4 (12 numbers a line) or TUM (t x y z qx qy qz qw) file."""
    if not os.path.isfile(path):
        fail(f"{path}: no such pose file")
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            try:
                values = [float(v) for v in line.replace(",", " ").split()]
            except ValueError:
                fail(f"{path}:{number}: not a number in '{line[:60]}'")
            if len(values) == 12:
                rows.append((values[3], values[7], values[11]))
            elif len(values) == 8:
                rows.append(tuple(values[1:4]))
            else:
                fail(f"{path}:{number}: {len(values)} numbers; a pose is 12 (KITTI 3x4) or 8 (TUM)")
    if not rows:
        fail(f"{path}: no poses")
    return np.array(rows)


def pose_file(path):
    """A pose file, or the poses.txt of a run folder."""
    if os.path.isdir(path):
        return os.path.join(path, "poses.txt")
    return path


def default_label(path):
    path = os.path.normpath(path)
    if os.path.isdir(path):
        return os.path.basename(path)
    if os.path.basename(path) == "poses.txt":
        return os.path.basename(os.path.dirname(os.path.abspath(path)))
    return os.path.splitext(os.path.basename(path))[0]


def default_ground_truth(estimates):
    for e in estimates:
        candidate = os.path.join(e if os.path.isdir(e) else os.path.dirname(e), "ground_truth.txt")
        if os.path.isfile(candidate):
            return candidate
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("--est", nargs="+", required=True, metavar="POSES",
                        help="estimated poses: KITTI 3x4 / TUM files or run folders")
    parser.add_argument("--gt", metavar="POSES",
                        help="ground-truth poses (default: ground_truth.txt of the first run)")
    parser.add_argument("--label", nargs="+", help="one legend label per --est (default: names)")
    parser.add_argument("--plane", choices=sorted(AXES), default="xy",
                        help="the plane of the top view (default xy; KITTI camera frame: xz)")
    parser.add_argument("--title", help="figure title")
    parser.add_argument("--out", required=True, metavar="PNG", help="output image")
    args = parser.parse_args()
    if args.label and len(args.label) != len(args.est):
        fail(f"{len(args.label)} --label for {len(args.est)} --est; give one label per estimate")

    gt_path = args.gt or default_ground_truth(args.est)
    gt = read_positions(gt_path) if gt_path else None
    a, b = AXES[args.plane]
    estimates = []
    for i, e in enumerate(args.est):
        p = read_positions(pose_file(e))
        label = args.label[i] if args.label else default_label(e)
        if gt is not None:
            if len(p) != len(gt):
                fail(f"{pose_file(e)} has {len(p)} poses but {gt_path} has {len(gt)}")
            label += f" (end error {np.linalg.norm(p[-1] - gt[-1]):.2f} m)"
        estimates.append((p, label))

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 6.5), dpi=120)
    if gt is not None:
        ax.plot(gt[:, a], gt[:, b], color="black", lw=2.2, label="ground truth", zorder=1)
        ax.plot(gt[0, a], gt[0, b], "o", color="black", ms=7, label="start", zorder=3)
    for p, label in estimates:
        ax.plot(p[:, a], p[:, b], lw=1.4, ls="--", label=label, zorder=2)
    x, y = args.plane
    ax.set_xlabel(f"{x} [m]")
    ax.set_ylabel(f"{y} [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(args.title or "trajectory, top view")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
