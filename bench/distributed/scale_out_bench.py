#!/usr/bin/env python3
"""Usage: scale_out_bench.py --build BUILD_DIR --graphs FILE --name NAME
                             [--format digraph6|graph6] [--np 2] [--out JSON]
                             [--options "VERIFY OPTIONS"]
                             [--runs one_process,dynamic,static]
                             [--outputs PREFIX]

`dpmsr verify FILE --theorem sync --f 1 --json` in one process, on
`mpirun -np NP` ranks (dynamic balancing), and as NP static shards
(`--shard I/NP`, the NP processes side by side), one after the other on
this machine (docs/scale-out.md); --options adds verify options to every
run (for example the checks of a recorded run), --runs picks the runs,
--outputs keeps each run's verify output (PREFIX-one_process.jsonl,
PREFIX-dynamic.jsonl, PREFIX-static-I.jsonl). Prints and stores (--out, JSON) for each:
the wall time, and per rank or shard the busy time (dynamic: the ranks'
"note: ranks:" line; static: the sum of each shard's per-graph seconds)
and the slowest busy time over the mean; the CPU seconds of all its
processes; the parallel efficiency T1 / (NP T_NP) in wall time, and in
CPU (one process's CPU over the run's, divided by the slowest busy over
the mean: what an idle machine would see); the per-graph seconds of the one-process run (for the projection of
docs/scale-out.md); and the load average before and after each run (the
machine is shared: a loaded machine slows every run, not only this one).
"""

import argparse
import json
import os
import re
import resource
import subprocess
import tempfile
import time

parser = argparse.ArgumentParser()
parser.add_argument("--build", required=True)
parser.add_argument("--graphs", required=True)
parser.add_argument("--name", required=True)
parser.add_argument("--format", default="digraph6")
parser.add_argument("--np", type=int, default=2)
parser.add_argument("--out")
parser.add_argument("--options", default="")
parser.add_argument("--runs", default="one_process,dynamic,static")
parser.add_argument("--outputs")
args = parser.parse_args()
RUNS = args.runs.split(",")
for run in RUNS:
    if run not in ("one_process", "dynamic", "static"):
        parser.error(f"--runs: unknown run {run!r} (one_process, dynamic, static)")

DPMSR = os.path.join(args.build, "cli", "dpmsr")
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
VERIFY = ["verify", args.graphs, "--format", args.format, "--theorem", "sync", "--f", "1",
          "--json"] + args.options.split()


def load():
    return round(os.getloadavg()[0], 2)


def children_cpu():
    """The CPU seconds (user + system) of every child waited for so far."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def per_graph_seconds(out):
    return [json.loads(line)["seconds"] for line in out.splitlines()
            if line and "summary" not in json.loads(line)]


def keep(run, text):
    """Writes a run's verify output to PREFIX-RUN.jsonl under --outputs."""
    if args.outputs:
        with open(f"{args.outputs}-{run}.jsonl", "w") as f:
            f.write(text)


def one_process():
    before, start = load(), time.monotonic()
    r = subprocess.run([DPMSR] + VERIFY, stdout=subprocess.PIPE, check=True, text=True)
    wall = time.monotonic() - start
    keep("one_process", r.stdout)
    seconds = per_graph_seconds(r.stdout)
    return {"wall": wall, "busy": [sum(seconds)], "load": [before, load()],
            "per_graph_seconds": seconds}


def dynamic():
    before, start = load(), time.monotonic()
    r = subprocess.run(["mpirun", "--oversubscribe", "-np", str(args.np), DPMSR] + VERIFY,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=True, text=True,
                       env=ENV)
    wall = time.monotonic() - start
    keep("dynamic", r.stdout)
    note = next(line for line in r.stderr.splitlines() if line.startswith("note: ranks:"))
    busy = [float(b) for b in re.findall(r"items, ([0-9.]+) s busy", note)]
    cpu = [float(c) for c in re.findall(r"busy \(([0-9.]+) s CPU\)", note)]
    items = [int(i) for i in re.findall(r": (\d+) items", note)]
    return {"wall": wall, "busy": busy, "work_cpu": cpu, "items": items, "load": [before, load()]}


def static():
    before, start = load(), time.monotonic()
    # Each shard's output to a file of its own: a pipe left unread while
    # another shard is waited for would stall it.
    outputs = [tempfile.TemporaryFile("w+") for _ in range(args.np)]
    procs = [subprocess.Popen([DPMSR] + VERIFY + ["--shard", f"{i}/{args.np}"], stdout=out)
             for i, out in enumerate(outputs)]
    walls = [None] * args.np
    while None in walls:
        for i, p in enumerate(procs):
            if walls[i] is None and p.poll() is not None:
                walls[i] = time.monotonic() - start
        time.sleep(0.05)
    busy = []
    for i, out in enumerate(outputs):
        out.seek(0)
        text = out.read()
        keep(f"static-{i}", text)
        busy.append(sum(per_graph_seconds(text)))
    return {"wall": max(walls), "shard_walls": walls, "busy": busy, "load": [before, load()]}


def imbalance(run):
    mean = sum(run["busy"]) / len(run["busy"])
    return max(run["busy"]) / mean if mean > 0 else None


results = {"name": args.name, "graphs": args.graphs, "np": args.np, "options": args.options,
           "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
           "machine": os.uname().nodename, "cores": os.cpu_count(),
           "revision": subprocess.run([DPMSR, "--version"], stdout=subprocess.PIPE,
                                      text=True).stdout.strip()}
for name, run in [("one_process", one_process), ("dynamic", dynamic), ("static", static)]:
    if name not in RUNS:
        continue
    cpu = children_cpu()
    results[name] = run()
    results[name]["cpu"] = children_cpu() - cpu
    results[name]["slowest_over_mean"] = imbalance(results[name])
    print(name, {k: v for k, v in results[name].items() if k != "per_graph_seconds"}, flush=True)
# On a shared machine the wall times measure the load as much as the run:
# the CPU form, one process's CPU over the ranks' (all their processes'),
# shows the cost of distributing, and the slowest busy rank over the mean
# the cost of balance; their quotient is the efficiency an idle machine
# would see.
for name in ["dynamic", "static"]:
    if "one_process" not in results or name not in results:
        continue
    results[f"efficiency_{name}"] = results["one_process"]["wall"] / (
        args.np * results[name]["wall"])
    cpu_share = results["one_process"]["cpu"] / results[name]["cpu"]
    results[f"cpu_efficiency_{name}"] = cpu_share
    results[f"idle_efficiency_{name}"] = cpu_share / results[name]["slowest_over_mean"]
    print("{}: efficiency (wall) {:.3f}, (CPU / balance) {:.3f}".format(
        name, results[f"efficiency_{name}"], results[f"idle_efficiency_{name}"]))
if args.out:
    with open(args.out, "w") as f:
        json.dump(results, f, indent=1)
        f.write("\n")
