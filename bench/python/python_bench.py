#!/usr/bin/python3
"""The Python module against the CLI on the same work (docs/benchmarks.md).

1. simulate(engine="fast") on a generated k-in scenario of --agents agents
   (in-degree 10, f = 2, T = 1/4, alpha = 5, x0 uniform in [-1000, 1000],
   as bench/optimized/end_to_end.py), --steps steps, every step written into
   the NumPy arrays x and v, against `dpmsr simulate --engine fast --timing`
   with --hdf5 (every step written too) and without output: the module's
   wall time of the call (with the graph's generation and the set-up) and
   its run loop's (result.loop_seconds, measured as --timing measures it),
   against the CLI's `run loop:` time; and the same with only k = 0 and the
   last step written (every=K, --every K). The best of --repeat runs each.
2. robustness(G) (the portfolio's full profile) on each graph of the
   25-agent benchmark family (Erdos-Renyi digraphs, p in 0.3, 0.5, 0.8,
   seeds 1..10: bench/robustness Profile25), as a NetworkX DiGraph, against
   the in-process time `dpmsr robustness --json` reports for the same graph:
   the best of --repeat runs each, and the difference.

Usage: PYTHONPATH=build/release/python bench/python/python_bench.py
           --dpmsr build/release/cli/dpmsr [--agents N] [--steps K] [--repeat R]
           [--json FILE]
Prints one JSON line per measurement and a summary per part.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

import networkx as nx

import dpmsr

LOOP = re.compile(r"^run loop: \d+ steps of \d+ agents in ([0-9.]+) s", re.MULTILINE)


def cli_loop_seconds(cmd):
    err = subprocess.run(cmd, capture_output=True, text=True, check=True).stderr
    return float(LOOP.search(err).group(1))


def bench_simulate(args, emit):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "scenario.json")
        with open(path, "w") as fh:
            json.dump({"graph": {"generator": "k-in", "agents": args.agents, "k": 10, "seed": 1},
                       "T": "1/4", "alpha": 5, "f": 2,
                       "x0": {"generator": "uniform", "lo": -1000, "hi": 1000, "seed": 2},
                       "v0": {"generator": "constant", "value": 0}, "steps": args.steps}, fh)
        base = [args.dpmsr, "simulate", path, "--engine", "fast", "--timing"]
        h5 = os.path.join(tmp, "out.h5")
        cli_none = min(cli_loop_seconds(base) for _ in range(args.repeat))
        cli_hdf5 = []
        for _ in range(args.repeat):
            cli_hdf5.append(cli_loop_seconds(base + ["--hdf5", h5]))
            os.remove(h5)
        scenario = dpmsr.Scenario.from_json(path)
        walls, loops = [], []
        for _ in range(args.repeat):
            start = time.perf_counter()
            result = dpmsr.simulate(scenario, engine="fast")
            walls.append(time.perf_counter() - start)
            loops.append(result.loop_seconds)
            assert result.x.shape == (args.steps + 1, args.agents)
            del result
        loop = min(loops)
        # Only k = 0 and the last step written: the run loop without the
        # arrays' cost.
        sparse = min(dpmsr.simulate(scenario, engine="fast", every=args.steps).loop_seconds
                     for _ in range(args.repeat))
        cli_sparse = []
        for _ in range(args.repeat):
            cli_sparse.append(cli_loop_seconds(base + ["--hdf5", h5, "--every", str(args.steps)]))
            os.remove(h5)
        record = {"part": "simulate", "agents": args.agents, "steps": args.steps,
                  "module_loop_seconds_first_and_last": sparse,
                  "cli_loop_seconds_hdf5_first_and_last": min(cli_sparse),
                  "module_first_and_last_vs_cli_no_output": sparse / cli_none - 1,
                  "module_call_seconds": min(walls), "module_loop_seconds": loop,
                  "cli_loop_seconds_no_output": cli_none,
                  "cli_loop_seconds_hdf5": min(cli_hdf5),
                  "module_loop_vs_cli_no_output": loop / cli_none - 1,
                  "module_loop_vs_cli_hdf5": loop / min(cli_hdf5) - 1}
        emit(record)


def graph_of(args, p, seed):
    text = subprocess.run([args.dpmsr, "graph", "--construction", "er", "--agents", "25", "--p",
                           str(p), "--seed", str(seed)], capture_output=True, text=True,
                          check=True).stdout
    g = nx.DiGraph()
    g.add_nodes_from(range(1, 26))
    for line in text.splitlines():
        fields = line.split()
        if len(fields) == 2 and all(f.isdigit() for f in fields):
            g.add_edge(int(fields[0]), int(fields[1]))
    return text, g


def bench_robustness(args, emit):
    diffs = []
    for p in (0.3, 0.5, 0.8):
        for seed in range(1, 11):
            text, g = graph_of(args, p, seed)
            cli, module, answer = [], [], None
            for _ in range(args.repeat):
                line = json.loads(subprocess.run(
                    [args.dpmsr, "robustness", "-", "--format", "edgelist", "--json"],
                    input=text, capture_output=True, text=True, check=True).stdout)
                cli.append(line["seconds"])
                start = time.perf_counter()
                result = dpmsr.robustness(g)
                module.append(time.perf_counter() - start)
                assert result.profile == {int(r): s for r, s in line["profile"].items()}
                answer = result.profile
            diff = min(module) - min(cli)
            diffs.append(diff)
            emit({"part": "robustness", "p": p, "seed": seed, "profile": answer,
                  "cli_seconds": min(cli), "module_seconds": min(module),
                  "difference_ms": 1000 * diff})
    emit({"part": "robustness summary", "graphs": len(diffs),
          "max_difference_ms": 1000 * max(diffs), "min_difference_ms": 1000 * min(diffs),
          "within_1_ms": sum(abs(d) <= 1e-3 for d in diffs)})


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--dpmsr", required=True)
    parser.add_argument("--agents", type=int, default=10**6)
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--parts", nargs="+", default=["simulate", "robustness"])
    parser.add_argument("--json")
    args = parser.parse_args()
    out = open(args.json, "w") if args.json else None

    def emit(record):
        line = json.dumps(record)
        print(line, flush=True)
        if out:
            print(line, file=out, flush=True)

    emit({"machine": os.uname().nodename, "cpus": os.cpu_count(),
          "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())})
    if "simulate" in args.parts:
        bench_simulate(args, emit)
    if "robustness" in args.parts:
        bench_robustness(args, emit)
    return 0


if __name__ == "__main__":
    sys.exit(main())
