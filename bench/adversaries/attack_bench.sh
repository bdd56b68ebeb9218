#!/usr/bin/env bash
# End-to-end timing of `dpmsr attack` with the worst-case search (exact
# engine, look-ahead 2, 100 steps), as a user runs it: the Fig. 1 graph with
# one malicious agent (f = 1) and the complete graph of 7 agents with two
# (f = 2). Writes one JSON line per run (the attack's own JSON plus
# "seconds", "repetition" and the case) to bench/results/attack_bench-DATE.jsonl
# and prints the medians. Usage: bench/adversaries/attack_bench.sh DPMSR_BINARY [REPETITIONS]
set -euo pipefail
dpmsr=${1:?usage: $0 DPMSR_BINARY [REPETITIONS]}
reps=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mkdir -p "$root/bench/results"
out="$root/bench/results/attack_bench-$(date -u +%Y%m%dT%H%M%SZ).jsonl"
k7=$(mktemp)
trap 'rm -f "$k7"' EXIT
echo "agents 7" > "$k7"
for i in 1 2 3 4 5 6 7; do for j in 1 2 3 4 5 6 7; do
  [ "$i" != "$j" ] && echo "$j $i" >> "$k7"
done; done
run() {  # CASE ARGS...
  local name=$1
  shift
  for rep in $(seq 1 "$reps"); do
    local start end line
    start=$EPOCHREALTIME
    line=$("$dpmsr" attack "$@" --strategy worst-case --horizon 2 --steps 100 --json)
    end=$EPOCHREALTIME
    echo "${line%\}},\"case\":\"$name\",\"repetition\":$rep,\"seconds\":$(awk "BEGIN {print $end - $start}")}" >> "$out"
  done
}
run fig1-f1 "$root/examples/paper-sync-dpmsr.json" --f 1 --malicious 1
run k7-f2 "$k7" --format edgelist --f 2 --malicious 1,2
echo "== $out"
for name in fig1-f1 k7-f2; do
  grep "\"case\":\"$name\"" "$out" | sed 's/.*"seconds":\([0-9.]*\).*/\1/' | sort -n |
    awk -v n="$name" '{a[NR]=$1} END {print n ": median " a[int((NR+1)/2)] " s over " NR " runs"}'
done
