#!/usr/bin/env python3
"""Kill tests of the output folders (issue 27, items 4 and 7).

Each command is run twice uninterrupted (the reference; the two must agree), then started
until TRIALS runs were killed with SIGKILL at a random moment within the reference's wall time
(a run that finished first counts as a trial, not as a kill),
half of the trials over a complete earlier result, half into no folder. After each kill
the output path must hold the earlier result unchanged, or nothing, or (the commands that
resume in place: pipeline) a folder marked unfinished that a reader (identify) refuses; a
rerun must then give files identical to the reference's (the freerun version and wall
times aside). Concurrency: a second writer to a folder being written is refused with exit
2 naming the holder, and a lock left by a killed writer is taken over.

  tests/kill/kill_test.py BUILD/freerun [--trials 20] [--only simulate,sweep,captive,pipeline]

Outside CI with 20 trials each; CTest runs 2 trials of simulate, sweep and captive.
Exit status 0 when every trial passed.
"""
import argparse
import hashlib
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SRC = os.path.abspath(os.path.join(os.path.dirname(__file__), "../.."))
VOLATILE = ("wall_time", "seconds", "elapsed", "date", "timestamp", "started", "finished_at", "host", "total_seconds")

COMMANDS = {
    "simulate": lambda out: ["simulate", "cases/remus100/vehicle.json", "cases/remus100/manoeuvres/turn-port-15.json",
                             "cases/remus100/manoeuvres/zigzag-10-10.json", "-o", out],
    "sweep": lambda out: ["sweep", "cases/bb2/sweep-rudder.json", "-j", "2", "-o", out],
    "captive": lambda out: ["captive", "--model", "rom", "tests/cli/data/pipeline-spheroid/programme.json",
                            "--coefficients", "tests/cli/data/pipeline-spheroid/coefficients-base.json", "-o", out],
    "pipeline": lambda out: ["pipeline", "tests/kill/pipeline-kill.json", "--level", "dry-run", "-o", out],
}
IN_PLACE = {"pipeline"}


def scrub(obj):
    if isinstance(obj, dict):
        return {k: scrub(v) for k, v in obj.items()
                if not any(w in k.lower() for w in VOLATILE) and k != "freerun_version"}
    if isinstance(obj, list):
        return [scrub(x) for x in obj]
    return obj


def digest(folder):
    """Relative path -> hash of the content (JSON without its volatile keys)."""
    if not os.path.exists(folder):
        return None
    out = {}
    for root, _, files in os.walk(folder):
        for f in files:
            p = os.path.join(root, f)
            rel = os.path.relpath(p, folder)
            with open(p, "rb") as fh:
                data = fh.read()
            if f.endswith(".json"):
                try:
                    j = scrub(json.loads(data))
                    if rel.startswith("stages" + os.sep) and isinstance(j, dict):
                        # hashes of files that hold wall times (the fit report, the coefficients'
                        # provenance) and the keys made of them: the files themselves are compared
                        for key in ("inputs", "outputs", "key"):
                            j.pop(key, None)
                    data = json.dumps(j, sort_keys=True).encode()
                except ValueError:
                    pass
            if f.endswith((".md", ".html", ".txt")):
                data = b"\n".join(l for l in data.split(b"\n")
                                   if b"freerun 0." not in l and b"s wall" not in l and b"| time |" not in l)
            out[rel] = hashlib.sha256(data).hexdigest()
    return out


