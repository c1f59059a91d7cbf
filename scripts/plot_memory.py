#!/usr/bin/python3
"""Map memory over frames (PUMA's Fig. 4), as a PNG.

Each RUN is a `lidarmesh run` folder (its memory.csv) or a memory.csv itself; the curve is
the map_bytes column, the bytes of the map as stored, in MB (10^6 bytes). The label defaults
to the run folder's name.

    scripts/plot_memory.py results/puma results/tsdf results/surfel --out memory.png --log
    scripts/plot_memory.py results/puma --parts --out puma_memory.png   # and its parts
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
    parser.add_argument("--title", help="figure title")
    parser.add_argument("--out", required=True, metavar="PNG", help="output image")
    args = parser.parse_args()
    if args.label and len(args.label) != len(args.runs):
        fail(f"{len(args.label)} --label for {len(args.runs)} runs; give one label per run")

    runs = [(read_memory(memory_file(run)),
             args.label[i] if args.label else default_label(memory_file(run)))
            for i, run in enumerate(args.runs)]

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 4.8), dpi=120)
    for columns, label in runs:
        line, = ax.plot(columns["frame"], [b / 1e6 for b in columns["map_bytes"]], lw=2,
                        label=f"{label} ({columns['map_bytes'][-1] / 1e6:.1f} MB at the end)")
        if args.parts:
            parts = [n for n in columns if n not in ("frame", "map_bytes", "map")]
            for part, style in zip(parts, ["--", ":", "-.", (0, (5, 1, 1, 1)), (0, (1, 3))] * 9):
                if any(columns[part]):
                    ax.plot(columns["frame"], [b / 1e6 for b in columns[part]], ls=style, lw=1.2,
                            color=line.get_color(), label=f"{label}: {part}")
    if args.log:
        from matplotlib.ticker import FuncFormatter
        ax.set_yscale("log", nonpositive="mask")  # a 0 B frame is not drawn
        ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))  # 10, not 10^1
        ax.yaxis.set_minor_formatter(FuncFormatter(  # and 2, 3, 5 times that
            lambda v, _: f"{v:g}" if f"{v:.0e}"[0] in "235" else ""))
    else:
        ax.set_ylim(bottom=0)
    ax.set_xlabel("frame")
    ax.set_ylabel("map memory [MB]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(args.title or "map memory over frames")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
