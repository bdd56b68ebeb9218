#!/usr/bin/env python3
"""Usage: robustness_interrupt_test.py DPMSR_BINARY

A long `dpmsr robustness` search (the profile of the README's k-in graph,
100 agents, k = 8, which takes more than 10 minutes) is sent SIGINT or
SIGTERM after about 2 s. It must end within 2 s of the signal with exit
status 128 + the signal, print on stdout the bounds proven so far as an
undecided answer (text or --json), consistent with themselves, with the
graph's facts computed here from its edge list, and with the bounds a
--time-limit run of similar length proves, and say on stderr where it
stopped. In a stream, the graph in progress is answered undecided and the
rest are not started. --progress prints the proven bounds on stderr within
5 s. Every failed check is reported; the script exits 1 if any failed.
"""

import json
import os
import re
import select
import signal
import subprocess
import sys
import tempfile
import time

DPMSR = sys.argv[1]
N = 100
SIGNAL_AFTER = 2.0  # seconds from the start of the run
ENDS_WITHIN = 2.0  # seconds from the signal

failures = []


def fail(name, message):
    failures.append(f"{name}: {message}")
    print(f"FAIL: {name}: {message}")


def graph_text(fmt):
    return subprocess.run([DPMSR, "graph", "--construction", "kin", "--agents", str(N), "--k",
                           "8", "--seed", "1", "--to", fmt], check=True,
                          capture_output=True, text=True).stdout


def in_degrees_and_one_source_component(edgelist):
    """The in-degree of every agent and whether the digraph has a spanning
    out-tree (a single strongly connected component without arcs into it,
    which is 1-robustness: two disjoint sets without an agent with an
    in-neighbour outside would be two such components)."""
    arcs = []
    for line in edgelist.splitlines():
        fields = line.split()
        if len(fields) == 2 and all(f.isdigit() for f in fields):
            arcs.append((int(fields[0]), int(fields[1])))
    agents = sorted({a for arc in arcs for a in arc})
    indeg = {a: 0 for a in agents}
    out = {a: [] for a in agents}
    for u, v in arcs:
        indeg[v] += 1
        out[u].append(v)
    # Agents that reach every agent: a spanning out-tree exists iff some do.
    def reaches_all(root):
        seen, stack = {root}, [root]
        while stack:
            for w in out[stack.pop()]:
                if w not in seen:
                    seen.add(w)
                    stack.append(w)
        return len(seen) == len(agents)
    return indeg, any(reaches_all(a) for a in agents)


def run_until(args, stdin_text, send=None, after=SIGNAL_AFTER, watch_stderr=None):
    """Runs dpmsr ARGS with STDIN_TEXT; sends signal SEND after AFTER s (or
    waits with a 60 s limit). With WATCH_STDERR (a regex), also returns the
    time from the start at which stderr first matched it. Returns (status,
    stdout, stderr, seconds from the signal to the end, match time)."""
    with tempfile.TemporaryFile("w+") as f:
        f.write(stdin_text)
        f.seek(0)
        start = time.monotonic()
        p = subprocess.Popen([DPMSR] + args, stdin=f, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE)
        err = b""
        matched = None
        os.set_blocking(p.stderr.fileno(), False)
        while send is not None and time.monotonic() - start < after:
            ready, _, _ = select.select([p.stderr], [], [], 0.05)
            if ready:
                err += p.stderr.read() or b""
                if watch_stderr and matched is None and re.search(watch_stderr, err.decode()):
                    matched = time.monotonic() - start
        sent = time.monotonic()
        if send is not None:
            p.send_signal(send)
        try:
            out, rest = p.communicate(timeout=(ENDS_WITHIN + 10) if send else 60)
        except subprocess.TimeoutExpired:
            p.kill()
            out, rest = p.communicate()
            return None, out.decode(), (err + rest).decode(), None, matched
        ended = time.monotonic() - sent
        return p.returncode, out.decode(), (err + rest).decode(), ended, matched


PROFILE_LINE = re.compile(
    r"graph (\d+): (\d+) agents, (\d+) edges: (undecided[^;]*); proven: max r in (\d+)\.\.(\d+), "
    r"largest s per r((?: \d+:\d+(?:\.\.\d+)?)+) \([0-9.]+ s\)$")


def text_bounds(name, line):
    """(status, (max r lower, upper), {r: (s lower, upper)}) of an
    undecided profile line, or None."""
    m = PROFILE_LINE.match(line)
    if not m:
        fail(name, f"not an undecided profile answer: {line!r}")
        return None
    entries = {}
    for item in m.group(7).split():
        r, s = item.split(":")
        lo, _, hi = s.partition("..")
        entries[int(r)] = (int(lo), int(hi or lo))
    return m.group(4), (int(m.group(5)), int(m.group(6))), entries


