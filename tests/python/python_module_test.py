#!/usr/bin/python3
"""ctest python_module: the Python module gives what the CLI gives.

- Pipeline.register_frame over the frames of KittiSequence gives the poses of `lidarmesh run`
  on the same frames, to the last bit (run's poses_hex.txt), and evaluate_odometry the figures
  of `lidarmesh evaluate odometry --json` (from the 10-digit poses.txt, so to 1e-6).
- mesh() of a mesh map returns arrays viewing the mesh (no copy); evaluate_map has the keys
  and figures of `evaluate map --json`.
- Errors arrive as lidarmesh.ConfigError / DataError with the CLI's messages, and the GIL is
  released while a frame is registered.
- scripts/python_example.py writes its trajectory PNG.

    python_module_test.py --lidarmesh BUILD/pipelines/lidarmesh --work DIR
(with PYTHONPATH=BUILD/python). Plain asserts: pytest is not among the Debian packages used.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import threading
import time

import numpy as np

import lidarmesh

CONFIGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs")
FRAMES = 8


def run(command, expect=0):
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True)
    assert result.returncode == expect, (f"{' '.join(map(str, command))}: exit "
                                         f"{result.returncode}, expected {expect}\n"
                                         f"{result.stdout}\n{result.stderr}")
    return result


def read_hex_poses(path):
    poses = []
    with open(path) as f:
        for line in f:
            values = [float.fromhex(v) for v in line.split()]
            poses.append(np.vstack([np.array(values).reshape(3, 4), [0, 0, 0, 1]]))
    return np.array(poses)


def cli_error(lm, args, expect):
    """The message after 'lidarmesh: configuration error: ' or 'data error: '."""
    stderr = run([lm, *args], expect=expect).stderr
    line = stderr.strip().splitlines()[-1]
    return line.split(" error: ", 1)[1]


def expect_error(kind, function, *args):
    try:
        function(*args)
    except kind as e:
        return str(e)
    raise AssertionError(f"{function.__name__}{args} did not raise {kind.__name__}")


def check_same_poses_as_run(lm, work):
    data, out = os.path.join(work, "sim"), os.path.join(work, "run")
    run([lm, "simulate", "--world", "city", "--frames", FRAMES, "--seed", 1, "--no-ground-truth",
         "--out", data])
    config = os.path.join(CONFIGS, "frame_to_map.yaml")
    run([lm, "run", "--config", config, "--data", data, "--sequence", "00", "--out", out])
    expected = read_hex_poses(os.path.join(out, "poses_hex.txt"))

    sequence = lidarmesh.KittiSequence(data, "00")
    assert len(sequence) == FRAMES
    pipeline = lidarmesh.Pipeline(config)
    for i, (points, truth) in enumerate(sequence):
        assert points.dtype == np.float64 and points.shape[1] == 3 and truth.shape == (4, 4)
        pose = pipeline.register_frame(points.astype(np.float32) if i == 0 else points,
                                       times=sequence.times(i))
        assert np.array_equal(pose, expected[i]), f"frame {i}: {pose} != {expected[i]}"
    poses = pipeline.poses
    assert poses.shape == (FRAMES, 4, 4) and np.array_equal(poses, expected)
    assert set(pipeline.timings) == {"preprocess", "normals", "registration", "map", "total"}
    assert len(pipeline.timings["total"]) == FRAMES and pipeline.timings["total"].min() > 0
    assert pipeline.cloud().shape[1] == 3

    # The same figures as `lidarmesh evaluate odometry --json`.
    report = os.path.join(work, "odometry.json")
    run([lm, "evaluate", "odometry", "--est", os.path.join(out, "poses.txt"), "--gt",
         os.path.join(out, "ground_truth.txt"), "--json", report])
    with open(report) as f:
        cli = json.load(f)
    mine = lidarmesh.evaluate_odometry(poses, sequence.ground_truth)
    assert set(mine) == set(cli) - {"poses", "ground_truth"}, (set(mine), set(cli))
    for key in ("ate_rmse_m", "rpe_t_mean_m", "rpe_r_max_deg", "path_length_m"):
        assert abs(mine[key] - cli[key]) <= 1e-6 + 1e-6 * abs(cli[key]), (key, mine[key], cli[key])
    assert mine["frames"] == FRAMES and mine["ate_rmse_m"] < 0.05
    return data


def check_mesh(lm, work, data):
    config = os.path.join(CONFIGS, "realtime.yaml")
    out = os.path.join(work, "run_mesh")
    run([lm, "run", "--config", config, "--data", data, "--sequence", "00", "--frames", "0:3",
         "--out", out])
    pipeline = lidarmesh.Pipeline(config)
    sequence = lidarmesh.KittiSequence(data, "00")
    for i in range(3):
        pipeline.register_frame(sequence[i][0], times=sequence.times(i))
    vertices, triangles = pipeline.mesh()
    assert vertices.dtype == np.float64 and vertices.shape[1] == 3 and len(vertices) > 1000
    assert triangles.dtype == np.int32 and triangles.shape[1] == 3
    assert not vertices.flags.owndata and not triangles.flags.owndata  # views, not copies
    assert triangles.max() < len(vertices)

    # evaluate_map against the same ground truth as `lidarmesh evaluate map --json`.
    truth = vertices[::7] + 0.01
    truth_file = os.path.join(work, "truth.xyz.ply")
    with open(truth_file, "w") as f:
        f.write(f"ply\nformat ascii 1.0\nelement vertex {len(truth)}\nproperty double x\n"
                "property double y\nproperty double z\nend_header\n")
        np.savetxt(f, truth, fmt="%.17g")
    report = os.path.join(work, "map.json")
    run([lm, "evaluate", "map", "--gt", truth_file, "--mesh", os.path.join(out, "mesh.ply"),
         "--samples", 20000, "--json", report])
    with open(report) as f:
        cli = json.load(f)
    mine = lidarmesh.evaluate_map(truth, (vertices, triangles), {"mesh_samples": 20000})
    assert set(mine) == set(cli) - {"model", "ground_truth"}, (set(mine), set(cli))
    assert mine["config"] == cli["config"]
    for key in ("accuracy_m", "completeness_m", "fscore_percent"):
        assert abs(mine[key] - cli[key]) < 1e-3, (key, mine[key], cli[key])


def check_errors(lm, work):
    bad = os.path.join(work, "bad_kernel.yaml")
    with open(bad, "w") as f:
        f.write("registration:\n  kernel: {type: hubber}\n")
    message = expect_error(lidarmesh.ConfigError, lidarmesh.Pipeline, bad)
    cli = cli_error(lm, ["run", "--config", bad, "--data", work, "--out", work + "/x"], 2)
    assert message == cli, (message, cli)
    assert "unknown kernel type 'hubber'" in message and "huber" in message
    assert isinstance(lidarmesh.ConfigError("x"), lidarmesh.Error)
    assert isinstance(lidarmesh.DataError("x"), RuntimeError)
    expect_error(lidarmesh.ConfigError, lidarmesh.Pipeline, "map: {type: points, voxl: 1}")
    expect_error(lidarmesh.ConfigError, lidarmesh.Pipeline, "no_such_config.yaml")

    truncated = os.path.join(work, "truncated.bin")
    with open(truncated, "wb") as f:
        f.write(b"\0" * 10)
    message = expect_error(lidarmesh.DataError, lidarmesh.read_scan, truncated)
    cli = cli_error(lm, ["evaluate", "map", "--gt", truncated, "--cloud", truncated], 1)
    assert message == cli, (message, cli)

    pipeline = lidarmesh.Pipeline(os.path.join(CONFIGS, "frame_to_map.yaml"))
    assert "N x 3" in expect_error(lidarmesh.DataError, pipeline.register_frame, np.zeros((5, 2)))
    nan = np.zeros((5, 3))
    nan[2, 1] = np.nan
    assert "point 2" in expect_error(lidarmesh.DataError, pipeline.register_frame, nan)
    assert "map 'points'" in expect_error(lidarmesh.ConfigError, pipeline.mesh)


def check_gil_released(data):
    """While another thread registers frames, this one keeps running: the GIL is free."""
    sequence = lidarmesh.KittiSequence(data, "00")
    frames = [(sequence[i][0], sequence.times(i)) for i in range(4)]
    pipeline = lidarmesh.Pipeline(os.path.join(CONFIGS, "frame_to_map.yaml"))
    done = threading.Event()
    spent = []

    def register():
        start = time.perf_counter()
        for points, times in frames:
            pipeline.register_frame(points, times=times)
        spent.append(time.perf_counter() - start)
        done.set()

    worker = threading.Thread(target=register)
    wakeups = 0
    worker.start()
    while not done.is_set():
        time.sleep(0.001)
        wakeups += 1
    worker.join()
    # Holding the GIL for the whole of each frame would leave about one wake-up per frame.
    assert wakeups >= max(20, spent[0] / 0.01), (wakeups, spent)


def check_example_script(lm, work):
    """scripts/python_example.py runs a simulated drive from Python and writes a PNG."""
    out = os.path.join(work, "example")
    script = os.path.join(CONFIGS, "..", "scripts", "python_example.py")
    run([sys.executable, script, "--lidarmesh", lm, "--frames", 5, "--out", out])
    with open(os.path.join(out, "trajectory.png"), "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    with open(os.path.join(out, "metrics.json")) as f:
        assert json.load(f)["frames"] == 5


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lidarmesh", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    assert lidarmesh.__version__ == run([args.lidarmesh, "--version"]).stdout.split()[-1]
    data = check_same_poses_as_run(args.lidarmesh, args.work)
    check_mesh(args.lidarmesh, args.work, data)
    check_errors(args.lidarmesh, args.work)
    check_gil_released(data)
    check_example_script(args.lidarmesh, args.work)
    print("python_module: all checks passed")


if __name__ == "__main__":
    main()
