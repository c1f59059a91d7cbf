#!/usr/bin/python3
"""KITTI translational and rotational error against segment length, as a PNG.

The figures come from `lidarmesh evaluate odometry --json` (the devkit protocol: start frames
every 10, lengths 100-800 m, the segment ends at the first frame strictly beyond the length;
its "kitti_per_length"), so the plot and the tables use one implementation. Each --est is a
pose file or a `lidarmesh run` folder (poses.txt, and ground_truth.txt unless --gt is given);
--json takes files that `evaluate odometry --json` wrote before.

    scripts/plot_errors.py --est results/f2m results/puma --out errors.png
    scripts/plot_errors.py --json f2m.json puma.json --label F2M PUMA --out errors.png

A sequence shorter than 100 m has no segment: the figure then says so (with the path length)
and the script prints a warning; use the ATE / RPE of `evaluate odometry` for such runs.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

from plot_common import fail, pyplot


HERE = os.path.dirname(os.path.abspath(__file__))


def find_lidarmesh(given):
    candidates = [given] if given else [os.environ.get("LIDARMESH"),
                                        os.path.join(HERE, "..", "build", "pipelines", "lidarmesh"),
                                        shutil.which("lidarmesh")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    if given:
        fail(f"{given}: no lidarmesh executable there")
    fail("no lidarmesh executable: build it (build/pipelines/lidarmesh), or pass --lidarmesh "
         "or --json")


def run_files(path, gt):
    """(poses, ground truth) of a pose file or a run folder."""
    poses = os.path.join(path, "poses.txt") if os.path.isdir(path) else path
    if gt is None:
        gt = os.path.join(path if os.path.isdir(path) else os.path.dirname(path),
                          "ground_truth.txt")
    for f, what in ((poses, "pose file"), (gt, "ground-truth pose file (give --gt)")):
        if not os.path.isfile(f):
            fail(f"{f}: no such {what}")
    return poses, gt


def evaluate(lidarmesh, poses, gt, scratch):
    out = os.path.join(scratch, f"{len(os.listdir(scratch))}.json")
    result = subprocess.run([lidarmesh, "evaluate", "odometry", "--est", poses, "--gt", gt,
                             "--json", out], capture_output=True, text=True)
    if result.returncode != 0:
        fail(f"lidarmesh evaluate odometry --est {poses} --gt {gt} failed: "
             f"{(result.stderr or result.stdout).strip()}")
    return read_json(out)


def read_json(path):
    if not os.path.isfile(path):
        fail(f"{path}: no such JSON file")
    try:
        with open(path) as f:
            metrics = json.load(f)
    except json.JSONDecodeError as e:
        fail(f"{path}: not JSON ({e})")
    if "kitti_per_length" not in metrics or "kitti" not in metrics:
        fail(f"{path}: no 'kitti_per_length' / 'kitti'; expected `lidarmesh evaluate odometry "
             "--json` output")
    return metrics


def label_of(path):
    path = os.path.normpath(path)
    if os.path.isdir(path) or os.path.basename(path) == "poses.txt":
        return os.path.basename(path if os.path.isdir(path) else os.path.dirname(
            os.path.abspath(path)))
    return os.path.splitext(os.path.basename(path))[0]


def path_length(metrics):
    if "sequences" in metrics:
        return sum(s.get("path_length_m", 0.0) for s in metrics["sequences"])
    return metrics.get("path_length_m", 0.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--est", nargs="+", metavar="POSES",
                        help="estimated poses (KITTI 3x4 / TUM) or run folders")
    source.add_argument("--json", nargs="+", metavar="JSON",
                        help="`lidarmesh evaluate odometry --json` files")
    parser.add_argument("--gt", nargs="+", metavar="POSES",
                        help="ground truth, one per --est (default: each run's ground_truth.txt)")
    parser.add_argument("--label", nargs="+", help="one legend label per curve")
    parser.add_argument("--lidarmesh", metavar="BIN",
                        help="the lidarmesh executable (default: $LIDARMESH, "
                             "build/pipelines/lidarmesh, PATH)")
    parser.add_argument("--title", help="figure title")
    parser.add_argument("--out", required=True, metavar="PNG", help="output image")
    args = parser.parse_args()
    inputs = args.est or args.json
    if args.gt and (not args.est or len(args.gt) != len(args.est)):
        fail(f"{len(args.gt)} --gt for {len(args.est or [])} --est; give one per estimate")
    if args.label and len(args.label) != len(inputs):
        fail(f"{len(args.label)} --label for {len(inputs)} inputs; give one label per input")

    curves = []
    if args.est:
        lidarmesh = find_lidarmesh(args.lidarmesh)
        with tempfile.TemporaryDirectory() as scratch:
            for i, e in enumerate(args.est):
                poses, gt = run_files(e, args.gt[i] if args.gt else None)
                curves.append(evaluate(lidarmesh, poses, gt, scratch))
    else:
        curves = [read_json(j) for j in args.json]
    labels = args.label or [label_of(p) for p in inputs]

    plt = pyplot()
    fig, (ax_t, ax_r) = plt.subplots(1, 2, figsize=(11, 4.5), dpi=120)
    empty, top = [], {ax_t: 0.0, ax_r: 0.0}
    for metrics, label in zip(curves, labels):
        rows = [r for r in metrics["kitti_per_length"] if r.get("segments", 0) > 0]
        if not rows:
            empty.append(f"{label}: path {path_length(metrics):.1f} m")
            continue
        lengths = [r["length_m"] for r in rows]
        k = metrics["kitti"]
        t = [row["t_err_percent"] for row in rows]
        rot = [row["r_err_deg_per_100m"] for row in rows]
        ax_t.plot(lengths, t, "o-",
                  label=f"{label} (mean {k['t_err_percent']:.2f} %, {k['segments']} segments)")
        ax_r.plot(lengths, rot, "o-",
                  label=f"{label} (mean {k['r_err_deg_per_100m']:.3f} deg/100 m)")
        top[ax_t], top[ax_r] = max(top[ax_t], *t), max(top[ax_r], *rot)
    if empty:
        print(f"{os.path.basename(sys.argv[0])}: warning: no 100-800 m segment (KITTI "
              f"protocol) fits: {'; '.join(empty)}; use ATE / RPE (lidarmesh evaluate odometry)",
              file=sys.stderr)
        note = ("no 100-800 m segment (KITTI protocol) fits:\n" + "\n".join(empty) +
                "\nuse ATE / RPE (lidarmesh evaluate odometry)")
        # Centred on an empty figure, at the bottom beside the curves of other runs.
        y, va = (0.5, "center") if len(empty) == len(curves) else (0.04, "bottom")
        for ax in (ax_t, ax_r):
            ax.text(0.5, y, note, transform=ax.transAxes, ha="center", va=va,
                    fontsize=9, color="firebrick",
                    bbox=dict(boxstyle="round", fc="white", ec="firebrick"))
    for ax, ylabel in ((ax_t, "translational error [%]"),
                       (ax_r, "rotational error [deg / 100 m]")):
        ax.set_xlabel("path length [m]")
        ax.set_ylabel(ylabel)
        ax.set_xlim(50, 850)
        ax.set_xticks(range(100, 801, 100))
        ax.set_ylim(0, 1.15 * top[ax] if top[ax] > 0 else 1.0)
        ax.grid(True, alpha=0.3)
        if len(empty) < len(curves):
            ax.legend(loc="best", fontsize=8)
    fig.suptitle(args.title or "KITTI odometry error by segment length")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
