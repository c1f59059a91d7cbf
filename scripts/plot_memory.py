#!/usr/bin/python3
"""Map memory over frames (PUMA's Fig. 4), as a PNG.

Each RUN is a `lidarmesh run` folder (its memory.csv) or a memory.csv itself; the curve is
the map_bytes column, the bytes of the map as stored, in MB (10^6 bytes). The label defaults
to the run folder's name.

    scripts/plot_memory.py results/puma results/tsdf results/surfel --out memory.png --log
    scripts/plot_memory.py results/puma --parts --out puma_memory.png   # and its parts
    scripts/plot_memory.py results/puma results/rt --km --rss --out per_km.png

--km puts the distance driven on the x axis (from the run's poses.txt, the poses the map was
built at), so drives of different lengths compare per km, and labels each curve with its
growth over the second half of the drive (MB/km); --rss adds the process's resident
set (memory.csv's process_rss), what a machine must hold.
"""
import argparse
import csv
import os
import sys

from plot_common import fail, pyplot


def memory_file(path):
    return os.path.join(path, "memory.csv") if os.path.isdir(path) else path


def read_memory(path):
    """{column: [values]} of a memory.csv (frame, map_bytes, then the map's parts)."""
    if not os.path.isfile(path):
        fail(f"{path}: no such memory file (memory.csv of a lidarmesh run)")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows or rows[0][:2] != ["frame", "map_bytes"]:
        fail(f"{path}: expected a header starting 'frame,map_bytes'")
    header, columns = rows[0], {name: [] for name in rows[0]}
    for number, row in enumerate(rows[1:], 2):
        if len(row) != len(header):
            fail(f"{path}:{number}: {len(row)} values for the {len(header)} columns")
        try:
            for name, value in zip(header, row):
                columns[name].append(float(value))
        except ValueError:
            fail(f"{path}:{number}: not a number in {row}")
    if not columns["frame"]:
        fail(f"{path}: no frames")
    return columns


def path_km(run):
    """Distance driven after each frame [km], from the run folder's poses.txt (KITTI rows)."""
    poses = os.path.join(run, "poses.txt") if os.path.isdir(run) else os.path.join(
        os.path.dirname(run), "poses.txt")
    if not os.path.isfile(poses):
        fail(f"{poses}: no poses to measure the path with (--km needs a run folder)")
    km, last = [], None
    with open(poses) as f:
        for number, line in enumerate(f, 1):
            values = line.split()
            if len(values) != 12:
                fail(f"{poses}:{number}: {len(values)} values; a KITTI pose row has 12")
            xyz = (float(values[3]), float(values[7]), float(values[11]))
            step = 0.0 if last is None else sum((a - b) ** 2 for a, b in zip(xyz, last)) ** 0.5
            km.append((km[-1] if km else 0.0) + step / 1e3)
            last = xyz
    return km


def default_label(path):
    path = os.path.abspath(path)
    return os.path.basename(path if os.path.isdir(path) else os.path.dirname(path))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("runs", nargs="+", metavar="RUN", help="run folders or memory.csv files")
    parser.add_argument("--label", nargs="+", help="one legend label per RUN")
    parser.add_argument("--log", action="store_true", help="logarithmic memory axis")
    parser.add_argument("--parts", action="store_true",
                        help="also draw each part of the map (memory.csv's other columns)")
    parser.add_argument("--km", action="store_true", help="distance driven on the x axis")
    parser.add_argument("--rss", action="store_true",
                        help="also draw the process's resident set (process_rss)")
    parser.add_argument("--title", help="figure title")
    parser.add_argument("--out", required=True, metavar="PNG", help="output image")
    args = parser.parse_args()
    if args.label and len(args.label) != len(args.runs):
        fail(f"{len(args.label)} --label for {len(args.runs)} runs; give one label per run")

    runs = [(read_memory(memory_file(run)),
             args.label[i] if args.label else default_label(memory_file(run)), run)
            for i, run in enumerate(args.runs)]

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 4.8), dpi=120)
    for columns, label, run in runs:
        x = columns["frame"]
        if args.km:
            km = path_km(run)
            if len(km) < len(x):
                fail(f"{run}: {len(km)} poses for {len(x)} frames of memory.csv")
            x = [km[int(f) - int(columns["frame"][0])] for f in columns["frame"]]
        end = columns["map_bytes"][-1] / 1e6
        # Growth over the second half of the drive: a map bounded by what is near the sensor
        # stays near 0 however long it is, one that keeps the drive does not.
        half = len(x) // 2
        per_km = ""
        if args.km and x[-1] > x[half]:
            growth = (columns["map_bytes"][-1] - columns["map_bytes"][half]) / 1e6
            per_km = f", {growth / (x[-1] - x[half]):+.0f} MB/km over the second half"
        line, = ax.plot(x, [b / 1e6 for b in columns["map_bytes"]], lw=2,
                        label=f"{label} ({end:.1f} MB at the end{per_km})")
        if args.parts:
            parts = [n for n in columns if n not in ("frame", "map_bytes", "map", "process_rss")]
            for part, style in zip(parts, ["--", ":", "-.", (0, (5, 1, 1, 1)), (0, (1, 3))] * 9):
                if any(columns[part]):
                    ax.plot(x, [b / 1e6 for b in columns[part]], ls=style, lw=1.2,
                            color=line.get_color(), label=f"{label}: {part}")
        if args.rss and "process_rss" in columns:
            ax.plot(x, [b / 1e6 for b in columns["process_rss"]], ls=(0, (1, 1)), lw=1.5,
                    color=line.get_color(),
                    label=f"{label}: process ({max(columns['process_rss']) / 1e6:.0f} MB peak)")
    if args.log:
        from matplotlib.ticker import FuncFormatter
        ax.set_yscale("log", nonpositive="mask")  # a 0 B frame is not drawn
        ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))  # 10, not 10^1
        ax.yaxis.set_minor_formatter(FuncFormatter(  # and 2, 3, 5 times that
            lambda v, _: f"{v:g}" if f"{v:.0e}"[0] in "235" else ""))
    else:
        ax.set_ylim(bottom=0)
    ax.set_xlabel("distance driven [km]" if args.km else "frame")
    ax.set_ylabel("map memory [MB]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(args.title or "map memory over frames")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
