#!/usr/bin/env python3
"""The mutation harness: builds each mutant of tests/mutation/mutants.json in
its own build tree, runs the tests named for it, and writes the kill matrix.

A mutant is a block under `#if defined(DPMSR_MUTANT_<NAME>)` in the file that
mutants.json names; CMake compiles it in when configured with
-DDPMSR_MUTANT=<name>. Each mutant's tree (BUILD_ROOT/<name>) is configured
once and rebuilt incrementally on later runs, only for the targets its tests
need. Before the mutants, the same tests run on an unmutated tree (--baseline,
default build/release) and must pass there: a test that fails without a
mutant kills nothing.

Exit status: 0 when every mutant was killed, 1 when one survived or a build or
run failed, 2 on bad input.

Examples:
  tests/mutation/run_mutants.py                      every mutant; docs/mutation.md
  tests/mutation/run_mutants.py --mutant trim_strict one mutant, no report
  tests/mutation/run_mutants.py --ci --no-baseline   the subset ctest runs
"""

import argparse
import datetime
import json
import os
import platform
import re
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
MUTANTS = os.path.join(HERE, "mutants.json")


class InputError(Exception):
    pass


def positive_int(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"need a positive integer, got '{text}'")
    if value < 1:
        raise argparse.ArgumentTypeError(f"need a positive integer, got '{text}'")
    return value


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("--mutant", action="append", default=[], metavar="NAME",
                   help="run this mutant (repeatable); default: every mutant")
    p.add_argument("--ci", action="store_true",
                   help="run the CI subset (mutants marked ci, their ci_tests only)")
    p.add_argument("--build-root", default=os.path.join(SOURCE, "build", "mutants"),
                   help="one build tree per mutant under this folder (default build/mutants)")
    p.add_argument("--baseline", default=os.path.join(SOURCE, "build", "release"),
                   help="the unmutated build tree the tests must pass in first "
                        "(default build/release; configured as Release when absent)")
    p.add_argument("--no-baseline", action="store_true",
                   help="skip the baseline run (when the caller has just run the tests)")
    p.add_argument("--jobs", type=positive_int, default=os.cpu_count() or 1,
                   help="parallel build and test jobs (default: the number of cores)")
    p.add_argument("--report", metavar="FILE",
                   help="write the kill matrix (Markdown) here; default docs/mutation.md "
                        "when every mutant runs, else none")
    args = p.parse_args(argv)
    if args.ci and args.mutant:
        p.error("--ci and --mutant exclude each other")
    return args


def load_mutants():
    with open(MUTANTS, encoding="utf-8") as f:
        data = json.load(f)
    names = set()
    for m in data["mutants"]:
        for key in ("name", "file", "change", "tests"):
            if key not in m:
                raise InputError(f"{MUTANTS}: a mutant lacks '{key}': {m}")
        if m["name"] in names:
            raise InputError(f"{MUTANTS}: mutant '{m['name']}' is listed twice")
        names.add(m["name"])
        symbol = "DPMSR_MUTANT_" + m["name"].upper()
        path = os.path.join(SOURCE, m["file"])
        if not os.path.isfile(path):
            raise InputError(f"mutant '{m['name']}': file {m['file']} does not exist")
        with open(path, encoding="utf-8") as f:
            if f"defined({symbol})" not in f.read():
                raise InputError(f"mutant '{m['name']}': {m['file']} has no block "
                                 f"under #if defined({symbol})")
        for t in m.get("ci_tests", []):
            if t not in m["tests"]:
                raise InputError(f"mutant '{m['name']}': ci test {t} is not among its tests")
    return data


def select(data, args):
    mutants = data["mutants"]
    if args.ci:
        chosen = [dict(m, tests=m.get("ci_tests", m["tests"])) for m in mutants if m.get("ci")]
        if not chosen:
            raise InputError(f"{MUTANTS}: no mutant is marked ci")
        return chosen
    if not args.mutant:
        return mutants
    by_name = {m["name"]: m for m in mutants}
    unknown = [n for n in args.mutant if n not in by_name]
    if unknown:
        raise InputError(f"--mutant: unknown mutant {', '.join(unknown)} "
                         f"(known: {', '.join(sorted(by_name))})")
    return [by_name[n] for n in args.mutant]


