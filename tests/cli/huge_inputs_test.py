#!/usr/bin/env python3
"""Usage: huge_inputs_test.py DPMSR_BINARY [deep|huge|memory ...]

Deep and huge inputs, and running out of memory: each input below, made by
this script, must end dpmsr with exit status 2 and one short line
"error: FIELD: what is wrong" (or "error: out of memory while WHAT") on
standard error, within a bounded time, never with a crash (a signal) or a
message that copies the input.

Deep: a list nested 10^6 deep in every typed field of the scenario format,
a whole scenario file nested 10^6 deep and a deep line of `dpmsr verify
--summarize`. Huge: 100 MB tokens (a JSON number, a number as a string, a
string, a key, an edge-list line of many words and one of a single
number). Out of memory: an address-space limit (RLIMIT_AS) under which a
generated graph cannot be built (the reader, std::bad_alloc) and under
which the exact engine's numbers, which grow at every step, cannot (GMP's
allocation), in `simulate` and in `attack`; under which `verify` cannot
verify a large graph and `graph` cannot build a large construction: each
message names the activity (the step, the graph, the construction). The
groups named after the binary run alone (default: all). Every failed
check is reported; the script exits 1 if any failed.
"""

import json
import os
import resource
import subprocess
import sys
import tempfile
import time

DPMSR = sys.argv[1]
GROUPS = sys.argv[2:] or ["deep", "huge", "memory"]
DEPTH = 10**6
HUGE = 100 * 10**6
# Longest stderr accepted: one line quoting at most an excerpt of a token.
MAX_STDERR = 400
# Seconds a run may take (a 100 MB input is read in about a second).
MAX_SECONDS = 60

failures = []


def fail(name, message):
    failures.append(f"{name}: {message}")
    print(f"FAIL: {name}: {message}")


def run(args, address_space=None, stdin=None):
    """Runs dpmsr ARGS; returns (status, stderr, seconds)."""
    def limit():
        resource.setrlimit(resource.RLIMIT_AS, (address_space, address_space))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    start = time.monotonic()
    r = subprocess.run([DPMSR] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                       stdin=stdin if stdin is not None else subprocess.DEVNULL,
                       timeout=3 * MAX_SECONDS,
                       preexec_fn=limit if address_space else None)
    return r.returncode, r.stderr.decode(errors="replace"), time.monotonic() - start


def expect_error(name, result, prefix):
    """Exit 2 and one short stderr line starting with `prefix`."""
    status, err, seconds = result
    shown = err if len(err) <= 2 * MAX_STDERR else err[:MAX_STDERR] + f"... ({len(err)} bytes)"
    if status != 2:
        fail(name, f"exit status {status}, expected 2; stderr: {shown!r}")
    if len(err) > MAX_STDERR:
        fail(name, f"stderr has {len(err)} bytes, more than {MAX_STDERR}: {shown!r}")
    lines = err.splitlines()
    if len(lines) != 1 or not lines[0].startswith(prefix):
        fail(name, f"stderr is not one line starting {prefix!r}: {shown!r}")
    if seconds > MAX_SECONDS:
        fail(name, f"took {seconds:.1f} s, more than {MAX_SECONDS} s")


def write(folder, name, text):
    path = os.path.join(folder, name)
    with open(path, "w") as f:
        f.write(text)
    return path


# A scenario with every key of the format, each typed field of it holding a
# marker string that the tests replace by a deep value.
def every_key_scenario():
    return {
        "description": "every key",
        "agents": 3,
        "edges": [[1, 2], [2, 1], [2, 3], [3, 2], [1, 3], [3, 1]],
        "undirected": False,
        "T": "0.1", "alpha": 15, "f": 0,
        "model": "f-total", "algorithm": "dp-msr",
        "weights": "kept",
        "x0": [1, 2, 3], "v0": [0, 0, 0], "delta": [0, 0, 0],
        "history": [[1, 2, 3]],
        "malicious": {"1": {"strategy": "constant", "value": 1, "omit": [1]}},
        "updates": {"2": {"period": 1, "offset": 0, "at_zero": True}},
        "delays": [{"edge": [2, 3], "delay": [0]}],
        "tau": 0, "steps": 1,
        "edge_sets": [{"from": 0, "edges": [[1, 2], [2, 1], [2, 3], [3, 2]]}],
        "edge_set_period": 1,
        "allow_alpha_T_violation": False,
    }


# The typed fields, as (top-level key, path inside it).
def typed_fields(value, top, path=()):
    yield top, path
    if isinstance(value, dict):
        for key, inner in value.items():
            yield from typed_fields(inner, top, path + (key,))
    elif isinstance(value, list) and value:
        # The entries of a list are read alike: the first stands for all.
        yield from typed_fields(value[0], top, path + (0,))


