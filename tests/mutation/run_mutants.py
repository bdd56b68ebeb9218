#!/usr/bin/env python3
"""The mutation harness: builds each mutant of tests/mutation/mutants.json in
its own copy of the source tree, runs the tests named for it, and writes the
kill matrix.

A mutant is the patch tests/mutation/patches/<name>.diff: a unified diff of one
source file. Every hunk's old lines (context and removed lines) must occur in
that file exactly once, wherever they have moved to; otherwise the harness
refuses the mutant before any build (exit status 2, naming the mutant, the
file and the hunk), so a change to the code cannot silently drop a mutant.
Every patch is checked on every run, the selected mutants or not.

Each mutant gets BUILD_ROOT/<name>/source, a copy of the tree (the files git
lists, tracked or not ignored) with its patch applied, and the build tree
BUILD_ROOT/<name>/build. Both are kept: later runs rewrite only the files
whose content changed and rebuild incrementally, only the targets the
mutant's tests need. Before the mutants, the same tests run on an unmutated
tree (--baseline, default build/release) and must pass there: a test that
fails without a mutant kills nothing.

Exit status: 0 when every mutant was killed (or, with --check, every patch
applies), 1 when one survived or a build or run failed, 2 on bad input
(options, mutants.json, a patch that does not apply).

Examples:
  tests/mutation/run_mutants.py                      every mutant; docs/mutation.md
  tests/mutation/run_mutants.py --mutant trim_strict one mutant, no report
  tests/mutation/run_mutants.py --ci --no-baseline   the subset ctest runs
  tests/mutation/run_mutants.py --check              every patch applies; no build
"""

import argparse
import datetime
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
MUTANTS = os.path.join(HERE, "mutants.json")
PATCHES = os.path.join(HERE, "patches")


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
    p.add_argument("--check", action="store_true",
                   help="only check that every mutant's patch applies; build nothing")
    p.add_argument("--report", metavar="FILE",
                   help="write the kill matrix (Markdown) here; default docs/mutation.md "
                        "when every mutant runs, else none")
    args = p.parse_args(argv)
    if args.ci and args.mutant:
        p.error("--ci and --mutant exclude each other")
    return args


def read_patch(name):
    """Returns (file, hunks) of patches/<name>.diff, each hunk (line, old, new):
    the patch's line number of its @@ header and its old and new lines. The
    patch is `git diff FILE` or `diff -u` output with a/ and b/ prefixes."""
    rel = os.path.relpath(os.path.join(PATCHES, name + ".diff"), SOURCE)
    try:
        with open(os.path.join(SOURCE, rel), encoding="utf-8") as f:
            lines = f.read().splitlines(keepends=True)
    except OSError as e:
        raise InputError(f"mutant '{name}': {rel}: {e.strerror}")
    start = 0  # git's header lines
    while start < len(lines) and lines[start].startswith(("diff --git ", "index ")):
        start += 1
    head = lines[start:start + 2]
    if (len(head) < 2 or not head[0].startswith("--- a/") or
            not head[1].startswith("+++ b/") or head[0][6:] != head[1][6:]):
        raise InputError(f"mutant '{name}': {rel}: not a unified diff of one file "
                         "(--- a/FILE, +++ b/FILE, hunks)")
    file = head[0][6:].rstrip("\n")
    hunks = []
    for number, line in enumerate(lines[start + 2:], start + 3):
        if line.startswith("@@ "):
            hunks.append((number, [], []))
        elif hunks and line[:1] in (" ", "-", "+"):
            if line[0] != "+":
                hunks[-1][1].append(line[1:])
            if line[0] != "-":
                hunks[-1][2].append(line[1:])
        else:
            raise InputError(f"mutant '{name}': {rel}:{number}: not a hunk line: "
                             f"{line.rstrip()!r}")
    if not hunks or any(old == new for _, old, new in hunks):
        raise InputError(f"mutant '{name}': {rel}: a hunk that changes nothing")
    return file, hunks


def mutated_text(name):
    """Returns (file, the file's text with the mutant's patch applied) for the
    file in SOURCE; raises InputError when a hunk matches it at no place or at
    more than one."""
    file, hunks = read_patch(name)
    patch = os.path.relpath(os.path.join(PATCHES, name + ".diff"), SOURCE)
    try:
        with open(os.path.join(SOURCE, file), encoding="utf-8") as f:
            text = f.read().splitlines(keepends=True)
    except OSError as e:
        raise InputError(f"mutant '{name}': {patch} no longer applies: {file}: {e.strerror}")
    for n, (line, old, new) in enumerate(hunks, 1):
        at = [i for i in range(len(text) - len(old) + 1) if text[i:i + len(old)] == old]
        if len(at) != 1:
            where = "matches nowhere" if not at else f"matches at {len(at)} places"
            raise InputError(f"mutant '{name}': {patch} no longer applies to {file}: "
                             f"hunk {n} (line {line} of the patch) {where}")
        text[at[0]:at[0] + len(old)] = new
    return file, "".join(text)


