#!/usr/bin/python3
"""ctest external_stage: lidarmesh used from another CMake project, as a lab would.

Installs this build into a prefix, builds tests/external_stage (the Welsch kernel as a plugin)
against it with find_package(lidarmesh) and installs the plugin into the prefix's plugin
directory; then the installed `lidarmesh` lists the stage, runs a YAML naming it (plugins:
[libwelsch_kernel.so]) on a simulated drive within 5 cm, stops on a YAML whose plugin is
missing with an error naming the plugin, where it looked and the known stages, and the
package's version file refuses a project asking for another minor version. The installed
Python module runs the same YAML with the plugin and gets the same poses, bit for bit.

    external_stage_test.py --build BUILD --work DIR
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.path.join(HERE, "..", "external_stage")


PYTHON_CHECK = """
import sys
import numpy as np
import lidarmesh
config, data, hex_poses = sys.argv[1:]
expected = [[float.fromhex(v) for v in line.split()] for line in open(hex_poses)]
pipeline = lidarmesh.Pipeline(config)
sequence = lidarmesh.KittiSequence(data, "00")
for i, (points, _) in enumerate(sequence):
    pose = pipeline.register_frame(points, times=sequence.times(i))
    assert np.array_equal(pose[:3].ravel(), expected[i]), (i, pose, expected[i])
assert "type: welsch" in pipeline.resolved_config
"""


def run(command, expect=0, env=None):
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True, env=env)
    if result.returncode != expect:
        sys.exit(f"{' '.join(map(str, command))}: exit {result.returncode}, expected {expect}\n"
                 f"{result.stdout[-3000:]}\n{result.stderr[-3000:]}")
    return result


def check(condition, message):
    if not condition:
        sys.exit(f"FAILED: {message}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--cmake", default="cmake")
    args = parser.parse_args()
    args.work, args.build = os.path.abspath(args.work), os.path.abspath(args.build)
    shutil.rmtree(args.work, ignore_errors=True)
    prefix = os.path.join(args.work, "prefix")
    build = os.path.join(args.work, "build")
    # Only the plugin directory of this prefix: no stray LIDARMESH_PLUGIN_PATH.
    env = {k: v for k, v in os.environ.items() if k != "LIDARMESH_PLUGIN_PATH"}

    run([args.cmake, "--install", args.build, "--prefix", prefix])
    config_dir = os.path.join(prefix, "lib", "cmake", "lidarmesh")
    check(os.path.isfile(os.path.join(config_dir, "lidarmeshConfig.cmake")), "no config file")
    check(os.path.isfile(os.path.join(prefix, "include", "lidarmesh", "core", "version.hpp")),
          "no version.hpp")
    run([args.cmake, "-S", PROJECT, "-B", build, f"-DCMAKE_PREFIX_PATH={prefix}"])
    run([args.cmake, "--build", build, "-j2"])
    run([args.cmake, "--install", build, "--prefix", prefix])
    plugin = os.path.join(prefix, "lib", "lidarmesh", "plugins", "libwelsch_kernel.so")
    check(os.path.isfile(plugin), f"{plugin} was not installed")

    lm = os.path.join(prefix, "bin", "lidarmesh")
    version = run([lm, "--version"], env=env).stdout.strip()
    check(version == "lidarmesh 0.1.0", f"--version printed '{version}'")
    stages = run([lm, "stages", "kernel"], env=env).stdout
    check("welsch" in stages and "libwelsch_kernel.so" in stages, f"stages:\n{stages}")

    data = os.path.join(args.work, "sim")
    run([lm, "simulate", "--world", "city", "--frames", 6, "--seed", 1, "--no-ground-truth",
         "--out", data], env=env)
    out = os.path.join(args.work, "run")
    run([lm, "run", "--config", os.path.join(PROJECT, "welsch.yaml"), "--data", data,
         "--sequence", "00", "--out", out], env=env)
    with open(os.path.join(out, "run.json")) as f:
        info = json.load(f)
    check(info["version"] == "0.1.0", f"run.json version {info.get('version')}")
    check(info["lost_frames"] == 0, "frames lost")
    check(info["metrics"]["ate_rmse_m"] < 0.05, f"ATE {info['metrics']['ate_rmse_m']}")
    with open(os.path.join(out, "config.yaml")) as f:
        resolved = f.read()
    check("type: welsch" in resolved and plugin in resolved, f"config.yaml:\n{resolved}")

    # The installed Python module loads the same plugin (from LIDARMESH_PLUGIN_PATH) and
    # gives the run's poses to the last bit.
    python_env = dict(env, PYTHONPATH=os.path.join(prefix, "lib", "python3", "dist-packages"),
                      LIDARMESH_PLUGIN_PATH=os.path.dirname(plugin))
    run([sys.executable, "-c", PYTHON_CHECK, os.path.join(PROJECT, "welsch.yaml"), data,
         os.path.join(out, "poses_hex.txt")], env=python_env)

    # The plugin directory alone (no `plugins:` line) makes the stage known, too.
    no_line = os.path.join(args.work, "welsch_no_plugins_line.yaml")
    with open(os.path.join(PROJECT, "welsch.yaml")) as src, open(no_line, "w") as dst:
        dst.write("".join(l for l in src if not l.startswith("plugins:")))
    run([lm, "run", "--config", no_line, "--data", data, "--sequence", "00", "--frames", "0:2",
         "--out", os.path.join(args.work, "run2")], env=env)

    missing = run([lm, "run", "--config", os.path.join(PROJECT, "missing_plugin.yaml"), "--data",
                   data, "--sequence", "00", "--out", os.path.join(args.work, "run3")],
                  expect=2, env=env).stderr
    for part in ("libhampel_kernel.so", "not found", os.path.join(PROJECT, "libhampel_kernel.so"),
                 "LIDARMESH_PLUGIN_PATH", "kernel: ", "huber", "welsch"):
        check(part in missing, f"missing-plugin error lacks '{part}':\n{missing}")

    # Asking for another minor version is refused by lidarmeshConfigVersion.cmake.
    refused = run([args.cmake, "-S", PROJECT, "-B", os.path.join(args.work, "build_0.2"),
                   f"-DCMAKE_PREFIX_PATH={prefix}", "-DLIDARMESH_VERSION_WANTED=0.2"], expect=1)
    check("0.1.0" in refused.stderr and "lidarmesh" in refused.stderr, refused.stderr)
    print("external_stage: all checks passed")


if __name__ == "__main__":
    main()
