#!/usr/bin/env bash
# Plots the median time of the largest-r computation of ER(n, 0.5) digraphs
# against n for the exhaustive baseline, the branch and bound, the portfolio
# (branch and bound + SAT) and CBC on the Usevitch-Panagou MILP (the MaxR
# family of robustness_bench).
# Usage: bench/robustness/plot.sh RESULTS.json OUT.svg
set -euo pipefail
json=${1:?usage: $0 RESULTS.json OUT.svg}
out=${2:?usage: $0 RESULTS.json OUT.svg}
tsv=$(mktemp)
python3 - "$json" > "$tsv" <<'PY'
import collections, json, re, statistics, sys
data = json.load(open(sys.argv[1]))
t = collections.defaultdict(list)
for b in data["benchmarks"]:
    name = re.sub(r"/(iterations:\d+|real_time)", "", b["name"])
    m = re.match(r"MaxR/(\w+)/(\d+)/\d+$", name)
    if m and not b.get("error_occurred") and int(b["decided"]):
        t[(m.group(1), int(m.group(2)))].append(b["real_time"] / 1000.0)
algs = ["exhaustive", "bnb", "portfolio", "cbc"]
for n in sorted({n for _, n in t}):
    row = [str(n)] + [f"{statistics.median(t[(a, n)]):.6g}" if (a, n) in t else "NaN" for a in algs]
    print("\t".join(row))
PY
gnuplot <<GP
set terminal svg size 720,480
set output "$out"
set logscale y
set xlabel "agents n (Erdos-Renyi p = 0.5)"
set ylabel "median seconds for the largest r (3 seeds)"
set key top left
set datafile missing "NaN"
plot "$tsv" using 1:2 with linespoints title "exhaustive (LeBlanc-Koutsoukos, tabulated)", \
     "$tsv" using 1:3 with linespoints title "branch and bound (ours)", \
     "$tsv" using 1:4 with linespoints title "portfolio: branch and bound + SAT (ours, default)", \
     "$tsv" using 1:5 with linespoints title "CBC 2.10 on the Usevitch-Panagou MILP"
GP
rm -f "$tsv"
echo "wrote $out"
