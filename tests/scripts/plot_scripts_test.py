#!/usr/bin/python3
"""ctest plot_scripts: every plotting script in scripts/ turns real lidarmesh outputs into a
PNG that is valid and not blank, and a missing or malformed input exits 1 naming the file.

Data: a 6-frame simulated city drive run with frame-to-map and frame-to-frame ICP (poses,
memory.csv), a 4-frame ToF wall run with map: {type: ppm} (map_stats.csv with the plane fit,
mesh.ply, ground_truth.ply), and a synthetic 1 km loop with a known drift, so that the KITTI
segments of plot_errors.py exist (the short drive has none, which the figure must say).

    plot_scripts_test.py --lidarmesh BUILD/pipelines/lidarmesh --work DIR
"""
import argparse
import concurrent.futures
import importlib.util
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

import numpy as np

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print(f"FAILED: {message}")


def run(command, expect=0):
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True)
    if result.returncode != expect:
        raise SystemExit(f"{' '.join(map(str, command))}\nexit {result.returncode}, expected "
                         f"{expect}\n{result.stdout}\n{result.stderr}")
    return result


def script(name, *args, expect=0):
    return run([sys.executable, os.path.join(SCRIPTS, name), *args], expect=expect)


def png_size(path):
    """(width, height) of a PNG whose chunks are complete and CRC-correct, else None."""
    with open(path, "rb") as f:
        data = f.read()
    if not data.startswith(PNG_SIGNATURE):
        return None
    pos, size, chunks = 8, None, []
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        crc = data[pos + 8 + length:pos + 12 + length]
        if len(body) != length or len(crc) != 4 or \
                struct.unpack(">I", crc)[0] != zlib.crc32(kind + body):
            return None
        if kind == b"IHDR":
            size = struct.unpack(">II", body[:8])
        chunks.append(kind)
        pos += 12 + length
    return size if chunks and chunks[0] == b"IHDR" and chunks[-1] == b"IEND" else None


def check_png(path, what):
    """A valid PNG of a plausible figure size with something drawn on it."""
    if not os.path.isfile(path):
        check(False, f"{what}: {path} was not written")
        return
    size = png_size(path)
    check(size is not None, f"{what}: {path} is not a valid PNG")
    if size is None:
        return
    width, height = size
    check(400 <= width <= 5000 and 300 <= height <= 5000,
          f"{what}: {path} is {width} x {height} px, expected a figure of 400-5000 x 300-5000")
    import matplotlib.image
    pixels = matplotlib.image.imread(path)[..., :3]
    drawn = (pixels.min(axis=2) < 0.9).mean()  # not white
    check(drawn > 0.01, f"{what}: {path} is blank ({100 * drawn:.2f} % of pixels drawn)")


