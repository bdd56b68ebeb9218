#!/usr/bin/env bash
# Records what a user sees from every command on fixed inputs, so that a
# change meant to leave behaviour alone can be checked byte for byte:
#   tests/refactor/record_outputs.sh DPMSR_BINARY OUT_DIR
#   (same with the other binary into OTHER_DIR)
#   diff -r OUT_DIR OTHER_DIR
# Wall times are removed from every output (lines and JSON fields that hold
# them); everything else must be identical. Needs nauty-geng.
set -euo pipefail
dpmsr=$(realpath "$1")
out=$2
src=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
cd "$out"

# strip_times: removes fields and lines that hold wall times.
strip_times() {
  sed -E -e 's/"(seconds|wall_seconds|elapsed|elapsed_seconds|time_seconds|cpu_seconds|milliseconds|ms)": ?[0-9.e+-]+/"\1": T/g' \
         -e 's/[0-9]+(\.[0-9]+)? ?(ms|s)\b/T/g'
}

# run NAME COMMAND...: stdout to NAME.out, stderr to NAME.err, exit to NAME.rc
run() {
  local name=$1
  shift
  set +e
  "$@" >"$name.raw" 2>"$name.err.raw"
  echo $? >"$name.rc"
  set -e
  strip_times <"$name.raw" >"$name.out"
  strip_times <"$name.err.raw" >"$name.err"
  rm -f "$name.raw" "$name.err.raw"
}

for example in "$src"/examples/*.json; do
  name=$(basename "$example" .json)
  run "simulate-$name-exact" "$dpmsr" simulate "$example" --csv -
  run "simulate-$name-fast" "$dpmsr" simulate "$example" --engine fast --csv -
  run "simulate-$name-summary" "$dpmsr" simulate "$example"
  run "simulate-$name-decimal" "$dpmsr" simulate "$example" --decimal 12 --every 7 --agents 1,3-4 --csv -
done
run simulate-matrices "$dpmsr" simulate --example paper-sync-dpmsr --verify-matrices
run simulate-bad-steps "$dpmsr" simulate --example paper-sync-dpmsr --steps -1
run simulate-bad-agents "$dpmsr" simulate --example paper-sync-dpmsr --agents 0

nauty-geng -q -c 6 >graphs6.g6
nauty-geng -q 5 >graphs5.g6
run robustness-profile "$dpmsr" robustness --profile --format graph6 graphs6.g6
run robustness-profile-json "$dpmsr" robustness --profile --json --certificate --format graph6 graphs6.g6
run robustness-rs "$dpmsr" robustness --r 2 --s 2 --certificate --format graph6 graphs6.g6
for algorithm in bnb sat exhaustive; do
  run "robustness-$algorithm" "$dpmsr" robustness --profile --algorithm "$algorithm" --format graph6 graphs5.g6
done
run robustness-scenario "$dpmsr" robustness --profile --certificate "$src/examples/paper-sync-dpmsr.json"
run graph-complete "$dpmsr" graph --construction complete --agents 7
run graph-fig1 "$dpmsr" graph --construction fig1
run graph-kin "$dpmsr" graph --construction kin --agents 12 --k 4 --seed 3
"$dpmsr" graph --construction kin --agents 30 --k 6 --seed 1 >kin30.txt
run robustness-kin30 "$dpmsr" robustness --profile --format edgelist kin30.txt

for strategy in constant random necessity inside-trim two-faced worst-case; do
  run "attack-$strategy" "$dpmsr" attack "$src/examples/paper-sync-not-robust.json" --f 1 \
    --strategy "$strategy" --json --out "attack-$strategy.json"
done
run attack-async "$dpmsr" attack "$src/examples/paper-async-dpmsr.json" --f 1 --strategy worst-case \
  --async --tau 2 --json
run verify-sync "$dpmsr" verify graphs5.g6 --theorem sync --f 1 --json
run verify-async "$dpmsr" verify graphs5.g6 --theorem async --f 1 --tau-max 2 --steps 40 --json
run verify-text "$dpmsr" verify graphs5.g6 --theorem sync --f 1
"$dpmsr" verify graphs5.g6 --theorem sync --f 1 --json --steps 30 >verify-lines.json
run verify-summarize "$dpmsr" verify --summarize verify-lines.json
rm verify-lines.json

run reproduce "$dpmsr" reproduce --budget quick --out reproduction
strip_times <reproduction/report.json >reproduction/report.json.stripped
strip_times <reproduction/report.md >reproduction/report.md.stripped
rm -f reproduction/report.json reproduction/report.md
find reproduction -name '*.png' -delete   # gnuplot's PNGs embed nothing stable
