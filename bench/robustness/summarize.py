#!/usr/bin/env python3
"""Summarizes robustness_bench JSON output: per family (the benchmark name
without its last component, the seed) the number of graphs, how many were
decided within the time limit, median and maximum wall time, median CPU
time (the wall/CPU gap shows load from other jobs); for Profile16
the per-seed speed-ups of bnb and portfolio over plain and exhaustive. Usage: summarize.py FILE..."""
import collections
import json
import re
import statistics
import sys

rows = []
context = None
for path in sys.argv[1:]:
    with open(path) as f:
        data = json.load(f)
    context = context or data["context"]
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            continue
        b["name"] = re.sub(r"/(iterations:\d+|real_time)", "", b["name"])
        rows.append(b)

print(f"machine: {context['host_name']}, {context['num_cpus']} CPUs at "
      f"{context['mhz_per_cpu']} MHz; date {context['date']}")
print()
print("| family | graphs | decided | median s | max s | median cpu s |")
print("|---|---|---|---|---|---|")
families = collections.defaultdict(list)
for b in rows:
    families[b["name"].rsplit("/", 1)[0]].append(b)
for fam in sorted(families):
    bs = families[fam]
    secs = [b["real_time"] / 1000.0 for b in bs]  # unit ms
    cpu = [b["cpu_time"] / 1000.0 for b in bs]
    decided = sum(int(b["decided"]) for b in bs)
    print(f"| {fam} | {len(bs)} | {decided} | {statistics.median(secs):.4g} | "
          f"{max(secs):.4g} | {statistics.median(cpu):.4g} |")

def by_seed(prefix):
    return {b["name"].rsplit("/", 1)[1]: b for b in rows if b["name"].startswith(prefix)}


for fast, other in (("bnb", "plain"), ("bnb", "exhaustive"),
                    ("portfolio", "plain"), ("portfolio", "exhaustive")):
    bb = by_seed(f"Profile16/{fast}/")
    ot = by_seed(f"Profile16/{other}/")
    seeds = sorted(set(ot) & set(bb), key=int)
    if not seeds:
        continue
    agree = all(ot[s]["value"] == bb[s]["value"] for s in seeds)
    ratios = [ot[s]["real_time"] / bb[s]["real_time"] for s in seeds]
    print()
    print(f"Profile16: {fast} vs {other} on {len(seeds)} graphs (profiles agree: {agree}): "
          f"speed-up median {statistics.median(ratios):.3g}x, min {min(ratios):.3g}x, "
          f"max {max(ratios):.3g}x; median times "
          f"{statistics.median(ot[s]['real_time'] for s in seeds):.4g} ms vs "
          f"{statistics.median(bb[s]['real_time'] for s in seeds):.4g} ms")
