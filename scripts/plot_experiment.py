#!/usr/bin/python3
"""The figures of an experiment's results folder (`lidarmesh experiment` writes
results/NAME/), as PNGs, one set per dataset, all variants in each figure:

  DATASET_trajectory.png   top view of every variant against the ground truth (plot_trajectory.py)
  DATASET_errors.png       KITTI error by segment length (plot_errors.py), when a segment fits
  DATASET_memory.png       map memory over frames, PUMA's Fig. 4 (plot_memory.py)
  DATASET_VARIANT_ppm_wall.png   the PPM plane-fit curve, for PPM runs (plot_ppm_wall.py)
  DATASET_VARIANT_mesh_errors.png  with --meshes: the mesh with the ground truth farther than
                           3 cm highlighted (render_mesh_errors.py; tens of seconds each)

A figure is made when its inputs exist (poses + ground truth, memory.csv, map_stats.csv with
the plane fit, mesh.ply + the dataset's ground-truth cloud).

    scripts/plot_experiment.py results/fig4 [--out results/fig4/plots] [--log] [--meshes]
"""
import argparse
import csv
import json
import os
import subprocess
import sys

from plot_common import fail

HERE = os.path.dirname(os.path.abspath(__file__))


def read_summary(folder):
    path = os.path.join(folder, "summary.json")
    if not os.path.isfile(path):
        fail(f"{path}: no such file; give a folder that `lidarmesh experiment` wrote "
             "(results/NAME)")
    try:
        with open(path) as f:
            summary = json.load(f)
    except json.JSONDecodeError as e:
        fail(f"{path}: not JSON ({e})")
    if not isinstance(summary.get("runs"), list):
        fail(f"{path}: no 'runs' list")
    return summary


def has_columns(path, columns):
    if not os.path.isfile(path):
        return False
    with open(path, newline="") as f:
        header = next(csv.reader(f), [])
    return all(c in header for c in columns)


def kitti_segments(run_dir):
    try:
        with open(os.path.join(run_dir, "run.json")) as f:
            return json.load(f).get("metrics", {}).get("kitti_segments", 0)
    except (OSError, json.JSONDecodeError):
        return 0


def ground_truth_cloud(folder, dataset, run_dir):
    """The ground-truth cloud the experiment evaluated the map against."""
    try:
        with open(os.path.join(run_dir, "map_metrics.json")) as f:
            path = json.load(f).get("ground_truth")
        if path and os.path.isfile(path):
            return path
    except (OSError, json.JSONDecodeError):
        pass
    path = os.path.join(folder, "data", dataset, "ground_truth.ply")
    return path if os.path.isfile(path) else None


def plot(script, args, out, made):
    command = [sys.executable, os.path.join(HERE, script)] + args + ["--out", out]
    result = subprocess.run(command, capture_output=True, text=True)
    sys.stderr.write(result.stderr)
    if result.returncode != 0:
        fail(f"{script} failed (exit {result.returncode}): {' '.join(command)}")
    made.append(out)
    print(f"wrote {out}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("folder", metavar="RESULTS", help="an experiment's folder, results/NAME")
    parser.add_argument("--out", metavar="DIR", help="where the PNGs go (default RESULTS/plots)")
    parser.add_argument("--log", action="store_true", help="logarithmic memory axis")
    parser.add_argument("--meshes", action="store_true",
                        help="also render each mesh against the ground truth (slow)")
    parser.add_argument("--lidarmesh", metavar="BIN", help="lidarmesh executable, for the errors")
    args = parser.parse_args()
    summary = read_summary(args.folder)
    out_dir = args.out or os.path.join(args.folder, "plots")
    os.makedirs(out_dir, exist_ok=True)
    name = summary.get("experiment", os.path.basename(os.path.normpath(args.folder)))

    datasets = {}
    for run in summary["runs"]:
        run_dir = os.path.join(args.folder, run["dir"])
        if not os.path.isdir(run_dir):
            fail(f"{run_dir}: no such run folder (named in {args.folder}/summary.json)")
        datasets.setdefault(run["dataset"], []).append((run["variant"], run_dir))

    made = []
    for dataset, runs in datasets.items():
        prefix = os.path.join(out_dir, dataset)
        with_poses = [(v, d) for v, d in runs if os.path.isfile(os.path.join(d, "poses.txt")) and
                      os.path.isfile(os.path.join(d, "ground_truth.txt"))]
        if with_poses:
            plot("plot_trajectory.py",
                 ["--est"] + [d for _, d in with_poses] + ["--label"] + [v for v, _ in with_poses] +
                 ["--title", f"{name}: {dataset}, trajectories"], prefix + "_trajectory.png", made)
            if any(kitti_segments(d) > 0 for _, d in with_poses):
                extra = ["--lidarmesh", args.lidarmesh] if args.lidarmesh else []
                plot("plot_errors.py",
                     ["--est"] + [d for _, d in with_poses] + ["--label"] +
                     [v for v, _ in with_poses] + extra +
                     ["--title", f"{name}: {dataset}, error by segment length"],
                     prefix + "_errors.png", made)
            else:
                print(f"{dataset}: no 100-800 m segment fits (short sequence): no errors plot; "
                      "see the ATE / RPE in summary.md")
        with_memory = [(v, d) for v, d in runs if os.path.isfile(os.path.join(d, "memory.csv"))]
        if with_memory:
            plot("plot_memory.py",
                 [d for _, d in with_memory] + ["--label"] + [v for v, _ in with_memory] +
                 (["--log"] if args.log else []) +
                 ["--title", f"{name}: {dataset}, map memory"], prefix + "_memory.png", made)
        for variant, run_dir in runs:
            tag = variant.replace(os.sep, "_")
            stats = os.path.join(run_dir, "map_stats.csv")
            if has_columns(stats, ["plane_rms_m", "raw_plane_rms_m"]):
                plot("plot_ppm_wall.py", [stats, "--title", f"{name}: {dataset}, {variant}"],
                     f"{prefix}_{tag}_ppm_wall.png", made)
            mesh = os.path.join(run_dir, "mesh.ply")
            gt = ground_truth_cloud(args.folder, dataset, run_dir)
            if args.meshes and os.path.isfile(mesh) and gt:
                plot("render_mesh_errors.py",
                     ["--mesh", mesh, "--gt", gt, "--title", f"{dataset}, {variant}"],
                     f"{prefix}_{tag}_mesh_errors.png", made)
    if not made:
        fail(f"{args.folder}: no run has poses with ground truth, memory.csv or map_stats.csv")
    print(f"{len(made)} figures in {out_dir}")


if __name__ == "__main__":
    main()