def run(cmd, log, cwd=None):
    """Runs cmd with its output appended to the file log; returns the exit status."""
    with open(log, "a", encoding="utf-8") as out:
        out.write("$ " + " ".join(cmd) + "\n")
        out.flush()
        return subprocess.call(cmd, stdout=out, stderr=subprocess.STDOUT, cwd=cwd)


def build(tree, mutant, targets, jobs, log):
    """Configures tree (once) and builds targets; returns (ok, seconds)."""
    start = time.monotonic()
    if not os.path.isfile(os.path.join(tree, "CMakeCache.txt")):
        os.makedirs(tree, exist_ok=True)
        cmd = ["cmake", "-S", SOURCE, "-B", tree, "-DCMAKE_BUILD_TYPE=Release",
               "-DDPMSR_BUILD_BENCHMARKS=OFF", f"-DDPMSR_MUTANT={mutant or ''}"]
        if run(cmd, log) != 0:
            return False, time.monotonic() - start
    ok = run(["cmake", "--build", tree, "-j", str(jobs), "--target", *targets], log) == 0
    return ok, time.monotonic() - start


def run_tests(tree, tests, jobs, log):
    """Runs the ctest tests of tree; returns ({test: (passed, seconds)}, seconds)."""
    start = time.monotonic()
    junit = os.path.join(tree, "mutation-junit.xml")
    if os.path.exists(junit):
        os.remove(junit)
    regex = "^(" + "|".join(re.escape(t) for t in tests) + ")$"
    run(["ctest", "--test-dir", tree, "-R", regex, "-j", str(jobs), "--output-on-failure",
         "--output-junit", junit], log)
    results = {}
    if os.path.exists(junit):
        for case in ET.parse(junit).getroot().iter("testcase"):
            results[case.get("name")] = (case.get("status") == "run",
                                         float(case.get("time", "0")))
    missing = [t for t in tests if t not in results]
    if missing:
        raise RuntimeError(f"{tree}: ctest ran no test named {', '.join(missing)} "
                           f"(see {log})")
    return results, time.monotonic() - start


def targets_of(data, tests):
    out = []
    for t in tests:
        for target in data.get("test_targets", {}).get(t, [t]):
            if target not in out:
                out.append(target)
    return out


def git(*args):
    try:
        return subprocess.check_output(["git", "-C", SOURCE, *args], text=True,
                                       stderr=subprocess.DEVNULL).strip()
    except (OSError, subprocess.CalledProcessError):
        return ""


def machine():
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{os.cpu_count()} cores, {model}"


def write_report(path, records, command, seconds):
    tests = []
    for r in records:
        for t in r["tests"]:
            if t not in tests:
                tests.append(t)
    commit = git("rev-parse", "--short", "HEAD")
    if git("status", "--porcelain", "--untracked-files=no"):
        commit += " with uncommitted changes"
    killed = sum(1 for r in records if r["killed_by"])
    lines = [
        "# Mutation testing: the kill matrix",
        "",
        "Each mutant is a realistic mistake compiled into its own build tree "
        "(`-DDPMSR_MUTANT=<name>` turns on the block under "
        "`#if defined(DPMSR_MUTANT_<NAME>)` in the file named; a normal build compiles "
        "none). The tests named for it run against it; a mutant is killed when at least "
        "one of them fails. Before the mutants, the same tests passed on the unmutated "
        "code. The mutants and their tests are listed in `tests/mutation/mutants.json`; "
        "`ctest -L mutation` runs the subset marked `ci` (its `ci_tests` only).",
        "",
        f"Regenerate: `{command}` (one tree per mutant under build/mutants/, reused by later "
        "runs).",
        "",
        f"Generated {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC on commit "
        f"{commit}, machine: {machine()}; {seconds / 60:.0f} min in all.",
        "",
        f"**{killed} of {len(records)} mutants killed.**",
        "",
        "K: the test failed on the mutant (killed it); .: it ran and passed; blank: not run. "
        "build s, tests s: this run's wall times (a build is incremental when the mutant's tree "
        "existed; a killing test often stops at its first failure).",
        "",
        "| mutant | file | " + " | ".join(f"`{t}`" for t in tests) + " | build s | tests s |",
        "|---|---|" + "---|" * len(tests) + "---:|---:|",
    ]
    for r in records:
        cells = []
        for t in tests:
            if t not in r["results"]:
                cells.append("")
            else:
                cells.append("." if r["results"][t][0] else "K")
        lines.append(f"| `{r['name']}` | {r['file']} | " + " | ".join(cells) +
                     f" | {r['build_seconds']:.0f} | {r['test_seconds']:.0f} |")
    kills = []
    for t in tests:
        ran = [r for r in records if t in r["results"]]
        kills.append(f"{sum(1 for r in ran if not r['results'][t][0])}/{len(ran)}")
    lines.append("| killed / run | | " + " | ".join(kills) + " | | |")
    ci = [f"`{r['name']}` ({', '.join(r.get('ci_tests', r['tests']))})" for r in records
          if r.get("ci")]
    if ci:
        lines += ["", "The CI subset (`ctest -L mutation`): " + ", ".join(ci) + "."]
    lines += ["", "## The mutants", ""]
    for r in records:
        verdict = ("killed by " + ", ".join(f"`{t}`" for t in r["killed_by"])
                   if r["killed_by"] else "**survived**")
        lines.append(f"- `{r['name']}` ({r['file']}): {r['change']}. {verdict}.")
        if r.get("note"):
            lines.append(f"  {r['note']}")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


