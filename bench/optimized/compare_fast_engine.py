#!/usr/bin/env python3
"""Compares fast-engine benchmark results and plots throughput against n.

  compare_fast_engine.py [NEW.json [OLD.json]] [--plot OUT.svg]

Without files, NEW and OLD are the two most recent
bench/results/fast_engine_bench-*.json (Google Benchmark JSON, written by
`fast_engine_bench --benchmark_out=...`). Prints, per benchmark, agent-steps
per second (the median when repetitions were run) in both runs and the
change; with only one result it prints that one. --plot writes an SVG of
agent-steps per second against n (log-log) for the engine (sync, async) and
the roofline kernel of NEW. Standard library only.
"""
import glob
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import throughput_report  # noqa: E402  (the SVG plot, shared)
RESULTS = os.path.join(HERE, "..", "results")


def load(path):
    with open(path) as f:
        data = json.load(f)
    rates = {}
    for b in data["benchmarks"]:
        if "agent_steps_per_s" not in b:
            continue
        name = b.get("run_name", b["name"])
        kind = b.get("aggregate_name", "")
        # Prefer the median of repetitions; fall back to a single run.
        if kind == "median" or (kind == "" and name not in rates):
            rates[name] = b["agent_steps_per_s"]
    return data.get("context", {}), rates


def describe(path, context):
    return "%s (%s, %s, %s CPUs)" % (os.path.basename(path), context.get("date", "?"),
                                     context.get("host_name", "?"), context.get("num_cpus", "?"))


def plot(rates, out):
    series = {"engine, synchronous": r"BM_FastEngine/n:(\d+)/async:0",
              "engine, asynchronous (tau = 5)": r"BM_FastEngine/n:(\d+)/async:1",
              "roofline (gather and sum)": r"BM_Roofline/n:(\d+)"}
    points = {}
    for label, pattern in series.items():
        pts = []
        for name, rate in rates.items():
            m = re.match(pattern + r"(/|$)", name)
            if m:
                pts.append((int(m.group(1)), rate))
        if pts:
            points[label] = sorted(pts)
    if not points:
        sys.exit("no BM_FastEngine/BM_Roofline results to plot")
    throughput_report.plot(points, out, "agents n (in-degree 10, f = 2)")


def main(argv):
    out = None
    if "--plot" in argv:
        i = argv.index("--plot")
        out = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    files = argv or sorted(glob.glob(os.path.join(RESULTS, "fast_engine_bench-*.json")), reverse=True)[:2]
    if not files:
        sys.exit("no results: run fast_engine_bench --benchmark_out=bench/results/fast_engine_bench-DATE.json")
    new_ctx, new = load(files[0])
    print("new:", describe(files[0], new_ctx))
    old = {}
    if len(files) > 1:
        old_ctx, old = load(files[1])
        print("old:", describe(files[1], old_ctx))
    print("%-45s %14s %14s %8s" % ("benchmark", "old /s", "new /s", "change"))
    for name, rate in new.items():
        if name in old:
            print("%-45s %14.4g %14.4g %+7.1f%%" % (name, old[name], rate, 100 * (rate / old[name] - 1)))
        else:
            print("%-45s %14s %14.4g %8s" % (name, "-", rate, ""))
    if out:
        plot(new, out)


if __name__ == "__main__":
    main(sys.argv[1:])
