#!/usr/bin/python3
"""The double engine's throughput report: every benchmark of the fast engine
in one run, its targets checked, a plot of throughput against n.

Runs, on this machine and in this order (each on an otherwise idle machine
is the intended use):
  1. fast_engine_bench (BUILD/bench/optimized) on 1 and on 2 threads
     (OMP_NUM_THREADS, OMP_WAIT_POLICY=passive): the engine on every kernel
     path, the gather-and-sum roofline, the naive baseline;
  2. numpy_step.py bench: the same synchronous step in NumPy;
  3. end_to_end.py: `dpmsr simulate --engine fast` without output, with
     --csv and with --hdf5;
  4. fast_engine_memory at n = 10^6, tau = 5 (peak bytes per edge).
Writes bench/results/throughput-STAMP.json (every raw result with the
machine context), the plot (SVG, --plot) and prints a Markdown report: the
figures and each target with its measured value and verdict.

Usage: throughput_report.py --build BUILD [--plot OUT.svg] [--quick]
       throughput_report.py --from RESULTS.json [--plot OUT.svg]
--quick: n up to 10^5 and one run of each end-to-end case, to try the
script. Each benchmark is one Google Benchmark run (its iterations over at
least 0.5 s), not repetitions: the whole report takes about 12 minutes.
"""

import argparse
import datetime
import json
import math
import os
import platform
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "..", "results")
NS = [10**3, 10**4, 10**5, 10**6, 10**7]


def bench_json(binary, threads, filt, extra):
    """Google Benchmark JSON of `binary` run with `threads` threads."""
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as fh:
        out = fh.name
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_WAIT_POLICY="passive")
    cmd = [binary, "--benchmark_filter=" + filt, "--benchmark_out=" + out,
           "--benchmark_out_format=json"] + extra
    print("==", "OMP_NUM_THREADS=%d" % threads, " ".join(cmd), file=sys.stderr, flush=True)
    subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL)
    with open(out) as fh:
        data = json.load(fh)
    os.remove(out)
    return data


def json_lines(cmd):
    print("==", " ".join(cmd), file=sys.stderr, flush=True)
    run = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, text=True)
    return [json.loads(line) for line in run.stdout.splitlines() if line.strip()]


def collect(args):
    bench = os.path.join(args.build, "bench", "optimized", "fast_engine_bench")
    memory = os.path.join(args.build, "bench", "optimized", "fast_engine_memory")
    dpmsr = os.path.join(args.build, "cli", "dpmsr")
    for path in (bench, memory, dpmsr):
        if not os.access(path, os.X_OK):
            sys.exit("error: --build: %s is not built" % path)
    ns = [n for n in NS if n <= (10**5 if args.quick else NS[-1])]
    small = "|".join(str(n) for n in ns if n <= 10**6)
    # One thread: every path, the roofline and the naive baseline up to 10^6;
    # two threads: the scalar and the best path (paths 0 and 1); 10^7 on
    # both with those two paths (its setup alone takes tens of seconds).
    runs = [(1, "BM_(FastEnginePath/n:(%s)/|Roofline/n:(%s)/|Naive/)" % (small, small)),
            (2, "BM_(FastEnginePath/n:(%s)/async:./path:[01]/|Roofline/n:(%s)/)" % (small, small))]
    if not args.quick:
        big = "BM_(FastEnginePath/n:10000000/async:0/path:[01]/|Roofline/n:10000000/)"
        runs += [(1, big), (2, big)]
    raw = {"date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
           "machine": platform.node(), "engine": {}}
    for threads, filt in runs:
        data = bench_json(bench, threads, filt, [])
        merged = raw["engine"].setdefault(str(threads), {"context": data["context"],
                                                         "benchmarks": []})
        merged["benchmarks"] += data["benchmarks"]
    raw["numpy"] = json_lines(["/usr/bin/python3", os.path.join(HERE, "numpy_step.py"), "bench",
                               "--n"] + [str(n) for n in ns if n <= 10**6])
    raw["end_to_end"] = json_lines(
        ["/usr/bin/python3", os.path.join(HERE, "end_to_end.py"), "--dpmsr", dpmsr, "--n"] +
        [str(n) for n in ns if n >= 10**5 and n <= 10**6] + (["--repeat", "1"] if args.quick else []))
    mem_n = "100000" if args.quick else "1000000"
    print("==", memory, mem_n, file=sys.stderr, flush=True)
    mem = subprocess.run([memory, mem_n, "1"], check=True, stdout=subprocess.PIPE, text=True)
    raw["memory"] = mem.stdout
    return raw


