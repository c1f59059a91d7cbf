#!/usr/bin/python3
"""ctest slurm_backend: `lidarmesh experiment --backend slurm` on a real one-node Slurm
(scripts/slurm_local.sh, Debian's slurm-wlm and munge), against the local backend.

1. The CI twin runs locally (--workers 2) and through Slurm (a job array and the dependent
   tables job): the tables job wrote the bytes the local backend writes from those run
   folders, and the runs computed what the local runs computed (every column but timings).
2. --status says every run is done.
3. One run's run.json removed: resubmitting (--wait) submits that run only; its element is
   cancelled while it runs: the experiment fails naming the run, its Slurm log and why, and
   --status says failed. Then its scan truncated: the report has the run's own error.
4. Resubmitted once more, it completes and the tables are again the local backend's.

The cluster is started here and stopped on every way out (a watchdog process stops it even if
this test is killed). Where it cannot start (not root, packages missing and not installable,
the daemons refuse) the test says why and exits 77, which ctest reports as skipped.

    slurm_backend_test.py --lidarmesh BUILD/pipelines/lidarmesh --experiment FILE --work DIR
"""
import argparse
import csv
import json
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


# Columns that time the run: they differ between any two runs, on any backend.
TIMING = {"registration_ms", "frame_ms", "mean_hz", "wall_time_s"}


def compare_with_local(local, slurm_exp, lidarmesh, file, slurm_root, when):
    """The Slurm backend's tables are the local backend's writer on its run folders (the local
    backend, reusing them, writes the same bytes), and its runs compute what the local runs
    compute (every column but the timings equal)."""
    names = tables(slurm_exp)
    before = {n: open(os.path.join(slurm_exp, n), "rb").read() for n in names}
    run([lidarmesh, "experiment", file, "--out", slurm_root])
    check(names and names == tables(slurm_exp), f"{when}: table files {names}")
    for n in names:
        check(open(os.path.join(slurm_exp, n), "rb").read() == before[n],
              f"{when}: {n} of the Slurm backend is not what the local backend writes")
    check(tables(local) == names, f"{when}: table files {tables(local)} vs {names}")
    with open(os.path.join(local, "summary.csv")) as a, \
            open(os.path.join(slurm_exp, "summary.csv")) as b:
        la, lb = list(csv.reader(a)), list(csv.reader(b))
    check(len(la) == len(lb) > 1, f"{when}: summary.csv has {len(la)} vs {len(lb)} rows")
    header = la[0]
    for ra, rb in zip(la[1:], lb[1:]):
        for col, va, vb in zip(header, ra, rb):
            check(col in TIMING or va == vb,
                  f"{when}: {ra[0]}/{ra[1]} {col}: {va} locally, {vb} through Slurm")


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
        test(os.path.abspath(args.lidarmesh), os.path.abspath(args.experiment), work)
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
    compare_with_local(os.path.join(local, name), exp, lidarmesh, file, slurm,
                       "array + tables job")

    # 2. Status.
    _, status = run([lidarmesh, "experiment", file, "--status", "--out", slurm])
    print(status.strip())
    runs = [line.split()[1] for line in status.splitlines() if line.startswith("done ")]
    check(runs and " 0 failed" in status and " 0 pending" in status and " 0 todo" in status,
          f"--status after the array: {status}")

    # 3. One run undone, resubmitted (only it), and its element cancelled while the run runs
    # (a run of the CI twin takes seconds; should it end first, it is undone and tried again).
    victim = runs[-1]
    for attempt in range(3):
        out, element, log = cancel_resubmitted(lidarmesh, file, slurm, os.path.join(exp, victim))
        if not os.path.exists(os.path.join(exp, victim, "run.json")):
            break
        print(f"the run ended before it was cancelled (attempt {attempt + 1}); again")
    check("submitted 1 runs" in out, f"the resubmission did not skip the finished runs: {out}")
    check("1 of" in out and victim in out and log in out,
          f"the failure report names neither the run {victim} nor its Slurm log {log}: {out}")
    check("CANCELLED" in out, f"the failure report does not say the element was cancelled: {out}")
    _, status = run([lidarmesh, "experiment", file, "--status", "--out", slurm])
    print(status.strip())
    check(f"failed   {victim}" in status and log in status and " 1 failed" in status,
          f"--status does not show {victim} failed with its log: {status}")

    # 3b. A run that fails on its own (a truncated scan): its exit code and its error.
    scan = os.path.join(exp, "data", os.path.dirname(victim), "sequences", "00", "velodyne",
                        "000005.bin")
    with open(scan, "rb") as f:
        kept = f.read()
    with open(scan, "wb") as f:
        f.write(kept[:7])
    try:
        _, out = run([lidarmesh, "experiment", file, "--backend", "slurm", "--wait", "--out",
                      slurm], expect=1)
    finally:
        with open(scan, "wb") as f:
            f.write(kept)
    print(out.strip(), flush=True)
    check(victim in out and "/slurm/logs/" in out and "exit 1: lidarmesh: data error" in out,
          f"a failing run is not reported with its Slurm log and its own error: {out}")

    # 4. Resubmitted: it completes, and the tables are the local ones again.
    _, out = run([lidarmesh, "experiment", file, "--backend", "slurm", "--wait", "--out", slurm])
    print(out.strip(), flush=True)
    check("1 runs done through Slurm" in out, f"the second resubmission said: {out}")
    compare_with_local(os.path.join(local, name), exp, lidarmesh, file, slurm,
                       "after the resubmission")


def read_submissions(exp):
    try:
        with open(os.path.join(exp, "slurm", "submissions.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return []


def cancel_resubmitted(lidarmesh, file, slurm, run_dir):
    """Undoes the run, resubmits with --wait, and cancels its element once the run has started;
    returns the command's output, the element and its Slurm log."""
    exp = os.path.dirname(os.path.dirname(run_dir))
    submitted_before = len(read_submissions(exp))
    os.remove(os.path.join(run_dir, "run.json"))
    waiting = subprocess.Popen([lidarmesh, "experiment", file, "--backend", "slurm", "--wait",
                                "--out", slurm], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
    element = []

    def started():
        # The element's script says "run I: ..." just before it starts the run (Slurm says
        # RUNNING a moment before the script runs, and the run's log.txt is written at its end).
        if waiting.poll() is not None:
            return True
        submissions = read_submissions(exp)
        if len(submissions) == submitted_before:
            return False
        last = submissions[-1]
        element[:] = [f"{last['array_job']}_{i}" for i in last["runs"]]
        log = os.path.join(exp, "slurm", "logs", element[0] + ".out")
        return os.path.exists(log) and "run " in open(log).read()

    wait_until(started, "the resubmitted run to start", 120, step=0.05)
    check(len(element) == 1, f"resubmission queued {element}, expected one element")
    if element:
        run(["scancel", element[0]])
    out, _ = waiting.communicate(timeout=120)
    print(out.strip(), flush=True)
    check(waiting.returncode == 1 or os.path.exists(os.path.join(run_dir, "run.json")),
          f"a cancelled element: exit {waiting.returncode}, expected 1")
    log = os.path.join(exp, "slurm", "logs", (element or ["?"])[0] + ".out")
    return out, element, log


if __name__ == "__main__":
    sys.exit(main())