def main(argv):
    try:
        args = parse_args(argv)
        data = load_mutants()
        chosen = select(data, args)
    except (InputError, json.JSONDecodeError) as e:
        print(f"run_mutants: error: {e}", file=sys.stderr)
        return 2
    os.makedirs(args.build_root, exist_ok=True)
    start = time.monotonic()
    all_tests = []
    for m in chosen:
        all_tests += [t for t in m["tests"] if t not in all_tests]
    if not args.no_baseline:
        log = os.path.join(args.build_root, "baseline.log")
        open(log, "w").close()
        print(f"== baseline: {len(all_tests)} tests in {args.baseline}", flush=True)
        ok, _ = build(args.baseline, None, targets_of(data, all_tests), args.jobs, log)
        if not ok:
            print(f"run_mutants: error: the baseline build failed (see {log})", file=sys.stderr)
            return 1
        results, _ = run_tests(args.baseline, all_tests, args.jobs, log)
        failing = [t for t, (passed, _) in results.items() if not passed]
        if failing:
            print(f"run_mutants: error: without a mutant {', '.join(failing)} already fail "
                  f"(see {log})", file=sys.stderr)
            return 1
    records = []
    status = 0
    for n, m in enumerate(chosen, 1):
        tree = os.path.join(args.build_root, m["name"])
        os.makedirs(tree, exist_ok=True)
        log = os.path.join(tree, "mutation.log")
        open(log, "w").close()
        print(f"== [{n}/{len(chosen)}] {m['name']}: building", flush=True)
        ok, build_seconds = build(tree, m["name"], targets_of(data, m["tests"]), args.jobs, log)
        if not ok:
            print(f"run_mutants: error: mutant {m['name']} did not build (see {log})",
                  file=sys.stderr)
            return 1
        results, test_seconds = run_tests(tree, m["tests"], args.jobs, log)
        killed_by = [t for t in m["tests"] if not results[t][0]]
        records.append(dict(m, results=results, killed_by=killed_by,
                            build_seconds=build_seconds, test_seconds=test_seconds))
        verdict = "killed by " + ", ".join(killed_by) if killed_by else "SURVIVED"
        print(f"   {verdict} (build {build_seconds:.0f} s, tests {test_seconds:.0f} s)",
              flush=True)
        if not killed_by:
            status = 1
    report = args.report
    if report is None and not args.ci and not args.mutant:
        report = os.path.join(SOURCE, "docs", "mutation.md")
    if report:
        command = "tests/mutation/run_mutants.py" + (" " + " ".join(argv) if argv else "")
        write_report(report, records, command, time.monotonic() - start)
        print(f"== kill matrix: {report}")
    survivors = [r["name"] for r in records if not r["killed_by"]]
    print(f"== {len(records) - len(survivors)} of {len(records)} mutants killed" +
          (f"; survived: {', '.join(survivors)}" if survivors else ""))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
