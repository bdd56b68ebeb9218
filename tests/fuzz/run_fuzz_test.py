#!/usr/bin/env python3
"""fuzz/run_fuzz.py refuses bad input with exit 2 and 'error: OPTION: ...'.

Usage: run_fuzz_test.py PATH/TO/run_fuzz.py
"""

import subprocess
import sys
import tempfile

SCRIPT = sys.argv[1]
# (arguments, the start of the error line)
CASES = [
    (["--target", "nope"], "error: --target: unknown 'nope' (known: scenario, graph, number, "
     "solver_answer, cli, all)"),
    (["--target", "graph", "--target", "x"], "error: --target: unknown 'x'"),
    (["--seconds", "0"], "error: --seconds: must be > 0, got 0"),
    (["--seconds", "-5"], "error: --seconds: must be > 0, got -5"),
    (["--runs", "0"], "error: --runs: must be > 0, got 0"),
    (["--seconds", "3", "--runs", "9"], "error: --runs: give either --seconds or --runs"),
    (["--jobs", "0"], "error: --jobs: must be >= 1, got 0"),
    (["--ci", "--minimize"], "error: --minimize: not with --ci"),
    (["--seconds", "abc"], "run_fuzz.py: error: argument --seconds: invalid float value: 'abc'"),
]


def main():
    failures = 0
    with tempfile.TemporaryDirectory() as empty:
        cases = CASES + [(["--build-dir", empty, "--seconds", "1"],
                          f"error: --build-dir: no fuzz target {empty}/tests/fuzz/fuzz_scenario")]
        for args, expected in cases:
            run = subprocess.run([sys.executable, SCRIPT] + args, capture_output=True, text=True)
            lines = [l for l in run.stderr.splitlines() if "error" in l]
            line = lines[-1] if lines else ""
            if run.returncode != 2 or not line.startswith(expected):
                print(f"FAIL {args}: exit {run.returncode}, stderr {run.stderr!r}; "
                      f"expected exit 2 and {expected!r}")
                failures += 1
    print(f"{len(cases) - failures} of {len(cases)} bad inputs refused as expected")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
