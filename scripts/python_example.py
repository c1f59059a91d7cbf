#!/usr/bin/python3
"""lidarmesh from Python, notebook style: simulate a city drive, register it frame by frame,
evaluate it and plot the trajectory (top view) against the ground truth.

    PYTHONPATH=build/python scripts/python_example.py --out results/python_example
        [--lidarmesh build/pipelines/lidarmesh] [--frames 30] [--config configs/frame_to_map.yaml]

Writes OUT/data (the simulated KITTI sequence), OUT/trajectory.png and OUT/metrics.json.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

import lidarmesh
from plot_common import fail, pyplot

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")

# %% Arguments: where the CLI is (it simulates the data), how many frames, which pipeline.
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", required=True)
parser.add_argument("--lidarmesh", default=os.path.join(ROOT, "build", "pipelines", "lidarmesh"))
parser.add_argument("--frames", type=int, default=30)
parser.add_argument("--config", default=os.path.join(ROOT, "configs", "frame_to_map.yaml"))
args = parser.parse_args()
if not os.access(args.lidarmesh, os.X_OK):
    fail(f"{args.lidarmesh}: no lidarmesh executable (build it, or give --lidarmesh)")

# %% A simulated sequence with ground truth, in the KITTI layout.
data = os.path.join(args.out, "data")
subprocess.run([args.lidarmesh, "simulate", "--world", "city", "--frames", str(args.frames),
                "--seed", "1", "--no-ground-truth", "--out", data], check=True,
               stdout=subprocess.DEVNULL)
sequence = lidarmesh.KittiSequence(data, "00")

# %% Odometry, one frame at a time: each call returns the frame's 4 x 4 pose.
try:
    pipeline = lidarmesh.Pipeline(args.config)
except lidarmesh.ConfigError as e:
    fail(f"configuration error: {e}")
for i, (points, truth) in enumerate(sequence):
    pose = pipeline.register_frame(points, times=sequence.times(i))
    if sys.stdout.isatty():
        print(f"\rframe {i + 1}/{len(sequence)}: x {pose[0, 3]:7.2f} m", end="", flush=True)
print(f"{len(sequence)} frames registered")

# %% The figures of `lidarmesh evaluate odometry --json`, and the time per stage.
metrics = lidarmesh.evaluate_odometry(pipeline.poses, sequence.ground_truth)
print(f"ATE {metrics['ate_rmse_m']:.4f} m, RPE {metrics['rpe_t_mean_m']:.4f} m a frame, "
      f"over {metrics['path_length_m']:.1f} m")
for stage, seconds in pipeline.timings.items():
    print(f"  {stage:13s} {1000 * np.median(seconds):7.1f} ms median")
with open(os.path.join(args.out, "metrics.json"), "w") as f:
    json.dump(metrics, f, indent=2)

# %% Top view of the estimate against the ground truth.
plt = pyplot()
fig, ax = plt.subplots(figsize=(6, 5))
truth = sequence.ground_truth[:, :3, 3]
estimate = pipeline.poses[:, :3, 3]
ax.plot(truth[:, 0], truth[:, 1], "k--", label="ground truth")
ax.plot(estimate[:, 0], estimate[:, 1], "C0", label=f"{os.path.basename(args.config)} "
        f"(ATE {100 * metrics['ate_rmse_m']:.1f} cm)")
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
ax.set_aspect("equal", adjustable="datalim")
ax.legend()
ax.set_title(f"lidarmesh from Python: {len(sequence)} simulated city frames")
png = os.path.join(args.out, "trajectory.png")
fig.savefig(png, dpi=100, bbox_inches="tight")
print(f"wrote {png}")
sys.exit(0)