def replaced(root, top, path, marker):
    copy = json.loads(json.dumps(root))
    if not path:
        copy[top] = marker
        return copy
    target = copy[top]
    for step in path[:-1]:
        target = target[step]
    target[path[-1]] = marker
    return copy


def deep_tests(folder):
    deep = "[" * DEPTH + "]" * DEPTH
    root = every_key_scenario()
    for top, value in root.items():
        for _, path in typed_fields(value, top):
            field = top + "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in path)
            text = json.dumps(replaced(root, top, path, "@DEEP@")).replace('"@DEEP@"', deep)
            scenario = write(folder, "deep.json", text)
            expect_error(f"{DEPTH}-deep value in {field}",
                         run(["simulate", scenario]), f"error: {top}: ")
    # The top-level object itself, a list and objects 10^6 deep.
    # The top-level list names the file, the objects their top-level key.
    scenario = os.path.join(folder, "deep.json")
    for name, text, field in [("list", deep, scenario),
                              ("object", '{"a":' * DEPTH + "1" + "}" * DEPTH, "a")]:
        write(folder, "deep.json", text)
        expect_error(f"a scenario file of {DEPTH}-deep {name}s",
                     run(["simulate", scenario]), f"error: {field}: ")
        expect_error(f"robustness of a scenario file of {DEPTH}-deep {name}s",
                     run(["robustness", scenario, "--format", "scenario", "--r", "1"]),
                     f"error: {field}: ")
    line = write(folder, "deep.jsonl", '{"line": 1, "gap": ' + deep + "}\n")
    expect_error("a verify --summarize line nested 10^6 deep",
                 run(["verify", "--summarize", line]), f"error: {line}:1: ")


