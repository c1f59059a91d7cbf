#!/usr/bin/python3
"""ctest resume_after_kill: `lidarmesh run --checkpoint-every K --resume` survives kill -9.

On a short simulated city drive (small scans), for frame-to-map ICP (map: points, saved in
the checkpoint), configs/realtime.yaml (map: tsdf_blocks, rebuilt on resume) and a small PUMA
(map: mesh, rebuilt on resume; bootstrap map: points, saved):

1. A reference run without checkpoints.
2. The same run with checkpoints, SIGKILLed at frames drawn with a seeded random generator
   (the child is killed once poses.txt.partial holds that many frames, i.e. during that
   frame), resumed after each kill with --resume, until it completes.
3. poses.txt, poses_hex.txt, mesh.ply / map.ply, run.json's metrics and the columns of
   timings.csv, map_stats.csv and memory.csv but the timings and process_rss equal the
   reference's, byte for byte.

For frame-to-map also: a run killed half-way through writing its second checkpoint
(LIDARMESH_TEST_KILL_IN_CHECKPOINT=2, a real SIGKILL inside the write) resumes from the first;
--resume is refused, with one clear line, without a checkpoint (exit 2), with another
configuration or frame range (exit 2, naming what differs), and on a truncated checkpoint
(exit 1).

Then an experiment (local backend, --workers 1, checkpoint: {every: 4}) killed with kill -9
while its second run is half done: no run outlives it, the restart reruns only the unfinished
run (resuming it from its checkpoint) and writes the same tables as an uninterrupted run.

    resume_kill_test.py --lidarmesh BUILD/pipelines/lidarmesh --work DIR
"""
import argparse
import csv
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time

SOURCE = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
CONFIGS = os.path.join(SOURCE, "configs")
FRAMES = 20
MESH_FRAMES = 10  # the small PUMA runs on the first frames only: Poisson is its cost
SEED = 18  # the kill frames below follow from it
TIMING = {"registration_ms", "frame_ms", "mean_hz", "wall_time_s"}
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print(f"FAILED: {message}", flush=True)


def run(command, expect=0, env=None, timeout=900):
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True,
                            timeout=timeout, env=env)
    output = result.stdout + result.stderr
    if expect is not None and result.returncode != expect:
        raise SystemExit(f"{' '.join(map(str, command))}\nexit {result.returncode}, expected "
                         f"{expect}\n{output}")
    return result.returncode, output


def lines(path):
    try:
        with open(path, "rb") as f:
            return f.read().count(b"\n")
    except FileNotFoundError:
        return 0


def read(path):
    with open(path, "rb") as f:
        return f.read()


def csv_without(path, drop):
    """The rows of a CSV file without the columns `drop(name)` selects."""
    with open(path) as f:
        rows = list(csv.reader(f))
    keep = [i for i, name in enumerate(rows[0]) if not drop(name)]
    return [[row[i] for i in keep] for row in rows]


def timing_column(name):
    """Columns that time the run, and the process's resident set: they differ run to run."""
    return name in {"read", "preprocess", "normals", "registration", "map", "total",
                    "process_rss"} or name.endswith("_ms") or name.endswith("_s")


def compare_runs(ref, out, label):
    """Everything a run computes, byte for byte; the timing columns aside."""
    for name in ("poses.txt", "poses_hex.txt", "mesh.ply", "map.ply"):
        a, b = os.path.join(ref, name), os.path.join(out, name)
        check(os.path.exists(a) == os.path.exists(b), f"{label}: {name} exists in one run only")
        if os.path.exists(a):
            check(read(a) == read(b), f"{label}: {name} differs from the uninterrupted run's")
    for name in ("timings.csv", "map_stats.csv", "memory.csv"):
        a, b = os.path.join(ref, name), os.path.join(out, name)
        check(os.path.exists(a) == os.path.exists(b), f"{label}: {name} exists in one run only")
        if os.path.exists(a):
            check(csv_without(a, timing_column) == csv_without(b, timing_column),
                  f"{label}: {name} (non-timing columns) differs")
    ja = json.load(open(os.path.join(ref, "run.json")))
    jb = json.load(open(os.path.join(out, "run.json")))
    check(ja.get("metrics") == jb.get("metrics") and "metrics" in ja,
          f"{label}: run.json metrics {ja.get('metrics')} vs {jb.get('metrics')}")
    for key in ("num_frames", "lost_frames", "non_finite_points", "frames"):
        check(ja.get(key) == jb.get(key), f"{label}: run.json {key}: {ja.get(key)} vs "
              f"{jb.get(key)}")
    check(not os.path.exists(os.path.join(out, "checkpoint")),
          f"{label}: the checkpoint folder is left after the run completed")


