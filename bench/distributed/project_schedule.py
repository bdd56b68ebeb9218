#!/usr/bin/env python3
"""Usage: project_schedule.py --costs BENCH.json [BENCH.json ...] --graphs N
                              --robust-share F --ranks P [P ...] [--seed S]

Projects a family of N graphs on P ranks (docs/scale-out.md) from measured
per-graph costs: the one-process runs of scale_out_bench.py, their
per-graph seconds split into cheap graphs (under 1 s: the non-robust ones,
one necessity run) and costly ones (the robust ones). Assumes the family's
graphs cost like the measured ones of the same kind, a share F of them
costly, independent of their order in the input. Simulates rank 0's
guided schedule (distributed/distribution.h: a batch of the remaining
items over 4 per rank, 1..16; rank 0 computes too) over 200,000 items
drawn from that mixture with a 1 ms round trip per batch, scaled to P
ranks, and prints the CPU total for N graphs, the simulated efficiency
(total work / (P x makespan)) and the projected wall time.
"""

import argparse
import heapq
import json
import random

parser = argparse.ArgumentParser()
parser.add_argument("--costs", nargs="+", required=True)
parser.add_argument("--graphs", type=int, required=True)
parser.add_argument("--robust-share", type=float, required=True)
parser.add_argument("--ranks", type=int, nargs="+", required=True)
parser.add_argument("--seed", type=int, default=1)
args = parser.parse_args()

cheap, costly = [], []
for path in args.costs:
    for s in json.load(open(path))["one_process"]["per_graph_seconds"]:
        (cheap if s < 1 else costly).append(s)
mean = (1 - args.robust_share) * sum(cheap) / len(cheap) + args.robust_share * sum(costly) / len(
    costly)
print(f"measured: {len(cheap)} cheap graphs (mean {sum(cheap) / len(cheap) * 1e3:.1f} ms), "
      f"{len(costly)} costly (mean {sum(costly) / len(costly):.2f} s, max {max(costly):.1f} s)")
total = mean * args.graphs
print(f"{args.graphs} graphs, {args.robust_share:.0%} costly: mean {mean:.3f} s a graph, "
      f"{total / 3600:.3g} CPU hours")

rng = random.Random(args.seed)
SIM_ITEMS = 200_000
ROUND_TRIP = 1e-3
for ranks in args.ranks:
    items = [rng.choice(costly) if rng.random() < args.robust_share else rng.choice(cheap)
             for _ in range(SIM_ITEMS)]
    free = [(0.0, r) for r in range(ranks)]  # (time the rank asks, rank)
    heapq.heapify(free)
    next_item, busy = 0, 0.0
    makespan = 0.0
    while next_item < SIM_ITEMS:
        t, r = heapq.heappop(free)
        size = max(1, min(16, (SIM_ITEMS - next_item) // (4 * ranks)))
        work = sum(items[next_item:next_item + size])
        next_item += size
        busy += work
        done = t + ROUND_TRIP + work
        makespan = max(makespan, done)
        heapq.heappush(free, (done, r))
    efficiency = busy / (ranks * makespan)
    print(f"{ranks} ranks: simulated efficiency {efficiency:.3f}; projected wall "
          f"{total / ranks / efficiency / 86400:.1f} days")
