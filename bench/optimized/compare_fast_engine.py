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
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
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
    colours = ["#1f77b4", "#ff7f0e", "#2ca02c"]
    points = {}
    for label, pattern in series.items():
        pts = []
        for name, rate in rates.items():
            m = re.match(pattern + r"(/|$)", name)
            if m:
                pts.append((int(m.group(1)), rate))
        points[label] = sorted(pts)
    all_pts = [p for pts in points.values() for p in pts]
    if not all_pts:
        sys.exit("no BM_FastEngine/BM_Roofline results to plot")
    w, h, left, bottom, top, right = 640, 400, 80, 50, 20, 230
    xs = [math.log10(n) for n, _ in all_pts]
    ys = [math.log10(r) for _, r in all_pts]
    x0, x1 = math.floor(min(xs)), math.ceil(max(xs))
    y0, y1 = math.floor(min(ys)), math.ceil(max(ys))
    if x1 == x0:
        x1 += 1
    if y1 == y0:
        y1 += 1

    def px(n):
        return left + (math.log10(n) - x0) / (x1 - x0) * (w - left - right)

    def py(r):
        return h - bottom - (math.log10(r) - y0) / (y1 - y0) * (h - bottom - top)

    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" '
           'font-size="12">' % (w, h), '<rect width="100%" height="100%" fill="white"/>']
    for e in range(x0, x1 + 1):
        x = px(10 ** e)
        svg.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/>' % (x, top, x, h - bottom))
        svg.append('<text x="%.1f" y="%d" text-anchor="middle">1e%d</text>' % (x, h - bottom + 18, e))
    for e in range(y0, y1 + 1):
        y = py(10 ** e)
        svg.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (left, y, w - right, y))
        svg.append('<text x="%d" y="%.1f" text-anchor="end">1e%d</text>' % (left - 6, y + 4, e))
    svg.append('<text x="%d" y="%d" text-anchor="middle">agents n</text>' % ((left + w - right) / 2, h - 12))
    svg.append('<text x="16" y="%d" transform="rotate(-90 16 %d)" text-anchor="middle">agent-steps per second'
               '</text>' % ((top + h - bottom) / 2, (top + h - bottom) / 2))
    for k, (label, pts) in enumerate(points.items()):
        c = colours[k]
        if len(pts) > 1:
            svg.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' %
                       (c, " ".join("%.1f,%.1f" % (px(n), py(r)) for n, r in pts)))
        for n, r in pts:
            svg.append('<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (px(n), py(r), c))
        svg.append('<rect x="%d" y="%d" width="12" height="12" fill="%s"/>' % (w - right + 12, top + 10 + 20 * k, c))
        svg.append('<text x="%d" y="%d">%s</text>' % (w - right + 30, top + 21 + 20 * k, label))
    svg.append("</svg>")
    with open(out, "w") as f:
        f.write("\n".join(svg) + "\n")
    print("plot written to", out)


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