def huge_tests(folder):
    digits = "7" * HUGE
    root = every_key_scenario()
    scenario = os.path.join(folder, "huge.json")
    # (what, key, its value with the marker, the token, the field named).
    cases = [
        # Beyond the double range: a syntax error of the file.
        ("a 100 MB JSON number", "x0", [1, 2, "@HUGE@"], digits, scenario),
        ("a 100 MB JSON number with a point", "x0", [1, 2, "@HUGE@"], "0." + digits, "x0[2]"),
        ("a 100 MB number in a string", "x0", [1, 2, "@HUGE@"], f'"{digits}"', "x0[2]"),
        ("a 100 MB fraction in a string", "T", "@HUGE@", f'"1/{digits}"', "T"),
        ("a 100 MB string for a choice", "model", "@HUGE@", f'"{digits}"', "model"),
        ("a 100 MB string for an integer", "f", "@HUGE@", f'"{digits}"', "f"),
    ]
    for name, key, value, token, field in cases:
        copy = dict(root)
        copy[key] = value
        write(folder, "huge.json", json.dumps(copy).replace('"@HUGE@"', token))
        expect_error(name, run(["simulate", scenario]), f"error: {field}: ")
    copy = dict(root)
    copy["@HUGE@"] = 1
    scenario = write(folder, "huge.json", json.dumps(copy).replace("@HUGE@", digits))
    expect_error("a 100 MB key", run(["simulate", scenario]), 'error: 7777')
    copy = dict(root)
    copy["malicious"] = {"@HUGE@": {"strategy": "constant"}}
    scenario = write(folder, "huge.json", json.dumps(copy).replace("@HUGE@", digits))
    expect_error("a 100 MB agent key", run(["simulate", scenario]), "error: malicious.7777")
    for name, text in [("of 50 million words", "1 2\n" + "3 " * (HUGE // 2) + "\n"),
                       ("of one 100 MB number", "1 2\n2 " + digits + "\n")]:
        edges = write(folder, "huge.txt", text)
        expect_error(f"an edge-list line {name}",
                     run(["robustness", edges, "--format", "edgelist", "--r", "1"]),
                     f"error: {edges}:2: ")


def peak_address_space(args):
    """The peak address space (VmPeak) of a run of dpmsr ARGS, read from
    /proc until it exits."""
    p = subprocess.Popen([DPMSR] + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    peak = 0
    while p.poll() is None:
        try:
            with open(f"/proc/{p.pid}/status") as f:
                for line in f:
                    if line.startswith("VmPeak:"):
                        peak = max(peak, int(line.split()[1]) * 1024)
        except OSError:
            pass
        time.sleep(0.01)
    return peak


def memory_tests(folder):
    # The exact engine: T = 1/q, q of 10^5 digits, and alpha = 3q/2 (alpha T
    # = 3/2 meets eqn:alpha_T), so that every step adds about 10^5 digits to
    # the numbers (2.5 MB a step, and seconds), until GMP cannot allocate
    # them: the address space is that of 2 steps and 16 MB.
    zeros = "0" * (10**5 - 2)
    growing = {
        "agents": 3, "edges": [[1, 2], [2, 1], [2, 3], [3, 2], [1, 3], [3, 1]],
        "T": f"1/1{zeros}3", "alpha": f"3{zeros}9/2", "f": 0,
        "x0": [1, 2, 3], "v0": [1, 0, -1], "steps": 2}
    short = write(folder, "short.json", json.dumps(growing))
    limit = peak_address_space(["simulate", short]) + 16 * 2**20
    growing["steps"] = 10**6
    long = write(folder, "growing.json", json.dumps(growing))
    expect_error("an exact run whose numbers outgrow the address space",
                 run(["simulate", long], address_space=limit),
                 "error: out of memory while running the exact engine at k = ")
    # A generated k-in graph of 10^7 agents needs gigabytes: the memory
    # estimate refuses it before it is built (model/resource_limits.h).
    generated = write(folder, "generated.json", json.dumps({
        "graph": {"generator": "k-in", "agents": 10**7, "k": 10, "seed": 1},
        "T": "0.1", "alpha": 15, "f": 0,
        "x0": {"generator": "constant", "value": 1},
        "v0": {"generator": "constant", "value": 0}, "steps": 1}))
    expect_error("a generated graph beyond the address space",
                 run(["simulate", generated], address_space=limit),
                 "error: graph.agents: ")
    # The reader itself: a valid scenario followed by 200 MB of white space
    # (legal JSON) does not fit in that address space while it is read.
    padded = os.path.join(folder, "padded.json")
    with open(padded, "w", encoding="utf-8") as f:
        f.write(json.dumps({"agents": 2, "edges": [[1, 2], [2, 1]], "T": "0.1",
                            "alpha": 15, "f": 0, "x0": [0, 1], "v0": [0, 0], "steps": 1}))
        block = " " * 2**20
        for _ in range(200):
            f.write(block)
    expect_error("a scenario file larger than the address space",
                 run(["simulate", padded], address_space=limit),
                 "error: out of memory while reading the scenario")
    os.remove(padded)
    # attack: the growing scenario's numbers, attacked by a constant agent
    # (the address space of 2 attack steps and 8 MB: each step of these
    # numbers takes seconds).
    growing["steps"] = 2
    write(folder, "short.json", json.dumps(growing))
    attack = ["attack", "--format", "scenario", "--f", "1", "--strategy", "constant",
              "--malicious", "1"]
    limit = peak_address_space(attack + [short, "--steps", "2"]) + 8 * 2**20
    expect_error("an attack whose numbers outgrow the address space",
                 run(attack + [short, "--steps", "1000"], address_space=limit),
                 "error: out of memory while running the constant attack at k = ")
    # verify: the complete graph on 200 agents (each malicious set's runs
    # hold 40,000 edges' values) in the address space of reading it and
    # 16 MB; the run that measures it stops after reading (f too large).
    complete = os.path.join(folder, "k200.g6")
    with open(complete, "w") as f:
        subprocess.run([DPMSR, "graph", "--construction", "complete", "--agents", "200", "--to",
                        "graph6"], stdout=f, check=True)
    verify = ["verify", complete, "--format", "graph6", "--theorem", "sync", "--steps", "20"]
    limit = peak_address_space(verify + ["--f", "300"]) + 16 * 2**20
    expect_error("verifying a graph beyond the address space",
                 run(verify + ["--f", "1"], address_space=limit),
                 f"error: out of memory while verifying graph 1 of 1 of {complete} (input line 1)")
    # graph: the complete construction of 10^4 agents (10^8 edges, 2 GB) in
    # 256 MB is refused by its memory estimate before it is built (48 bytes
    # an edge, above the 26-33 measured, so a construction the estimate
    # admits is not cut short by memory).
    expect_error("a construction beyond the address space",
                 run(["graph", "--construction", "complete", "--agents", "10000"],
                     address_space=256 * 2**20),
                 "error: --agents: the complete construction's 99990000 edges need about ")


def main():
    with tempfile.TemporaryDirectory() as folder:
        if "deep" in GROUPS:
            deep_tests(folder)
        if "huge" in GROUPS:
            huge_tests(folder)
        if "memory" in GROUPS:
            memory_tests(folder)
    if failures:
        print(f"{len(failures)} checks failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