def rates(data):
    """{(benchmark name without threads, label): agent-steps/s (median)}."""
    out = {}
    for b in data["benchmarks"]:
        if "agent_steps_per_s" not in b:
            continue
        kind = b.get("aggregate_name", "")
        if kind not in ("", "median"):
            continue
        # UseRealTime() appends /real_time to every name.
        name = b.get("run_name", b["name"]).removesuffix("/real_time")
        out[name] = (b["agent_steps_per_s"], b.get("label", ""), b.get("roofline_ratio"))
    return out


def series(raw):
    """Named point lists (n, agent-steps/s) for the plot and the report."""
    lines = {}
    for threads, data in raw["engine"].items():
        for name, (rate, label, _) in rates(data).items():
            m = re.match(r"BM_FastEnginePath/n:(\d+)/async:(\d)/path:\d+/k:(\d+)/f:(\d+)", name)
            if m and m.group(2) == "0" and m.group(3) == "10":
                key = "engine %s, %s thread%s" % (label, threads, "s" if threads != "1" else "")
                lines.setdefault(key, []).append((int(m.group(1)), rate))
            m = re.match(r"BM_Roofline/n:(\d+)", name)
            if m:
                key = "roofline, %s thread%s" % (threads, "s" if threads != "1" else "")
                lines.setdefault(key, []).append((int(m.group(1)), rate))
            m = re.match(r"BM_Naive/n:(\d+)", name)
            if m and threads == "1":
                lines.setdefault("naive baseline, 1 thread", []).append((int(m.group(1)), rate))
    for r in raw["numpy"]:
        lines.setdefault("NumPy", []).append((r["n"], r["agent_steps_per_second"]))
    for r in raw["end_to_end"]:
        if r["output"] == "none":
            key = "dpmsr simulate, %d thread%s" % (r["threads"], "s" if r["threads"] != 1 else "")
            lines.setdefault(key, []).append((r["n"], r["agent_steps_per_second"]))
    return {k: sorted(v) for k, v in lines.items()}


