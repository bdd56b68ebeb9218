#!/usr/bin/env python3
"""Runs the fuzz targets (tests/fuzz/targets/) with libFuzzer, and minimises the corpus.

Usage:
  tests/fuzz/run_fuzz.py [--build-dir DIR] [--target NAME ...] [--seconds S | --runs N]
                   [--jobs J] [--ci] [--minimize] [--deep] [--report FILE]

Needs a build with DPMSR_FUZZ=ON (the `fuzz` preset: build/fuzz, the
default; or `asan-ubsan`). Each target starts from its hand-written seeds
tests/fuzz/seeds/NAME/ and the corpus grown by earlier runs tests/fuzz/corpus/NAME/, with
the dictionary tests/fuzz/dictionaries/NAME.dict, writes the new inputs it finds
into a work folder, and stops after S seconds or N executions. Limits of every run: 2048 MB of memory, 10 s per input.

  --ci        the CI budget: the work folder is temporary and the committed
              seeds and corpus are not changed.
  --minimize  after the run, merges the corpus and the new inputs into the
              smallest set with the same coverage (libFuzzer -merge=1) and
              replaces tests/fuzz/corpus/NAME/ with it; the seeds stay as written.
  --deep      the long budget for depth and size: each target also starts
              from inputs generated here (deep_inputs: values nested 99 to
              10^5 deep, tokens, keys, lines and argument lists of 10^4 to
              10^5 bytes, none committed) and may grow any
              input to DEEP_MAX_LEN (256 KB) instead of MAX_LEN, so that
              libFuzzer mutates inputs of the depth and size the
              huge_inputs_test gives the commands. ./run.sh fuzz-long runs it.

A finding (crash, leak, timeout, out of memory, a target's "fuzz finding")
is copied to tests/fuzz/regressions/NAME/, where ctest fuzz_replay_NAME replays it
in every build from the next configure on: commit it with the fix. Prints per
target the executions, executions per second, coverage (libFuzzer's cov and
ft), corpus size and findings; --report writes them as JSON.

Exit status: 0 no finding, 1 a finding, 2 bad input (unknown target,
non-positive --seconds or --runs, no fuzz build).
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))  # the source tree
TARGETS = ["scenario", "graph", "number", "solver_answer", "cli"]
RSS_LIMIT_MB = 2048
TIMEOUT_S = 10
# The longest input each target is given: a scenario file of 16 KB covers
# every section; the others are line formats and argument lists.
MAX_LEN = {"scenario": 16384, "graph": 4096, "number": 512, "solver_answer": 4096, "cli": 1024}
# The longest input with --deep: above the largest generated input.
DEEP_MAX_LEN = 262144
ARTIFACT = re.compile(r"^(crash|leak|timeout|oom|slow-unit)-")


def nested(depth, inner="1"):
    """A JSON list nested `depth` deep around `inner`."""
    return "[" * depth + inner + "]" * depth


def deep_inputs(target):
    """The generated inputs of --deep for `target`: name -> bytes. Each is
    within DEEP_MAX_LEN; the depths straddle the reader's limit of 100
    (model/exact_json.h) and go far beyond it, the sizes beyond MAX_LEN."""
    depths = [99, 100, 101, 1000, 10**4, 10**5]
    long = 10**5
    out = {}
    if target == "scenario":
        def scenario(**fields):
            s = {"agents": "3", "edges": "[[1,2],[2,1],[2,3],[3,2],[1,3],[3,1]]", "T": '"0.1"',
                 "alpha": "15", "f": "0", "x0": "[1,2,3]", "v0": "[0,0,0]", "steps": "2"}
            s.update(fields)
            return "{" + ",".join(f'"{k}":{v}' for k, v in s.items()) + "}"
        for d in depths:
            out[f"x0-entry-nested-{d}"] = scenario(x0=f"[1,2,{nested(d)}]")
            out[f"description-nested-{d}"] = scenario(description=nested(d, '"a"'))
            out[f"malicious-nested-{d}"] = scenario(malicious='{"1":' + nested(d, "{}") + "}")
            # 6 bytes a level: at most 4 * 10^4 levels.
            objects = min(d, 4 * 10**4)
            out[f"objects-nested-{objects}"] = '{"a":' * objects + "1" + "}" * objects
        out["long-description"] = scenario(description='"' + "d" * long + '"')
        out["long-key"] = scenario(**{"k" * long: "1"})
        out["long-number"] = scenario(x0="[1,2," + "7" * long + "]")
        out["long-decimal"] = scenario(x0="[1,2,0." + "7" * long + "]")
        out["long-fraction"] = scenario(T='"1/' + "7" * long + '"')
        out["many-edges"] = scenario(agents="300", x0='{"generator":"constant","value":1}',
                                     v0='{"generator":"constant","value":0}',
                                     edges="[" + ",".join(
                                         f"[{1 + i % 300},{1 + (i * 7 + 1) % 300}]"
                                         for i in range(10**4)) + "]")
    elif target == "number":
        for d in depths:
            out[f"nested-{d}"] = nested(d)
        out["long-integer"] = "7" * long
        out["long-decimal"] = "0." + "7" * long
        out["long-string"] = '"' + "7" * long + '"'
        out["long-fraction"] = '"1/' + "7" * long + '"'
        out["long-exponent"] = '"1e' + "9" * long + '"'
    elif target == "graph":
        # The first byte chooses the format: '1' an edge list, '2' graph6,
        # '3' digraph6 (graph_fuzz.cc).
        out["edgelist-many-words"] = "1" + "1 2\n" + "3 " * (long // 2) + "\n"
        out["edgelist-long-agent"] = "1" + "1 2\n2 " + "7" * long + "\n"
        out["edgelist-many-lines"] = "1" + "".join(f"{i} {i + 1}\n" for i in range(1, 10**4))
        out["edgelist-long-comment"] = "1" + "# " + "c" * long + "\n1 2\n"
        out["graph6-long"] = "2" + "~?" + "@" * long + "\n"
        out["digraph6-long"] = "3" + "&~?" + "@" * long + "\n"
        # 2500 graphs: each is read and written back three times, so that
        # 25,000 took 1.2 s of CPU under the sanitizers, beyond the 10 s
        # timeout on a loaded machine.
        out["graph6-many-lines"] = "2" + "D~{\n" * 2500
    elif target == "solver_answer":
        # Byte 0: bit 0 the reader (0 the PB model, 1 CBC), n = 1 + byte / 2.
        out["pb-many-literals"] = chr(254) + "s SATISFIABLE\nv " + " ".join(
            f"-x{i}" for i in range(1, 10**4)) + "\n"
        out["pb-long-variable"] = chr(254) + "v x" + "7" * long + "\n"
        out["cbc-long-value"] = chr(1) + "Optimal - objective value " + "7" * long + "\n"
        out["cbc-many-lines"] = chr(1) + "Optimal - objective value 1\n" + "".join(
            f"{i} x{i} 1 0\n" for i in range(10**4))
    elif target == "cli":
        # Arguments one a line (cli_fuzz.cc); the folder holds fig1.txt,
        # k5.g6, family.d6 and the examples as NAME.json.
        out["long-agent-list"] = ("simulate\n--example\npaper-sync-dpmsr\n--csv\nx.csv\n--agents\n"
                                  + ",".join(str(1 + i % 5) for i in range(2 * 10**4)))
        out["long-option-value"] = "attack\nfig1.txt\n--f\n1\n--strategy\n" + "c" * long
        out["long-number-option"] = "graph\n--construction\nkin\n--agents\n" + "9" * long
        out["long-path"] = "robustness\n" + "p" * long
        out["long-malicious"] = ("attack\nfig1.txt\n--f\n1\n--strategy\nconstant\n--malicious\n"
                                 + ",".join(str(1 + i % 9) for i in range(2 * 10**4)))
    for name, text in out.items():
        assert len(text.encode("latin-1")) <= DEEP_MAX_LEN, name
    return {name: text.encode("latin-1") for name, text in out.items()}


def fail_input(field, message):
    print(f"error: {field}: {message}", file=sys.stderr)
    sys.exit(2)


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--build-dir", default=os.path.join(ROOT, "build", "fuzz"))
    p.add_argument("--target", action="append", default=[],
                   help=f"a target ({', '.join(TARGETS)}) or all; repeatable (default all)")
    p.add_argument("--seconds", type=float, help="seconds per target (default 60)")
    p.add_argument("--runs", type=int, help="executions per target instead of a time")
    p.add_argument("--jobs", type=int, default=1, help="targets run side by side")
    p.add_argument("--ci", action="store_true", help="temporary work folder, corpus unchanged")
    p.add_argument("--minimize", action="store_true", help="merge and replace the corpus")
    p.add_argument("--deep", action="store_true",
                   help=f"also generated deep and long inputs, -max_len={DEEP_MAX_LEN}")
    p.add_argument("--report", help="write the figures as JSON to FILE")
    try:
        a = p.parse_args()
    except SystemExit as e:
        sys.exit(2 if e.code else 0)
    targets = a.target or ["all"]
    for t in targets:
        if t != "all" and t not in TARGETS:
            fail_input("--target", f"unknown '{t}' (known: {', '.join(TARGETS)}, all)")
    a.targets = TARGETS if "all" in targets else list(dict.fromkeys(targets))
    if a.seconds is not None and a.runs is not None:
        fail_input("--runs", "give either --seconds or --runs")
    if a.seconds is not None and not a.seconds > 0:
        fail_input("--seconds", f"must be > 0, got {a.seconds:g}")
    if a.runs is not None and a.runs <= 0:
        fail_input("--runs", f"must be > 0, got {a.runs}")
    if a.seconds is None and a.runs is None:
        a.seconds = 60
    if a.jobs < 1:
        fail_input("--jobs", f"must be >= 1, got {a.jobs}")
    if a.ci and a.minimize:
        fail_input("--minimize", "not with --ci, which leaves the corpus unchanged")
    for t in a.targets:
        if not os.access(binary(a, t), os.X_OK):
            fail_input("--build-dir", f"no fuzz target {binary(a, t)} (configure with the fuzz "
                       "preset: cmake --preset fuzz && cmake --build --preset fuzz)")
    return a


def binary(a, target):
    return os.path.join(os.path.abspath(a.build_dir), "tests", "fuzz", f"fuzz_{target}")


def corpus_files(folder):
    return sorted(f for f in os.listdir(folder) if os.path.isfile(os.path.join(folder, f)))


def run_target(a, target):
    corpus = os.path.join(HERE, "corpus", target)
    seeds = os.path.join(HERE, "seeds", target)
    os.makedirs(corpus, exist_ok=True)
    work = tempfile.mkdtemp(prefix=f"dpmsr-fuzz-{target}-")
    artifacts = os.path.join(work, "artifacts") + os.sep
    new = os.path.join(work, "new")
    os.makedirs(artifacts)
    os.makedirs(new)
    inputs = [new, corpus, seeds]
    max_len = MAX_LEN[target]
    if a.deep:
        generated = os.path.join(work, "generated")
        os.makedirs(generated)
        for name, data in deep_inputs(target).items():
            with open(os.path.join(generated, name), "wb") as f:
                f.write(data)
        inputs.append(generated)
        max_len = DEEP_MAX_LEN
    cmd = [binary(a, target)] + inputs + [
           f"-dict={os.path.join(HERE, 'dictionaries', target + '.dict')}",
           f"-artifact_prefix={artifacts}", f"-rss_limit_mb={RSS_LIMIT_MB}",
           f"-timeout={TIMEOUT_S}", f"-max_len={max_len}", "-print_final_stats=1"]
    cmd.append(f"-runs={a.runs}" if a.runs else f"-max_total_time={int(max(1, a.seconds))}")
    start = time.monotonic()
    run = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                         errors="replace")
    seconds = time.monotonic() - start
    log = run.stderr
    stats = dict(re.findall(r"^stat::(\w+):\s+(\d+)", log, re.M))
    cov = re.findall(r"cov: (\d+) ft: (\d+) corp: (\d+)", log)
    findings = []
    regressions = os.path.join(HERE, "regressions", target)
    for f in sorted(os.listdir(artifacts)):
        if ARTIFACT.match(f):
            os.makedirs(regressions, exist_ok=True)
            shutil.copy(os.path.join(artifacts, f), os.path.join(regressions, f))
            findings.append(os.path.join("tests", "fuzz", "regressions", target, f))
    if run.returncode != 0 and not findings:
        findings.append(f"libFuzzer exited {run.returncode} without an artifact")
    result = {
        "target": target,
        "executions": int(stats.get("number_of_executed_units", 0)),
        "seconds": round(seconds, 1),
        "executions_per_second": int(stats.get("average_exec_per_sec", 0)),
        "cov": int(cov[-1][0]) if cov else 0,
        "ft": int(cov[-1][1]) if cov else 0,
        "new_inputs": len(corpus_files(new)),
        "peak_rss_mb": int(stats.get("peak_rss_mb", 0)),
        "slowest_input_s": int(stats.get("slowest_unit_time_sec", 0)),
        "findings": findings,
        "max_len": max_len,
        "generated_inputs": len(deep_inputs(target)) if a.deep else 0,
    }
    if findings:
        tail = "\n".join(log.splitlines()[-40:])
        result["log_tail"] = tail
    if a.minimize and not findings:
        merged = os.path.join(work, "merged")
        os.makedirs(merged)
        subprocess.run([binary(a, target), "-merge=1", f"-max_len={max_len}",
                        f"-rss_limit_mb={RSS_LIMIT_MB}", f"-timeout={TIMEOUT_S}", merged, corpus,
                        new], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        for f in corpus_files(corpus):
            os.remove(os.path.join(corpus, f))
        for f in corpus_files(merged):
            shutil.copy(os.path.join(merged, f), os.path.join(corpus, f))
    result["corpus"] = len(corpus_files(corpus))
    shutil.rmtree(work)
    return result


def main():
    a = parse_args()
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        results = list(pool.map(lambda t: run_target(a, t), a.targets))
    print(f"{'target':<14}{'executions':>12}{'s':>8}{'exec/s':>9}{'cov':>7}{'ft':>7}"
          f"{'corpus':>8}{'MB':>6}{'slowest s':>10}  findings")
    for r in results:
        print(f"{r['target']:<14}{r['executions']:>12}{r['seconds']:>8}"
              f"{r['executions_per_second']:>9}{r['cov']:>7}{r['ft']:>7}{r['corpus']:>8}"
              f"{r['peak_rss_mb']:>6}{r['slowest_input_s']:>10}  "
              f"{', '.join(r['findings']) or 'none'}")
    for r in results:
        if r["findings"]:
            print(f"\n== {r['target']}: the last lines of libFuzzer's output\n{r['log_tail']}",
                  file=sys.stderr)
    if any(r["findings"] for r in results):
        print("\nfindings were copied to tests/fuzz/regressions/; ctest fuzz_replay_NAME replays them "
              "after the next configure", file=sys.stderr)
    if a.report:
        with open(a.report, "w", encoding="utf-8") as f:
            json.dump({"results": [{k: v for k, v in r.items() if k != "log_tail"}
                                   for r in results]}, f, indent=1)
            f.write("\n")
    return 1 if any(r["findings"] for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
