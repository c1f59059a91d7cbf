#!/usr/bin/python3
"""ctest slurm_backend: `lidarmesh experiment --backend slurm` on a real one-node Slurm
(scripts/slurm_local.sh, Debian's slurm-wlm and munge), against the local backend.

1. The CI twin runs locally (--workers 2) and through Slurm (a job array and the dependent
   tables job): every table and curve file is the same bytes.
2. --status says every run is done.
3. One run's run.json removed: resubmitting (--wait) submits that run only; its element is
   cancelled while it runs: the experiment fails naming the run, its Slurm log and why, and
   --status says failed.
4. Resubmitted once more, it completes and the tables are again the local backend's.

The cluster is started here and stopped on every way out (a watchdog process stops it even if
this test is killed). Where it cannot start (not root, packages missing and not installable,
the daemons refuse) the test says why and exits 77, which ctest reports as skipped.

    slurm_backend_test.py --lidarmesh BUILD/pipelines/lidarmesh --experiment FILE --work DIR
"""
import argparse
import filecmp
import os
import shutil
import subprocess
import sys
import time

SOURCE = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SLURM_LOCAL = os.path.join(SOURCE, "scripts", "slurm_local.sh")
SKIP = 77
PORT = "6927"  # not slurm_local.sh's default, so a cluster started by hand is left alone
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print(f"FAILED: {message}", flush=True)


def run(command, expect=0, timeout=300):
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True,
                            timeout=timeout)
    output = result.stdout + result.stderr
    if expect is not None and result.returncode != expect:
        raise SystemExit(f"{' '.join(map(str, command))}\nexit {result.returncode}, expected "
                         f"{expect}\n{output}")
    return result.returncode, output


def queued():
    """The queued jobs and array elements: {"12_3": "RUNNING", ...}."""
    _, out = run(["squeue", "-h", "-r", "-o", "%i|%T"])
    return dict(line.split("|", 1) for line in out.split() if "|" in line)


def wait_until(condition, what, timeout, step=0.5):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(step)
    raise SystemExit(f"timed out after {timeout} s waiting for {what}")


def tables(folder):
    """The experiment's generated tables and curves, relative to its folder."""
    out = []
    for root, dirs, files in os.walk(folder):
        rel = os.path.relpath(root, folder)
        if rel != "." and not rel.startswith("curves"):
            dirs[:] = []
            continue
        out += [os.path.normpath(os.path.join(rel, f)) for f in files
                if f.startswith(("summary.", "table")) or rel.startswith("curves")]
    return sorted(out)


def same_tables(local, slurm, when):
    names = tables(local)
    check(names and names == tables(slurm),
          f"{when}: table files differ: {names} vs {tables(slurm)}")
    for name in names:
        check(filecmp.cmp(os.path.join(local, name), os.path.join(slurm, name), shallow=False),
              f"{when}: {name} differs between the local and the Slurm backend")