def start_run(lidarmesh, config, data, out, every, resume, env=None, frames=FRAMES):
    command = [lidarmesh, "run", "-c", config, "-d", data, "-s", "00", "-o", out,
               "--checkpoint-every", str(every), "-f", f"0:{frames}"]
    if resume:
        command.append("--resume")
    return subprocess.Popen([str(c) for c in command], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, env=env)


def kill_at(process, out, frame):
    """SIGKILL the run once it is processing `frame` (poses of the frames before written)."""
    partial = os.path.join(out, "poses.txt.partial")
    while process.poll() is None and lines(partial) < frame:
        time.sleep(0.002)
    if process.poll() is not None:
        raise SystemExit(f"{out}: the run ended before frame {frame}:\n{process.stdout.read()}")
    process.send_signal(signal.SIGKILL)
    process.wait()
    process.stdout.read()


def killed_run(lidarmesh, config, data, out, every, kills, label, frames):
    """The run, SIGKILLed at each frame of `kills` and resumed, until it completes."""
    shutil.rmtree(out, ignore_errors=True)
    resumed = []
    for frame in kills:
        state = os.path.join(out, "checkpoint", "state.bin")
        resume = os.path.exists(state)
        process = start_run(lidarmesh, config, data, out, every, resume, frames=frames)
        kill_at(process, out, frame)
        print(f"  {label}: killed at frame {frame}" + (" (resumed)" if resume else ""),
              flush=True)
        resumed.append(resume)
    resume = os.path.exists(os.path.join(out, "checkpoint", "state.bin"))
    process = start_run(lidarmesh, config, data, out, every, resume, frames=frames)
    output = process.communicate()[0]
    check(process.returncode == 0, f"{label}: the last resume failed: {output}")
    return json.load(open(os.path.join(out, "run.json")))


def write_yaml(path, text):
    with open(path, "w") as f:
        f.write(text)
    return path


def run_cases(lidarmesh, work, data, only):
    rng = random.Random(SEED)
    puma = open(os.path.join(CONFIGS, "puma.yaml")).read()
    small_puma = write_yaml(os.path.join(work, "puma_small.yaml"), f"""
preprocess: {{min_range: 2.0, max_range: 100.0, voxel: 0.0}}
normals: {{type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0,
          max_range: 50.0, vertex_map: registration}}
registration:
  association: {{type: ray_cast, max_distance: 1.0}}
  metric: {{type: point_to_plane}}
  kernel: {{type: huber, scale: 0.5}}
  solver: {{max_iterations: 30, convergence: 1.0e-5}}
bootstrap: {{scans: 3, association: {{type: point_map, max_distance: 1.0}},
            map: {{type: points, voxel_size: 0.5, max_points_per_voxel: 20, max_range: 100.0}}}}
tracking: {{min_correspondences: 500, max_jump: 0.4}}
map:
  type: mesh
  window: 3
  min_scans: 3
  voxel: 0.3
  mesher: {{type: poisson, backend: pcl, density: support, depth: 8, threads: 1,
           max_distance: 1.0}}
  pruner: {{type: density_quantile, quantile: 0.1}}
  fuser: {{type: mesh_window, every: 3, merge: nearest_view, distance: 0.1}}
""")
    assert "type: mesh" in puma  # the small PUMA follows configs/puma.yaml's stages
    cases = [
        ("frame_to_map", os.path.join(CONFIGS, "frame_to_map.yaml"), 5, FRAMES),
        ("realtime", os.path.join(CONFIGS, "realtime.yaml"), 4, FRAMES),
        ("puma_small", small_puma, 3, MESH_FRAMES),
    ]
    for name, config, every, frames in cases:
        if only and name not in only:
            continue
        start = time.monotonic()
        ref = os.path.join(work, name, "ref")
        run([lidarmesh, "run", "-c", config, "-d", data, "-s", "00", "-o", ref, "-f",
             f"0:{frames}"])
        kills = sorted(rng.sample(range(2, frames - 1), 3))
        info = killed_run(lidarmesh, config, data, os.path.join(work, name, "killed"), every,
                          kills, name, frames)
        compare_runs(ref, os.path.join(work, name, "killed"), name)
        resumed = info.get("checkpoint", {}).get("resumed_at_frames", [])
        print(f"{name}: killed at frames {kills}, resumed at {resumed}, checkpoint "
              f"{info['checkpoint']['last_bytes']} bytes, {time.monotonic() - start:.1f} s",
              flush=True)
        check(len(resumed) >= 1, f"{name}: never resumed from a checkpoint")
        yield name, config, every, ref


