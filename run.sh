#!/usr/bin/env bash
# The project's one entry script. On a fresh Debian machine (as root) it
# installs the Debian packages that are missing, configures and builds, and
# runs what it is asked:
#   ./run.sh main    the main job: the paper's example, then the reproduction
#                    of every claim of the paper (dpmsr reproduce, quick
#                    budget) into results/reproduction/
#   ./run.sh reproduction-docs   the full budget into docs/reproduction/ and
#                    its report into docs/reproduction.md (after the marker)
#   ./run.sh test    the whole test suite (ctest: unit, property, reproduce)
#                    and, built by clang under ASan + UBSan, the unit tests
#                    and the fuzz targets' CI budget
#   ./run.sh bench   the benchmarks, results to bench/results/
#   ./run.sh fuzz-long [MINUTES]   every fuzz target under ASan + UBSan for
#                    MINUTES each (default 5), two side by side, with the
#                    generated deep and huge inputs (tests/fuzz/run_fuzz.py --deep);
#                    the figures to build/asan-ubsan/fuzz-long.json
#   ./run.sh check-format   fails when a source differs from clang-format's
#                    output (.clang-format)
# Property budgets: RC_PARAMS="seed=N max_success=M" ./run.sh test overrides
# the seeded CI budget (see README). DPMSR_WERROR=ON makes compiler warnings
# errors (CI sets it).
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential cmake pkg-config git python3 libeigen3-dev libboost-dev
          libgmp-dev librapidcheck-dev libgtest-dev libbenchmark-dev
          nlohmann-json3-dev libcli11-dev libfmt-dev libcadical-dev nauty gnuplot-nox
          coinor-cbc clasp clang-format libz3-dev clang libfuzzer-14-dev libomp-dev
          libhwy-dev libhdf5-dev python3-numpy pybind11-dev python3-dev python3-networkx
          python3-pytest libopenmpi-dev openmpi-bin)
JOBS=$(nproc)

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "== installing: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

build() {  # build PRESET
  cmake --preset "$1" -DDPMSR_WERROR="${DPMSR_WERROR:-OFF}" >/dev/null
  cmake --build --preset "$1" -j "$JOBS"
}

# stage NAME COMMAND...: runs the command and prints its wall time.
stage() {
  local name=$1 start=$SECONDS
  shift
  "$@"
  echo "== stage '$name': $((SECONDS - start)) s"
}

case "${1:-}" in
  main)
    install_packages
    build release
    mkdir -p results
    echo "== The paper's synchronous example (Section sect: simulations), exact engine"
    build/release/cli/dpmsr simulate --example paper-sync-dpmsr --verify-matrices \
      --csv results/paper-sync-dpmsr.csv
    echo "== trajectory written to results/paper-sync-dpmsr.csv"
    echo "== Every claim of the paper (dpmsr reproduce, quick budget)"
    build/release/cli/dpmsr reproduce --budget quick --out results/reproduction
    echo "== report: results/reproduction/report.md (table, findings, figures) and report.json"
    echo "== figures: results/reproduction/figures/*.png and *.svg; counterexamples and"
    echo "   scenarios: results/reproduction/evidence/ (each reruns with dpmsr simulate or"
    echo "   dpmsr robustness); the committed full-budget report is docs/reproduction.md"
    ;;
  reproduction-docs)
    install_packages
    build release
    rm -rf docs/reproduction
    build/release/cli/dpmsr reproduce --budget full --out docs/reproduction
    # docs/reproduction.md keeps its discussion up to the marker line; the
    # report follows it, its links made relative to docs/.
    python3 - <<'PY'
import re
marker = "<!-- The report of the full budget follows; ./run.sh reproduction-docs rewrites it. -->"
doc = open("docs/reproduction.md", encoding="utf-8").read()
head = doc.split(marker)[0]
report = open("docs/reproduction/report.md", encoding="utf-8").read()
report = report.split("\n", 1)[1]  # its title: the document has one
report = re.sub(r"\]\((figures|evidence)/", r"](reproduction/\1/", report)
open("docs/reproduction.md", "w", encoding="utf-8").write(head + marker + "\n" + report)
PY
    rm docs/reproduction/report.md
    echo "== docs/reproduction.md and docs/reproduction/ rewritten"
    ;;
  test)
    install_packages
    stage "release build" build release
    stage "release tests" ctest --preset release -j "$JOBS"
    echo "== unit tests and fuzz targets under AddressSanitizer and UndefinedBehaviorSanitizer"
    stage "asan-ubsan build" build asan-ubsan
    stage "asan-ubsan tests" ctest --preset asan-ubsan -j "$JOBS"
    ;;
  check-format)
    install_packages
    git ls-files '*.cc' '*.h' | xargs clang-format --dry-run --Werror
    echo "== every source is formatted (.clang-format)"
    ;;
  bench)
    install_packages
    build release
    bench/run_benchmarks.sh build/release
    bench/adversaries/attack_bench.sh build/release/cli/dpmsr
    /usr/bin/python3 bench/optimized/throughput_report.py --build build/release \
      --plot docs/benchmarks-throughput.svg
    ;;
  fuzz-long)
    minutes=${2:-5}
    case "$minutes" in
      '' | *[!0-9]* | 0) echo "error: MINUTES: must be a whole number >= 1, got '$minutes'" >&2
                         exit 2 ;;
    esac
    install_packages
    cmake --preset asan-ubsan -DDPMSR_WERROR="${DPMSR_WERROR:-OFF}" >/dev/null
    cmake --build --preset asan-ubsan -j "$JOBS" --target fuzz_scenario fuzz_graph fuzz_number \
      fuzz_solver_answer fuzz_cli
    tests/fuzz/run_fuzz.py --build-dir build/asan-ubsan --target all --seconds $((minutes * 60)) \
      --jobs 2 --deep --report build/asan-ubsan/fuzz-long.json
    ;;
  *)
    echo "usage: $0 main|test|bench|check-format|reproduction-docs|fuzz-long [MINUTES]" >&2
    exit 2
    ;;
esac