def load_mutants():
    """Reads mutants.json and applies every mutant's patch in memory: m["file"] is
    the file it changes, m["text"] that file mutated. Raises InputError naming
    every mutant whose patch does not apply, one per line."""
    with open(MUTANTS, encoding="utf-8") as f:
        data = json.load(f)
    names = set()
    stale = []
    for m in data["mutants"]:
        for key in ("name", "change", "tests"):
            if key not in m:
                raise InputError(f"{MUTANTS}: a mutant lacks '{key}': {m}")
        if m["name"] in names:
            raise InputError(f"{MUTANTS}: mutant '{m['name']}' is listed twice")
        names.add(m["name"])
        try:
            m["file"], m["text"] = mutated_text(m["name"])
        except InputError as e:
            stale.append(str(e))
        for t in m.get("ci_tests", []):
            if t not in m["tests"]:
                raise InputError(f"mutant '{m['name']}': ci test {t} is not among its tests")
    if stale:
        raise InputError("\n".join(stale))
    orphans = sorted(set(f[:-len(".diff")] for f in os.listdir(PATCHES)
                         if f.endswith(".diff")) - names)
    if orphans:
        raise InputError(f"{os.path.relpath(PATCHES, SOURCE)}: "
                         f"{', '.join(o + '.diff' for o in orphans)} belong to no mutant "
                         f"of {os.path.relpath(MUTANTS, SOURCE)}")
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


def source_files():
    """The files of the source tree as git lists them (tracked, or untracked
    and not ignored), relative to SOURCE."""
    try:
        out = subprocess.check_output(["git", "-C", SOURCE, "ls-files", "-z", "--cached",
                                       "--others", "--exclude-standard"])
    except (OSError, subprocess.CalledProcessError) as e:
        raise RuntimeError(f"git ls-files in {SOURCE} failed ({e}); the harness copies "
                           "the files of a git checkout")
    files = sorted(set(f for f in out.decode("utf-8").split("\0") if f))
    return [f for f in files if os.path.isfile(os.path.join(SOURCE, f))]


def sync_copy(copy, files, mutant):
    """Makes copy hold exactly files as in SOURCE, with mutant's file replaced by
    its mutated text. Writes only the files whose content differs (so their
    modification time tells an incremental build what changed) and removes the
    files that are no longer in the list."""
    for rel in files:
        target = os.path.join(copy, rel)
        if rel == mutant["file"]:
            content = mutant["text"].encode("utf-8")
        else:
            with open(os.path.join(SOURCE, rel), "rb") as f:
                content = f.read()
        try:
            with open(target, "rb") as f:
                if f.read() == content:
                    continue
        except FileNotFoundError:
            os.makedirs(os.path.dirname(target), exist_ok=True)
        with open(target, "wb") as f:
            f.write(content)
        shutil.copymode(os.path.join(SOURCE, rel), target)
    keep = set(files)
    for root, _, names in os.walk(copy):
        for name in names:
            path = os.path.join(root, name)
            if os.path.relpath(path, copy) not in keep:
                os.remove(path)


def build(source, tree, targets, jobs, log):
    """Configures tree from source (once) and builds targets; returns (ok, seconds)."""
    start = time.monotonic()
    if not os.path.isfile(os.path.join(tree, "CMakeCache.txt")):
        os.makedirs(tree, exist_ok=True)
        cmd = ["cmake", "-S", source, "-B", tree, "-DCMAKE_BUILD_TYPE=Release",
               "-DDPMSR_BUILD_BENCHMARKS=OFF"]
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
        "Each mutant is a realistic mistake: the patch `tests/mutation/patches/<name>.diff` "
        "of the file named, which the harness applies to its own copy of the source tree "
        "and builds there (the production code carries no mutant). The tests named for it "
        "run against it; a mutant is killed when at least one of them fails. Before the "
        "mutants, the same tests passed on the unmutated code. The mutants and their tests "
        "are listed in `tests/mutation/mutants.json`; a patch that no longer applies (a hunk "
        "matching its file at no place or at several) is refused before any build, "
        "naming the mutant and the file. `ctest -L mutation` runs the subset marked `ci` "
        "(its `ci_tests` only) and checks that every patch applies.",
        "",
        f"Regenerate: `{command}` (a copy of the tree and a build tree per mutant under "
        "build/mutants/, reused by later runs).",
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
        for line in str(e).splitlines():
            print(f"run_mutants: error: {line}", file=sys.stderr)
        return 2
    if args.check:
        print(f"== every patch of the {len(data['mutants'])} mutants applies")
        return 0
    try:
        files = source_files()
    except RuntimeError as e:
        print(f"run_mutants: error: {e}", file=sys.stderr)
        return 1
    os.makedirs(args.build_root, exist_ok=True)
    start = time.monotonic()
    all_tests = []
    for m in chosen:
        all_tests += [t for t in m["tests"] if t not in all_tests]
    if not args.no_baseline:
        log = os.path.join(args.build_root, "baseline.log")
        open(log, "w").close()
        print(f"== baseline: {len(all_tests)} tests in {args.baseline}", flush=True)
        ok, _ = build(SOURCE, args.baseline, targets_of(data, all_tests), args.jobs, log)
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
        copy = os.path.join(args.build_root, m["name"], "source")
        tree = os.path.join(args.build_root, m["name"], "build")
        os.makedirs(tree, exist_ok=True)
        log = os.path.join(tree, "mutation.log")
        open(log, "w").close()
        print(f"== [{n}/{len(chosen)}] {m['name']}: building", flush=True)
        start_build = time.monotonic()
        sync_copy(copy, files, m)
        ok, _ = build(copy, tree, targets_of(data, m["tests"]), args.jobs, log)
        build_seconds = time.monotonic() - start_build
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