def checkpoint_write_kill(lidarmesh, work, data, config, ref):
    """Killed inside the second checkpoint write: the first is still there and resumes."""
    out = os.path.join(work, "frame_to_map", "killed_in_write")
    shutil.rmtree(out, ignore_errors=True)
    env = dict(os.environ, LIDARMESH_TEST_KILL_IN_CHECKPOINT="2")
    process = start_run(lidarmesh, config, data, out, 5, False, env=env)
    process.communicate()
    check(process.returncode == -signal.SIGKILL,
          f"kill in checkpoint write: exit {process.returncode}, expected SIGKILL")
    state = os.path.join(out, "checkpoint", "state.bin")
    check(os.path.exists(state + ".tmp") and os.path.exists(state),
          "kill in checkpoint write: expected the previous state.bin and a partial .tmp")
    check(lines(os.path.join(out, "poses.txt.partial")) == 10,
          "kill in checkpoint write: expected it during the checkpoint after frame 10")
    probe = os.path.join(work, "frame_to_map", "probe")
    shutil.rmtree(probe, ignore_errors=True)
    shutil.copytree(out, probe)

    # Refused, one line each: another configuration, another frame range, no checkpoint,
    # a truncated checkpoint.
    other = write_yaml(os.path.join(work, "frame_to_map_other.yaml"),
                       open(config).read().replace("voxel_size: 0.5", "voxel_size: 0.6"))
    code, output = run([lidarmesh, "run", "-c", other, "-d", data, "-s", "00", "-o", probe,
                        "-f", f"0:{FRAMES}", "--resume"], expect=2)
    check("the resolved configuration differs" in output and "voxel_size: 0.5" in output and
          "voxel_size: 0.6" in output and len(output.strip().splitlines()) == 1,
          f"another configuration: {output}")
    code, output = run([lidarmesh, "run", "-c", config, "-d", data, "-s", "00", "-o", probe,
                        "-f", "0:15", "--resume"], expect=2)
    check("frame range" in output and f"0:{FRAMES}" in output and "0:15" in output,
          f"another frame range: {output}")
    empty = os.path.join(work, "frame_to_map", "empty")
    code, output = run([lidarmesh, "run", "-c", config, "-d", data, "-s", "00", "-o", empty,
                        "-f", f"0:{FRAMES}", "--resume"], expect=2)
    check("no checkpoint" in output, f"no checkpoint: {output}")
    probe_state = os.path.join(probe, "checkpoint", "state.bin")
    with open(probe_state, "r+b") as f:
        f.truncate(os.path.getsize(probe_state) // 3)
    code, output = run([lidarmesh, "run", "-c", config, "-d", data, "-s", "00", "-o", probe,
                        "-f", f"0:{FRAMES}", "--resume"], expect=1)
    check("truncated" in output and "state.bin" in output, f"truncated checkpoint: {output}")

    # The first checkpoint resumes, to the uninterrupted run's results.
    run([lidarmesh, "run", "-c", config, "-d", data, "-s", "00", "-o", out, "-f", f"0:{FRAMES}",
         "--checkpoint-every", "5", "--resume"])
    info = json.load(open(os.path.join(out, "run.json")))
    check(info["checkpoint"]["resumed_at_frames"] == [5],
          f"kill in checkpoint write: resumed at {info['checkpoint']['resumed_at_frames']}")
    compare_runs(ref, out, "frame_to_map killed in a checkpoint write")


def processes_writing(folder):
    """Pids of processes whose command line names `folder`."""
    pids = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            cmd = open(f"/proc/{pid}/cmdline", "rb").read().decode(errors="replace")
        except OSError:
            continue
        if folder in cmd and "resume_kill_test" not in cmd:
            pids.append(int(pid))
    return pids


def experiment(lidarmesh, work):
    """kill -9 of a local experiment mid-run; the restart redoes only the unfinished run."""
    root = os.path.join(work, "experiment")
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(root)
    file = write_yaml(os.path.join(root, "resume.yaml"), f"""
description: frame-to-map ICP, two metrics, for the kill -9 test
datasets:
  - name: city
    simulate: {{world: city, sensor: hdl64, frames: {FRAMES}, seed: 1,
               lidar: {{azimuth_steps: 1000}}, ground_truth: {{spacing: 0.5}}}}
base: {os.path.join(CONFIGS, "frame_to_map.yaml")}
grid:
  registration.metric.type: [point_to_plane, plane_to_plane]
metrics: [ate_rmse_m, rpe_t_mean_m, rpe_r_mean_deg, map_bytes, lost_frames, num_frames]
layout: {{rows: variant, columns: metric}}
checkpoint: {{every: 4}}
""")
    out = os.path.join(root, "out")
    run([lidarmesh, "experiment", file, "--workers", "1", "--out", out])
    exp = os.path.join(out, "resume")
    names = sorted(n for n in os.listdir(exp) if n.startswith(("summary.", "table")))
    reference = {n: read(os.path.join(exp, n)) for n in names}
    # In the experiment's order (the grid's): the first finishes, the second is killed.
    runs = [os.path.join(exp, "city", v) for v in ("point_to_plane", "plane_to_plane")]
    check(all(os.path.exists(os.path.join(r, "run.json")) for r in runs), f"experiment: {runs}")
    for r in runs:
        shutil.rmtree(r)
    for n in names:
        os.remove(os.path.join(exp, n))

    process = subprocess.Popen([lidarmesh, "experiment", file, "--workers", "1", "--out", out],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    first, second = runs
    while process.poll() is None and not (
            os.path.exists(os.path.join(first, "run.json")) and
            lines(os.path.join(second, "poses.txt.partial")) >= 10):
        time.sleep(0.002)
    check(process.poll() is None, "experiment: it ended before it could be killed")
    process.send_signal(signal.SIGKILL)
    process.wait()
    process.stdout.read()
    first_json = os.stat(os.path.join(first, "run.json")).st_mtime_ns
    deadline = time.monotonic() + 5
    while processes_writing(second) and time.monotonic() < deadline:
        time.sleep(0.05)
    check(not processes_writing(second),
          "experiment: its run outlived the killed experiment")
    check(os.path.exists(os.path.join(second, "checkpoint", "state.bin")),
          "experiment: the unfinished run left no checkpoint")
    check(not os.path.exists(os.path.join(second, "run.json")),
          "experiment: the unfinished run has a run.json")

    code, output = run([lidarmesh, "experiment", file, "--workers", "1", "--out", out])
    check("[1/1]" in output and "[2/" not in output,
          f"experiment: the restart ran other than the one unfinished run:\n{output}")
    check(os.stat(os.path.join(first, "run.json")).st_mtime_ns == first_json,
          "experiment: the finished run was run again")
    info = json.load(open(os.path.join(second, "run.json")))
    check(info.get("checkpoint", {}).get("resumed_at_frames", [None])[0] in (8, 12),
          f"experiment: the unfinished run did not resume: {info.get('checkpoint')}")
    check(sorted(n for n in os.listdir(exp) if n.startswith(("summary.", "table"))) == names,
          "experiment: other table files")
    for n in names:
        a = reference[n].decode().splitlines()
        b = read(os.path.join(exp, n)).decode().splitlines()
        if n == "summary.csv":
            a = csv_without_rows(a)
            b = csv_without_rows(b)
        elif n == "summary.json":
            a = json_without_timing(reference[n])
            b = json_without_timing(read(os.path.join(exp, n)))
        check(a == b, f"experiment: {n} differs from the uninterrupted experiment's")


def csv_without_rows(text_lines):
    rows = list(csv.reader(text_lines))
    keep = [i for i, name in enumerate(rows[0]) if name not in TIMING]
    return [[row[i] for i in keep] for row in rows]


def json_without_timing(data):
    def strip(node):
        if isinstance(node, dict):
            return {k: strip(v) for k, v in node.items() if k not in TIMING}
        if isinstance(node, list):
            return [strip(v) for v in node]
        return node
    return strip(json.loads(data))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--lidarmesh", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--skip-experiment", action="store_true")
    parser.add_argument("--only", nargs="*", help="run cases: frame_to_map realtime puma_small")
    args = parser.parse_args()
    start = time.monotonic()
    work = os.path.abspath(args.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    sim = write_yaml(os.path.join(work, "sim.yaml"), f"""
seed: 1
frames: {FRAMES}
world: city
sensor: hdl64
lidar: {{azimuth_steps: 1000}}
ground_truth: {{spacing: 0.5}}
""")
    data = os.path.join(work, "data")
    run([args.lidarmesh, "simulate", "--config", sim, "--out", data])
    for name, config, every, ref in run_cases(args.lidarmesh, work, data, args.only):
        if name == "frame_to_map":
            checkpoint_write_kill(args.lidarmesh, work, data, config, ref)
    if not args.skip_experiment:
        experiment(args.lidarmesh, work)
    print(f"{'FAILED' if failures else 'passed'} in {time.monotonic() - start:.1f} s")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