def write_loop(folder):
    """A 1 km circle, 1200 poses, and an estimate 1 % too long that turns 0.0002 rad a frame
    too much: r_err = 0.0002 rad / 0.84 m a frame = 1.37 deg / 100 m at every length."""
    os.makedirs(folder, exist_ok=True)
    gt, est = [], []
    for i in range(1200):
        a = 2 * np.pi * i / 1200
        p = np.array([160 * np.sin(a), 160 - 160 * np.cos(a), 0.0])
        for rows, angle, position in ((gt, a, p), (est, a + 0.0002 * i, 1.01 * p)):
            c, s = np.cos(angle), np.sin(angle)
            rows.append(np.c_[[[c, -s, 0], [s, c, 0], [0, 0, 1]], position].ravel())
    np.savetxt(os.path.join(folder, "ground_truth.txt"), gt, fmt="%.6f")
    np.savetxt(os.path.join(folder, "poses.txt"), est, fmt="%.6f")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--lidarmesh", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    lm, work = args.lidarmesh, args.work
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    j = lambda *p: os.path.join(work, *p)  # noqa: E731
    configs = os.path.join(SCRIPTS, "..", "configs")

    # Data, the city and the wall side by side: a short drive with two odometry runs; a ToF
    # wall with the PPM; a long loop.
    def city():
        run([lm, "simulate", "--world", "city", "--frames", 6, "--gt-spacing", 0.5, "--out",
             j("city")])
        for name, config in (("f2m", "frame_to_map.yaml"), ("f2f", "frame_to_frame.yaml")):
            run([lm, "run", "--config", os.path.join(configs, config), "--data", j("city"),
                 "--sequence", "00", "--out", j(name)])

    def wall():
        run([lm, "simulate", "--config", os.path.join(configs, "sim", "wall.yaml"), "--frames",
             4, "--out", j("wall")])
        with open(j("ppm.yaml"), "w") as f:
            f.write("preprocess: {min_range: 0.1, max_range: 5.0}\nnormals: {type: pca}\n"
                    "registration: {association: {type: ray_cast}}\nbootstrap: {scans: 1}\n"
                    "map: {type: ppm}\n")
        run([lm, "run", "--config", j("ppm.yaml"), "--data", j("wall"), "--sequence", "00",
             "--out", j("ppm")])
        run([lm, "evaluate", "map", "--gt", j("wall", "ground_truth.ply"), "--mesh",
             j("ppm", "mesh.ply"), "--resolution", 0, "--samples", 1000000, "--json",
             j("map.json")])

    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        for job in [pool.submit(city), pool.submit(wall)]:
            job.result()
    write_loop(j("loop"))

    run([lm, "evaluate", "odometry", "--est", j("loop", "poses.txt"), "--gt",
         j("loop", "ground_truth.txt"), "--json", j("loop.json")])
    with open(j("loop.json")) as f:
        per_length = json.load(f)["kitti_per_length"]
    check(len(per_length) == 8 and all(abs(r["r_err_deg_per_100m"] - 1.37) < 0.02
                                       for r in per_length),
          f"the loop's r_err is not 1.37 deg/100 m at the 8 lengths: {per_length}")
    # An experiment folder as `lidarmesh experiment` lays it out.
    os.makedirs(j("exp", "city"))
    runs = []
    for variant in ("f2m", "f2f"):
        os.symlink(j(variant), j("exp", "city", variant))
        runs.append({"dataset": "city", "dir": f"city/{variant}", "variant": variant})
    with open(j("exp", "summary.json"), "w") as f:
        json.dump({"experiment": "plots", "runs": runs}, f)
    missing = j("missing.txt")
    with open(j("bad_poses.txt"), "w") as f:
        f.write("1 0 0 0 1\n")
    with open(j("bad.ply"), "wb") as f:
        f.write(b"not a ply\n")

    # Each script writes its figure: (script, arguments, the PNGs it must write).
    figures = [
        ("plot_trajectory.py", ["--est", j("f2m"), j("f2f"), "--label", "F2M", "F2F", "--out",
                                j("trajectory.png")], [j("trajectory.png")]),
        ("plot_errors.py", ["--lidarmesh", lm, "--est", j("loop"), "--out", j("errors.png")],
         [j("errors.png")]),
        ("plot_errors.py", ["--lidarmesh", lm, "--est", j("f2m"), "--out", j("errors_short.png")],
         [j("errors_short.png")]),
        ("plot_errors.py", ["--json", j("loop.json"), "--label", "drift", "--out",
                            j("errors_json.png")], [j("errors_json.png")]),
        ("plot_memory.py", [j("f2m"), j("ppm", "memory.csv"), "--log", "--out", j("memory.png")],
         [j("memory.png")]),
        ("plot_ppm_wall.py", [j("ppm"), "--out", j("ppm_wall.png")], [j("ppm_wall.png")]),
        ("render_mesh_errors.py", ["--mesh", j("ppm", "mesh.ply"), "--gt",
                                   j("wall", "ground_truth.ply"), "--azimuth", "0", "--elevation",
                                   "0", "--size", "600", "--out", j("mesh_errors.png")],
         [j("mesh_errors.png")]),
        ("plot_experiment.py", [j("exp"), "--lidarmesh", lm],
         [j("exp", "plots", "city_trajectory.png"), j("exp", "plots", "city_memory.png")]),
        ("plot_memory.py", [j("f2m"), j("ppm"), "--km", "--rss", "--parts", "--out",
                            j("memory_km.png")], [j("memory_km.png")]),
    ]
    # Bad input: exit 1, naming the file: (script, arguments, what the message must name).
    errors = [
        ("plot_trajectory.py", ["--est", missing, "--out", j("x.png")], missing),
        ("plot_trajectory.py", ["--est", j("bad_poses.txt"), "--gt", j("bad_poses.txt"), "--out",
                                j("x.png")], j("bad_poses.txt") + ":1"),
        ("plot_errors.py", ["--lidarmesh", lm, "--est", missing, "--out", j("x.png")], missing),
        ("plot_errors.py", ["--json", j("bad_poses.txt"), "--out", j("x.png")],
         j("bad_poses.txt")),
        ("plot_memory.py", [missing, "--out", j("x.png")], missing),
        ("plot_memory.py", [j("bad_poses.txt"), "--out", j("x.png")], j("bad_poses.txt")),
        ("plot_ppm_wall.py", [j("f2m"), "--out", j("x.png")], j("f2m", "map_stats.csv")),
        ("render_mesh_errors.py", ["--mesh", missing, "--gt", j("wall", "ground_truth.ply"),
                                   "--out", j("x.png")], missing),
        ("render_mesh_errors.py", ["--mesh", j("bad.ply"), "--gt", j("wall", "ground_truth.ply"),
                                   "--out", j("x.png")], j("bad.ply")),
        ("plot_experiment.py", [j("f2m")], j("f2m", "summary.json")),
    ]
    # The views are oriented as documented: top = x right, y up; --azimuth 0 --elevation 0 =
    # looking along +x (the wall), z up, +y on the left.
    sys.dont_write_bytecode = True  # no __pycache__ in the source tree
    sys.path.insert(0, SCRIPTS)  # as when the script runs: its own folder first (plot_common)
    spec = importlib.util.spec_from_file_location(
        "render_mesh_errors", os.path.join(SCRIPTS, "render_mesh_errors.py"))
    render = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(render)
    check(np.allclose(render.view_rotation(90, 90), np.eye(3)),
          f"the top view is not x right, y up: {render.view_rotation(90, 90)}")
    check(np.allclose(render.view_rotation(0, 0), [[0, -1, 0], [0, 0, 1], [-1, 0, 0]]),
          f"the front view is not along +x with z up: {render.view_rotation(0, 0)}")

    # The scripts are single-threaded: run them side by side.
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        done = list(pool.map(lambda f: script(f[0], *f[1]), figures))
        failed = list(pool.map(lambda e: script(e[0], *e[1], expect=1), errors))
    for (name, _, pngs), result in zip(figures, done):
        for png in pngs:
            check_png(png, name)
    check("no 100-800 m segment" in done[2].stderr,
          f"plot_errors.py on a 6-frame run does not say that no segment fits: {done[2].stderr}")
    # The rendered share of ground truth beyond 3 cm (exact point-triangle distances) agrees
    # with `lidarmesh evaluate map` against 10^6 samples (1 mm apart on the 1 m^2 wall),
    # which can only be higher, by a few points at most.
    with open(j("map.json")) as f:
        sampled = json.load(f)["far_percent"]
    share = re.search(r": ([0-9.]+) % of [0-9]+ ground-truth points farther than 0.03 m",
                      done[6].stdout)
    check(share and sampled - 0.5 <= float(share.group(1)) <= sampled + 0.01,
          f"render_mesh_errors.py: '{done[6].stdout.strip()}', evaluate map: {sampled:.2f} %")
    for (name, args_, culprit), result in zip(errors, failed):
        check(culprit in result.stderr, f"{name} {' '.join(args_)}: the error does not name "
                                        f"{culprit}: {result.stderr.strip()}")
    check(not os.path.exists(j("x.png")), "a script wrote a PNG for bad input")

    if failures:
        sys.exit(f"{len(failures)} checks failed")
    print("all plot scripts wrote valid PNGs and rejected bad input")


if __name__ == "__main__":
    main()