def start_cluster(env_dir):
    code, out = run([SLURM_LOCAL, "start"], expect=None, timeout=600)
    print(out.strip(), flush=True)
    if code == 3:
        print(f"skipped: {out.strip()}")
        sys.exit(SKIP)
    if code != 0:
        for log in ("slurmctld.log", "slurmd.log", "munge/munged.log"):
            path = os.path.join(env_dir, log)
            if os.path.exists(path):
                with open(path) as f:
                    print(f"--- {path} (end)\n" + "".join(f.readlines()[-15:]))
        print("skipped: slurmctld/slurmd could not start on this machine (logs above)")
        sys.exit(SKIP)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lidarmesh", required=True)
    parser.add_argument("--experiment", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    if os.geteuid() != 0:
        print(f"skipped: a local Slurm (slurmd) needs root; running as uid {os.geteuid()}")
        return SKIP

    work = os.path.abspath(args.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    cluster = os.path.join(work, "cluster")
    os.environ["LIDARMESH_SLURM_DIR"] = cluster
    os.environ["LIDARMESH_SLURM_PORT"] = PORT
    os.environ["SLURM_CONF"] = os.path.join(cluster, "slurm.conf")
    # Stops the cluster when this process ends, however it ends.
    watchdog = subprocess.Popen(
        ["bash", "-c", f"while kill -0 {os.getpid()} 2>/dev/null; do sleep 1; done; "
                       f"exec {SLURM_LOCAL} stop"], start_new_session=True,
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        start_cluster(cluster)
        test(args.lidarmesh, args.experiment, work)
    finally:
        print(run([SLURM_LOCAL, "stop"], expect=None)[1].strip())
        watchdog.kill()
    if failures:
        print(f"{len(failures)} checks failed")
        return 1
    print("all checks passed")
    return 0


def test(lidarmesh, experiment, work):
    name = os.path.splitext(os.path.basename(experiment))[0]
    # Relative paths, as a user types them: the tables name the experiment file as given.
    os.chdir(os.path.dirname(experiment))
    file = os.path.basename(experiment)
    local, slurm = os.path.join(work, "local"), os.path.join(work, "slurm")

    t = time.monotonic()
    run([lidarmesh, "experiment", file, "--workers", "2", "--out", local])
    local_s = time.monotonic() - t

    # 1. Through Slurm: the array, then the dependent tables job.
    t = time.monotonic()
    _, out = run([lidarmesh, "experiment", file, "--backend", "slurm", "--out", slurm])
    print(out.strip(), flush=True)
    check("submitted" in out and "writes the tables" in out, f"submission said: {out}")
    wait_until(lambda: not queued(), "the array and the tables job", 240)
    slurm_s = time.monotonic() - t
    print(f"{name}: {local_s:.1f} s locally (--workers 2), {slurm_s:.1f} s through Slurm "
          f"(submission to tables)", flush=True)
    exp = os.path.join(slurm, name)
    same_tables(os.path.join(local, name), exp, "array + tables job")

    # 2. Status.
    _, status = run([lidarmesh, "experiment", file, "--status", "--out", slurm])
    print(status.strip())
    runs = [line.split()[1] for line in status.splitlines() if line.startswith("done ")]
    check(runs and " 0 failed" in status and " 0 pending" in status and " 0 todo" in status,
          f"--status after the array: {status}")

    # 3. One run undone, resubmitted (only it), and its element cancelled while it runs.
    victim = runs[-1]
    os.remove(os.path.join(exp, victim, "run.json"))
    waiting = subprocess.Popen([lidarmesh, "experiment", file, "--backend", "slurm", "--wait",
                                "--out", slurm], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
    element = []

    def running():
        element[:] = [job for job, state in queued().items() if state == "RUNNING"]
        return bool(element) or waiting.poll() is not None

    wait_until(running, "the resubmitted element to run", 60, step=0.1)
    check(len(element) == 1, f"resubmission queued {element}, expected one element")
    if element:
        run(["scancel", element[0]])
    out, _ = waiting.communicate(timeout=120)
    print(out.strip(), flush=True)
    check("submitted 1 runs" in out, f"the resubmission did not skip the finished runs: {out}")
    check(waiting.returncode == 1, f"a cancelled element: exit {waiting.returncode}, expected 1")
    log = os.path.join(exp, "slurm", "logs", (element or ["?"])[0] + ".out")
    check("1 of" in out and os.path.join(victim) in out and log in out,
          f"the failure report names neither the run {victim} nor its Slurm log {log}: {out}")
    check("CANCELLED" in out, f"the failure report does not say the element was cancelled: {out}")
    _, status = run([lidarmesh, "experiment", file, "--status", "--out", slurm])
    print(status.strip())
    check(f"failed   {victim}" in status and log in status and " 1 failed" in status,
          f"--status does not show {victim} failed with its log: {status}")

    # 4. Resubmitted: it completes, and the tables are the local ones again.
    _, out = run([lidarmesh, "experiment", file, "--backend", "slurm", "--wait", "--out", slurm])
    print(out.strip(), flush=True)
    check("1 runs done through Slurm" in out, f"the second resubmission said: {out}")
    same_tables(os.path.join(local, name), exp, "after the resubmission")


if __name__ == "__main__":
    sys.exit(main())