def run(binary, args, timeout=600):
    t = time.time()
    r = subprocess.run([binary, *args], cwd=SRC, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
    return r.returncode, r.stdout.decode(errors="replace"), time.time() - t


def leftovers(parent, name):
    return [f for f in os.listdir(parent) if f.startswith("." + name + ".") and f != "." + name + ".lock"]


def trial_set(binary, name, trials, work, rng, report):
    out = os.path.join(work, name)
    rc, text, wall = run(binary, COMMANDS[name](out))
    if rc != 0:
        report(f"{name}: the reference run failed ({rc}):\n{text}")
        return 0, 1
    ref = digest(out)
    rc, text, wall2 = run(binary, COMMANDS[name](out))
    if name not in IN_PLACE:
        wall = min(wall, wall2)  # the second run is warm; a pipeline's skips every stage
    if digest(out) != ref:
        report(f"{name}: two uninterrupted runs differ")
        return 0, 1
    passed = failed = 0
    outcomes = {}
    kills = 0
    for k in range(25 * trials):  # fast commands often finish before the kill
        if kills == trials:
            break
        over_earlier = k % 2 == 0
        if not over_earlier:
            shutil.rmtree(out, ignore_errors=True)
        before = digest(out)
        delay = rng.uniform(0.0, wall)
        p = subprocess.Popen([binary, *COMMANDS[name](out)], cwd=SRC, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, start_new_session=True)
        time.sleep(delay)
        finished = p.poll() is not None
        if not finished:
            os.killpg(p.pid, signal.SIGKILL)
            kills += 1
        p.wait()
        after = digest(out)
        ok = True
        if finished:
            state = "finished"
            ok = after == ref
        elif after == before:
            state = "earlier result" if before else "nothing"
        elif name in IN_PLACE and after is not None and ".freerun-incomplete" in after:
            state = "marked unfinished"
            # a reader refuses it
            rc3, text3, _ = run(binary, ["identify", out, "--vehicle", "cases/bb2/vehicle.json", "-o",
                                         os.path.join(work, "c.json")])
            ok = rc3 == 2 and "unfinished write" in text3
        elif after == ref:
            state = "new result"  # killed after the rename, before the exit
        else:
            state = "PARTIAL"
            ok = False
        # a rerun gives the reference, taking over the stale lock
        rc4, text4, _ = run(binary, COMMANDS[name](out))
        if rc4 != 0 or digest(out) != ref:
            ok = False
            state += ", rerun differs" if rc4 == 0 else f", rerun failed {rc4}: {text4[-300:]}"
        if leftovers(work, name):
            ok = False
            state += f", left {leftovers(work, name)}"
        outcomes[state] = outcomes.get(state, 0) + 1
        if ok:
            passed += 1
        else:
            failed += 1
            report(f"{name} trial {k}: killed at {delay:.2f} s: {state}")
    if kills < trials:
        failed += 1
        report(f"{name}: only {kills} of {trials} runs were killed before they finished")
    report(f"{name}: {passed} of {passed + failed} trials passed, {kills} killed (reference {wall:.2f} s): " +
           ", ".join(f"{v} {k}" for k, v in sorted(outcomes.items())))
    return passed, failed


def concurrency(binary, work, report):
    """A second writer is refused naming the holder; a dead holder's lock is taken over."""
    out = os.path.join(work, "locked")
    lock = os.path.join(work, ".locked.lock")
    failed = 0
    with open(lock, "w") as fh:
        fh.write(f"pid 1\nhost {os.uname().nodename}\nsince 2026-01-01T00:00:00Z\n")
    rc, text, _ = run(binary, COMMANDS["simulate"](out))
    if rc != 2 or "pid 1" not in text or os.path.exists(out):
        failed += 1
        report(f"concurrency: a live holder was not refused ({rc}): {text}")
    dead = subprocess.Popen(["true"])
    dead.wait()
    with open(lock, "w") as fh:
        fh.write(f"pid {dead.pid}\nhost {os.uname().nodename}\nsince 2026-01-01T00:00:00Z\n")
    rc, text, _ = run(binary, COMMANDS["simulate"](out))
    if rc != 0 or os.path.exists(lock) or "stale lock" not in text:
        failed += 1
        report(f"concurrency: a stale lock was not taken over ({rc}): {text}")
    # two writers started together: one writes, the other is refused (or both finish in turn)
    shutil.rmtree(out, ignore_errors=True)
    ps = [subprocess.Popen([binary, *COMMANDS["sweep"](out)], cwd=SRC, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT) for _ in range(2)]
    res = [(p.wait(), p.stdout.read().decode()) for p in ps]
    codes = sorted(r for r, _ in res)
    if codes not in ([0, 2], [0, 0]) or (codes == [0, 2] and not any("being written by pid" in t for _, t in res)):
        failed += 1
        report(f"concurrency: two writers gave {codes}: {[t[-200:] for _, t in res]}")
    report(f"concurrency: {3 - failed} of 3 checks passed (two writers at once: exit statuses {codes})")
    return failed


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("binary")
    a.add_argument("--trials", type=int, default=20)
    a.add_argument("--only", default="simulate,sweep,captive,pipeline")
    a.add_argument("--seed", type=int, default=27)
    o = a.parse_args()
    binary = os.path.abspath(o.binary)
    rng = random.Random(o.seed)
    work = tempfile.mkdtemp(prefix="freerun-kill-")
    failed = 0
    try:
        failed += concurrency(binary, work, print)
        for name in o.only.split(","):
            _, f = trial_set(binary, name, o.trials, work, rng, print)
            failed += f
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("kill tests:", "all passed" if failed == 0 else f"{failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
