#!/usr/bin/python3
"""`dpmsr simulate --engine fast` end to end, as a user runs it.

For each n and thread count, runs the CLI on a generated k-in scenario (the
fast engine benchmark's: in-degree --degree, f = --f, T = 1/4, alpha = 5,
x0 uniform in [-1000, 1000], v0 = 0, synchronous) with --timing, once per
output mode, and reports the run loop's throughput as the CLI measures it
(the `run loop:` line: steps, safety checks and outputs from k = 0 to the
last byte written, not the reading, setup or summary, whose wall time is
reported apart as setup_seconds):

  agent_steps_per_second = n K / loop seconds        (no output)
  rows_per_second        = n (K + 1) / loop seconds  (--csv FILE, --hdf5 FILE:
                           every row of k = 0..K)

and the peak resident memory of the run. The best of --repeat runs. JSON
lines on stdout or --json FILE. Output files go to --out-dir (default: a
temporary folder), and are deleted after each run.

Usage: end_to_end.py --dpmsr PATH [--n N ...] [--steps K] [--threads T ...]
                     [--modes none csv hdf5] [--json FILE]
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time


LOOP = re.compile(r"^run loop: \d+ steps of \d+ agents in ([0-9.]+) s", re.MULTILINE)


def run(cmd, env):
    """Wall seconds, run loop seconds (--timing) and peak RSS (bytes) of one
    run; exits on failure."""
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    seconds = time.perf_counter() - start
    err = proc.stderr.read().decode()
    proc.stderr.close()
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        sys.stderr.write(err)
        sys.exit("error: %s: exit %d" % (" ".join(cmd), proc.returncode))
    loop = LOOP.search(err)
    if not loop:
        sys.exit("error: %s printed no 'run loop:' line:\n%s" % (" ".join(cmd), err))
    return seconds, float(loop.group(1)), usage.ru_maxrss * 1024


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--dpmsr", required=True)
    parser.add_argument("--n", type=int, nargs="+", default=[10**5, 10**6])
    parser.add_argument("--degree", type=int, default=10)
    parser.add_argument("--f", type=int, default=2)
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--modes", nargs="+", default=["none", "csv", "hdf5"],
                        choices=["none", "csv", "hdf5"])
    parser.add_argument("--repeat", type=int, default=3, help="best of this many runs")
    parser.add_argument("--out-dir")
    parser.add_argument("--json")
    args = parser.parse_args()
    for name, value, low in (("--steps", args.steps, 1), ("--repeat", args.repeat, 1),
                             ("--degree", args.degree, 1), ("--f", args.f, 0)):
        if value < low:
            parser.error("%s: must be >= %d, got %d" % (name, low, value))
    if any(t < 1 for t in args.threads):
        parser.error("--threads: every count must be >= 1")
    if any(n <= args.degree for n in args.n):
        parser.error("--n: every n must exceed --degree (%d)" % args.degree)
    if not os.access(args.dpmsr, os.X_OK):
        parser.error("--dpmsr: %s is not an executable" % args.dpmsr)

    out = open(args.json, "w") if args.json else sys.stdout
    tmp = tempfile.mkdtemp(dir=args.out_dir)
    try:
        for n in args.n:
            scenario = os.path.join(tmp, "scenario.json")
            with open(scenario, "w") as fh:
                json.dump({"description": "end_to_end.py: k-in, n = %d" % n,
                           "graph": {"generator": "k-in", "agents": n, "k": args.degree,
                                     "seed": 1},
                           "T": "1/4", "alpha": 5, "f": args.f,
                           "x0": {"generator": "uniform", "lo": -1000, "hi": 1000, "seed": 2},
                           "v0": {"generator": "constant", "value": 0},
                           "steps": args.steps}, fh)
            for threads in args.threads:
                env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_WAIT_POLICY="passive")
                base = [args.dpmsr, "simulate", scenario, "--engine", "fast", "--timing"]
                for mode in args.modes:
                    target = os.path.join(tmp, "out." + ("h5" if mode == "hdf5" else "csv"))
                    extra = [] if mode == "none" else ["--" + mode, target]
                    wall, loop, rss, size = 0, float("inf"), 0, 0
                    for _ in range(args.repeat):
                        seconds, loop_seconds, peak = run(base + extra, env)
                        if loop_seconds < loop:
                            wall, loop, rss = seconds, loop_seconds, peak
                        if mode != "none":
                            size = os.path.getsize(target)
                            os.remove(target)
                    record = {"implementation": "dpmsr simulate --engine fast", "n": n,
                              "degree": args.degree, "f": args.f, "steps": args.steps,
                              "threads": threads, "output": mode, "setup_seconds": wall - loop,
                              "seconds": wall, "loop_seconds": loop, "peak_rss_bytes": rss,
                              "agent_steps_per_second": n * args.steps / loop}
                    if mode != "none":
                        record["rows_per_second"] = n * (args.steps + 1) / loop
                        record["output_bytes"] = size
                    print(json.dumps(record), file=out, flush=True)
    finally:
        shutil.rmtree(tmp)
    return 0


if __name__ == "__main__":
    sys.exit(main())