def plot(lines, out, xlabel="agents n (in-degree 10, f = 2, synchronous)"):
    """An SVG of agent-steps/s against n, log-log: one line per series."""
    palette = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
               "#7f7f7f", "#bcbd22", "#17becf", "#393b79", "#637939", "#8c6d31", "#843c39"]
    pts = [p for v in lines.values() for p in v]
    w, h, left, bottom, top, right = 820, 480, 80, 50, 20, 300
    x0 = math.floor(min(math.log10(n) for n, _ in pts))
    x1 = math.ceil(max(math.log10(n) for n, _ in pts))
    y0 = math.floor(min(math.log10(r) for _, r in pts))
    y1 = math.ceil(max(math.log10(r) for _, r in pts))
    x1, y1 = max(x1, x0 + 1), max(y1, y0 + 1)

    def px(n):
        return left + (math.log10(n) - x0) / (x1 - x0) * (w - left - right)

    def py(r):
        return h - bottom - (math.log10(r) - y0) / (y1 - y0) * (h - bottom - top)

    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" '
           'font-family="sans-serif" font-size="12">' % (w, h),
           '<rect width="100%" height="100%" fill="white"/>']
    for e in range(x0, x1 + 1):
        x = px(10**e)
        svg.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/>' % (x, top, x, h - bottom))
        svg.append('<text x="%.1f" y="%d" text-anchor="middle">1e%d</text>' % (x, h - bottom + 18, e))
    for e in range(y0, y1 + 1):
        y = py(10**e)
        svg.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (left, y, w - right, y))
        svg.append('<text x="%d" y="%.1f" text-anchor="end">1e%d</text>' % (left - 6, y + 4, e))
    svg.append('<text x="%d" y="%d" text-anchor="middle">%s</text>' %
               ((left + w - right) / 2, h - 12, xlabel))
    svg.append('<text x="16" y="%d" transform="rotate(-90 16 %d)" text-anchor="middle">'
               'agent-steps per second</text>' % ((top + h - bottom) / 2, (top + h - bottom) / 2))
    for k, (label, points) in enumerate(sorted(lines.items())):
        c = palette[k % len(palette)]
        dash = ' stroke-dasharray="5,3"' if "2 threads" in label else ""
        if len(points) > 1:
            svg.append('<polyline fill="none" stroke="%s" stroke-width="2"%s points="%s"/>' %
                       (c, dash, " ".join("%.1f,%.1f" % (px(n), py(r)) for n, r in points)))
        for n, r in points:
            svg.append('<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (px(n), py(r), c))
        svg.append('<rect x="%d" y="%d" width="12" height="12" fill="%s"/>' %
                   (w - right + 12, top + 4 + 18 * k, c))
        svg.append('<text x="%d" y="%d">%s</text>' % (w - right + 30, top + 15 + 18 * k, label))
    svg.append("</svg>")
    with open(out, "w") as fh:
        fh.write("\n".join(svg) + "\n")
    print("plot written to", out, file=sys.stderr)


def report(raw):
    """Markdown: per-path figures at 10^5 and 10^6, and the targets."""
    print("## Throughput (%s, %s)\n" % (raw["date"], raw["machine"]))
    print("| benchmark | threads | path | agent-steps/s | roofline ratio |")
    print("|---|---|---|---|---|")
    table = {}
    for threads, data in sorted(raw["engine"].items()):
        for name, (rate, label, ratio) in sorted(rates(data).items()):
            table[(threads, name)] = (rate, label, ratio)
            if "FastEnginePath" in name or "Roofline" in name or "Naive" in name:
                print("| %s | %s | %s | %.3g M | %s |" % (name, threads, label or "-", rate / 1e6,
                                                          "%.2f" % ratio if ratio else "-"))
    best = {}
    for (threads, name), (rate, label, ratio) in table.items():
        m = re.match(r"BM_FastEnginePath/n:(\d+)/async:(\d)/path:\d+/k:(\d+)/f:(\d+)", name)
        if m:
            key = (threads,) + tuple(int(g) for g in m.groups())
            if key not in best or rate > best[key][0]:
                best[key] = (rate, label, ratio)

    print("\n| target | measured | met |\n|---|---|---|")

    def line(text, value, ok):
        print("| %s | %s | %s |" % (text, value, "yes" if ok else "**no**"))

    for threads in ("1", "2"):
        b = best.get((threads, 10**6, 0, 10, 2))
        if b:
            line("sync n = 10^6, k = 10, f = 2, %s thread(s): >= 60%% of the roofline" % threads,
                 "%.2f (%s)" % (b[2], b[1]), b[2] >= 0.6)
        b = best.get((threads, 10**6, 0, 20, 5))
        if b:
            line("k = 20, f = 5, n = 10^6, %s thread(s): >= 40%% of the roofline" % threads,
                 "%.2f (%s)" % (b[2], b[1]), b[2] >= 0.4)
        s, a = best.get((threads, 10**6, 0, 10, 2)), best.get((threads, 10**6, 1, 10, 2))
        if s and a:
            line("async tau = 5 >= 60%% of sync, n = 10^6, %s thread(s)" % threads,
                 "%.2f" % (a[0] / s[0]), a[0] / s[0] >= 0.6)
    naive = table.get(("1", "BM_Naive/n:100000"))
    b = best.get(("1", 10**5, 0, 10, 2))
    if naive and b:
        line(">= 20x the naive baseline, n = 10^5, 1 thread", "%.1fx" % (b[0] / naive[0]),
             b[0] / naive[0] >= 20)
    numpy = [r for r in raw["numpy"] if r["n"] == 10**6]
    b = best.get(("1", 10**6, 0, 10, 2))
    if numpy and b:
        ratio = b[0] / numpy[0]["agent_steps_per_second"]
        line(">= 50x NumPy, n = 10^6, 1 thread", "%.0fx" % ratio, ratio >= 50)
    for r in raw["end_to_end"]:
        if r["n"] != 10**6:
            continue
        b = best.get((str(r["threads"]), 10**6, 0, 10, 2))
        if r["output"] == "none" and b:
            ratio = r["agent_steps_per_second"] / b[0]
            line("dpmsr simulate, no output, n = 10^6, %d thread(s): >= 80%% of the engine" %
                 r["threads"], "%.2f" % ratio, ratio >= 0.8)
        if r["output"] == "csv":
            line("--csv, n = 10^6, %d thread(s): >= 5 M rows/s" % r["threads"],
                 "%.2f M" % (r["rows_per_second"] / 1e6), r["rows_per_second"] >= 5e6)
        if r["output"] == "hdf5":
            print("| --hdf5, n = 10^6, %d thread(s) (no target) | %.2f M rows/s | - |" %
                  (r["threads"], r["rows_per_second"] / 1e6))
    m = re.search(r"peak \(VmHWM\): ([0-9.]+) B/edge", raw.get("memory", ""))
    if m:
        line("peak memory < 64 bytes per edge, n = 10^6, tau = 5", m.group(1) + " B",
             float(m.group(1)) < 64)
    else:
        print("\nfast_engine_memory printed:\n```\n%s```" % raw.get("memory", ""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--build")
    group.add_argument("--from", dest="source")
    parser.add_argument("--plot")
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    if args.source:
        with open(args.source) as fh:
            raw = json.load(fh)
    else:
        raw = collect(args)
        os.makedirs(RESULTS, exist_ok=True)
        stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
        path = os.path.join(RESULTS, "throughput-%s%s.json" % (stamp, "-quick" if args.quick else ""))
        with open(path, "w") as fh:
            json.dump(raw, fh, indent=1)
        print("results written to", os.path.relpath(path), file=sys.stderr)
    if args.plot:
        plot(series(raw), args.plot)
    report(raw)
    return 0


if __name__ == "__main__":
    sys.exit(main())
