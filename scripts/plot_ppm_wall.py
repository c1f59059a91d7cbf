#!/usr/bin/python3
"""The PPM wall curve (Cahier et al. 2011, Fig. 3): plane-fit RMS and correlation per frame,
the PPM's vertices against the raw triangulation of each frame, as a PNG.

RUN is a `lidarmesh run` folder of a `map: {type: ppm}` run (its map_stats.csv) or that CSV:
plane_rms_m and plane_correlation are the fit of the PPM's vertices after the frame,
raw_plane_rms_m and raw_plane_correlation that of the frame's own triangulation.

    lidarmesh simulate --config configs/sim/wall.yaml --out data/wall
    lidarmesh run --config PPM.yaml --data data/wall --sequence 00 --out results/ppm_wall
    scripts/plot_ppm_wall.py results/ppm_wall --out ppm_wall.png

with a pipeline YAML whose map is the PPM, e.g. PPM.yaml:
    preprocess: {min_range: 0.1, max_range: 5.0}
    normals: {type: pca}
    registration: {association: {type: ray_cast}}
    bootstrap: {scans: 1}
    map: {type: ppm}
"""
import argparse
import csv
import os
import sys

from plot_common import fail, pyplot


COLUMNS = ["frame", "plane_rms_m", "plane_correlation", "raw_plane_rms_m",
           "raw_plane_correlation"]


def read_stats(path):
    if not os.path.isfile(path):
        fail(f"{path}: no such file (map_stats.csv of a lidarmesh run with map: {{type: ppm}})")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            fail(f"{path}: no column {', '.join(missing)}; the plane fit is written by "
                 "map: {type: ppm}")
        columns = {c: [] for c in COLUMNS}
        for number, row in enumerate(reader, 2):
            try:
                for c in COLUMNS:
                    columns[c].append(float(row[c]))
            except (TypeError, ValueError):
                fail(f"{path}:{number}: not a number in {[row.get(c) for c in COLUMNS]}")
    if not columns["frame"]:
        fail(f"{path}: no frames")
    return columns


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("run", metavar="RUN", help="run folder or its map_stats.csv")
    parser.add_argument("--logx", action="store_true", help="logarithmic frame axis")
    parser.add_argument("--title", help="figure title")
    parser.add_argument("--out", required=True, metavar="PNG", help="output image")
    args = parser.parse_args()
    path = os.path.join(args.run, "map_stats.csv") if os.path.isdir(args.run) else args.run
    s = read_stats(path)

    frames = [f + 1 for f in s["frame"]]  # frames integrated: frame 0 is the first
    plt = pyplot()
    fig, (ax_rms, ax_r) = plt.subplots(1, 2, figsize=(11, 4.3), dpi=120)
    panels = ((ax_rms, "plane_rms_m", 1e3, "plane-fit RMS [mm]", "{:.1f} mm"),
              (ax_r, "plane_correlation", 1.0, "correlation", "{:.3f}"))
    for ax, key, scale, unit, fmt in panels:
        ppm = [v * scale for v in s[key]]
        raw = [v * scale for v in s["raw_" + key]]
        ax.plot(frames, ppm, lw=2, color="tab:blue",
                label=f"PPM mesh ({fmt.format(ppm[0])} -> {fmt.format(ppm[-1])})")
        ax.plot(frames, raw, lw=1.2, color="tab:gray", ls="--",
                label=f"raw triangulation of the frame ({fmt.format(raw[-1])})")
        ax.set_xlabel("frames integrated")
        ax.set_ylabel(unit)
        if args.logx:
            ax.set_xscale("log")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    ax_rms.set_ylim(bottom=0)
    fig.suptitle(args.title or f"PPM wall: plane fit of the mesh per frame ({len(frames)} frames)")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
