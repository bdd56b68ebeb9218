#!/usr/bin/env bash
# Runs every benchmark binary of BUILD_DIR and stores its JSON output, with
# the machine and date (Google Benchmark's context), as
# bench/results/<binary>-<date>.json. Usage: bench/run_benchmarks.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$here/results"
stamp=$(date -u +%Y%m%dT%H%M%SZ)
for bin in $(find "$build/bench" -type f -executable -name '*_bench' | sort); do
  name=$(basename "$bin")
  out="$here/results/$name-$stamp.json"
  echo "== $name -> ${out#$here/../}"
  "$bin" --benchmark_out="$out" --benchmark_out_format=json
done