def check_bounds(name, max_r, entries, indeg, one_rooted):
    lo, hi = max_r
    if not 0 <= lo <= hi <= (N + 1) // 2:
        fail(name, f"max r bounds {lo}..{hi} not within 0..{(N + 1) // 2} in order")
    if sorted(entries) != list(range(1, (N + 1) // 2 + 1)):
        fail(name, f"entries for r = {sorted(entries)}, expected 1..{(N + 1) // 2}")
    for r, (slo, shi) in entries.items():
        if not 0 <= slo <= shi <= N:
            fail(name, f"r = {r}: s bounds {slo}..{shi} not within 0..{N} in order")
    # The graph is 1-robust (it has a spanning out-tree), so max r >= 1.
    if one_rooted and hi < 1:
        fail(name, f"max r upper bound {hi} < 1, but the graph has a spanning out-tree")
    if not one_rooted:
        fail(name, "the k-in graph has no spanning out-tree: the test's premise is wrong")
    # An agent with in-degree d refutes every r > max(1, d).
    cap = max(1, min(indeg.values()))
    if lo > cap:
        fail(name, f"max r lower bound {lo} > max(1, min in-degree) = {cap}")


def consistent(name, a, b):
    """Two runs' bounds of the same graph are both true: they intersect."""
    (amr, aent), (bmr, bent) = a, b
    if max(amr[0], bmr[0]) > min(amr[1], bmr[1]):
        fail(name, f"max r bounds {amr} and {bmr} contradict each other")
    for r in aent:
        if r in bent and max(aent[r][0], bent[r][0]) > min(aent[r][1], bent[r][1]):
            fail(name, f"r = {r}: s bounds {aent[r]} and {bent[r]} contradict each other")


def check_exit(name, status, err, ended, sig, where):
    if status is None:
        fail(name, f"still running {ENDS_WITHIN + 10} s after {sig.name}")
        return
    if status != 128 + sig:
        fail(name, f"exit status {status}, expected {128 + sig}; stderr: {err!r}")
    print(f"{name}: ended {ended:.2f} s after {sig.name}")
    if ended > ENDS_WITHIN:
        fail(name, f"ended {ended:.2f} s after {sig.name}, more than {ENDS_WITHIN} s")
    line = f"error: interrupted by {sig.name}: {where}"
    if line not in err.splitlines():
        fail(name, f"stderr lacks {line!r}: {err!r}")


def main():
    edgelist = graph_text("edgelist")
    indeg, one_rooted = in_degrees_and_one_source_component(edgelist)
    base = ["robustness", "-", "--format", "edgelist"]

    # A --time-limit run of similar length: its bounds are the reference.
    status, out, err, _, _ = run_until(base + ["--time-limit", str(SIGNAL_AFTER)], edgelist)
    reference = text_bounds("time-limit", out.strip())
    if status != 0:
        fail("time-limit", f"exit status {status}; stderr: {err!r}")
    if reference:
        check_bounds("time-limit", reference[1], reference[2], indeg, one_rooted)

    for sig in (signal.SIGINT, signal.SIGTERM):
        name = f"text {sig.name}"
        status, out, err, ended, _ = run_until(base, edgelist, send=sig)
        check_exit(name, status, err, ended, sig, "stopped at graph 1 of 1; 0 answered in full")
        lines = out.splitlines()
        if len(lines) != 1:
            fail(name, f"expected one answer line on stdout, got {lines!r}")
            continue
        parsed = text_bounds(name, lines[0])
        if not parsed:
            continue
        status_words, max_r, entries = parsed
        if status_words != f"undecided, interrupted by {sig.name}":
            fail(name, f"status {status_words!r}")
        if not lines[0].startswith(f"graph 1: {N} agents, "):
            fail(name, f"answer names another graph: {lines[0]!r}")
        check_bounds(name, max_r, entries, indeg, one_rooted)
        if reference:
            consistent(name, (max_r, entries), reference[1:])

    name = "json SIGTERM"
    status, out, err, ended, _ = run_until(base + ["--json"], edgelist, send=signal.SIGTERM)
    check_exit(name, status, err, ended, signal.SIGTERM,
               "stopped at graph 1 of 1; 0 answered in full")
    try:
        j = json.loads(out)
    except json.JSONDecodeError as e:
        fail(name, f"stdout is not JSON ({e}): {out!r}")
    else:
        if j.get("status") != "undecided, interrupted by SIGTERM" or j.get("agents") != N:
            fail(name, f"status or agents wrong: {j!r}")
        try:
            max_r = tuple(j["max_r_bounds"])
            entries = {int(r): tuple(b) for r, b in j["profile_bounds"].items()}
        except (KeyError, TypeError, ValueError) as e:
            fail(name, f"no bounds ({e}): {j!r}")
        else:
            check_bounds(name, max_r, entries, indeg, one_rooted)
            if reference:
                consistent(name, (max_r, entries), reference[1:])

    # A stream: a small graph answered in full, the k-in graph in progress
    # answered undecided, the third never started.
    name = "stream SIGINT"
    small = subprocess.run([DPMSR, "graph", "--construction", "complete", "--agents", "5",
                            "--to", "digraph6"], check=True, capture_output=True,
                           text=True).stdout
    stream = small + graph_text("digraph6") + small
    status, out, err, ended, _ = run_until(
        ["robustness", "-", "--format", "digraph6", "--profile"], stream, send=signal.SIGINT)
    check_exit(name, status, err, ended, signal.SIGINT,
               "stopped at graph 2 of 3; 1 answered in full")
    lines = out.splitlines()
    if len(lines) != 2 or not lines[0].startswith("graph 1: 5 agents, 20 edges, max r 3, "):
        fail(name, f"expected graph 1 answered in full and graph 2 undecided: {lines!r}")
    else:
        parsed = text_bounds(name, lines[1])
        if parsed:
            check_bounds(name, parsed[1], parsed[2], indeg, one_rooted)

    # --progress: a line of proven bounds on stderr within 5 s.
    name = "progress"
    status, out, err, ended, matched = run_until(
        base + ["--progress"], edgelist, send=signal.SIGINT, after=5.0,
        watch_stderr=r"progress: graph 1: \d+ s; proven: max r in \d+\.\.\d+, largest s per r 1:")
    if matched is None:
        fail(name, f"no progress line within 5 s: {err!r}")
    check_exit(name, status, err, ended, signal.SIGINT,
               "stopped at graph 1 of 1; 0 answered in full")

    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all interrupt checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
