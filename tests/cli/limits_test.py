#!/usr/bin/env python3
"""Usage: limits_test.py DPMSR_BINARY

The upper bounds of the numeric inputs (model/resource_limits.h), each
checked before any work: every run here is made under an address-space
limit of 1 GiB (RLIMIT_AS), so that a run that allocated what its input asks
for would fail with something else than its error, and each must end within
a second of CPU time with exit status 2 and "error: FIELD: ..." (or, at a bound, be
accepted). The expected messages follow from the bounds and the estimate's
bytes, worked out by hand in the comments. Every failed check is reported;
the script exits 1 if any failed.
"""

import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time

DPMSR = sys.argv[1]
ADDRESS_SPACE = 1 << 30
SECONDS = 1.0

failures = []


def fail(name, message):
    failures.append(f"{name}: {message}")
    print(f"FAIL: {name}: {message}")


def limit_address_space():
    resource.setrlimit(resource.RLIMIT_AS, (ADDRESS_SPACE, ADDRESS_SPACE))


def cpu_seconds():
    """User and system time of the finished children so far."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run(args):
    """Runs dpmsr ARGS under the limit; returns (status, stderr, seconds):
    its CPU time (the machine may be shared), or the wall time of a run
    killed after 60 s of wall time (a loaded machine) with status None."""
    start, start_cpu = time.monotonic(), cpu_seconds()
    try:
        r = subprocess.run([DPMSR] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           stdin=subprocess.DEVNULL, timeout=60, preexec_fn=limit_address_space)
    except subprocess.TimeoutExpired as e:
        return None, (e.stderr or b"").decode(errors="replace"), time.monotonic() - start
    return r.returncode, r.stderr.decode(errors="replace"), cpu_seconds() - start_cpu


def expect(name, args, status, text):
    """dpmsr ARGS exits with STATUS within SECONDS, `text` in its stderr."""
    got, err, seconds = run(args)
    if got != status:
        fail(name, f"exit status {got}, expected {status}; stderr: {err!r}")
    if text not in err:
        fail(name, f"stderr lacks {text!r}; stderr: {err!r}")
    if seconds > SECONDS:
        fail(name, f"took {seconds:.2f} s, more than {SECONDS} s")


work = tempfile.mkdtemp(prefix="dpmsr-limits-")


def scenario(name, **changes):
    """The path of a 5-agent scenario (the paper's graph) with `changes`."""
    s = {"agents": 5,
         "edges": [[1, 2], [1, 4], [1, 5], [2, 1], [2, 3], [2, 4], [2, 5], [4, 1], [4, 2],
                   [4, 3], [4, 5], [5, 3]],
         "T": "0.3", "alpha": "3.67", "f": 1,
         "x0": ["10", "4", "2.5", "1", "8"], "v0": ["0", "-6", "-5", "1", "4"], "steps": 1}
    s.update(changes)
    path = os.path.join(work, name + ".json")
    with open(path, "w") as f:
        json.dump(s, f)
    return path


def generated(name, agents, k):
    """The path of a scenario on a k-in graph of `agents` agents."""
    path = os.path.join(work, name + ".json")
    with open(path, "w") as f:
        json.dump({"graph": {"generator": "k-in", "agents": agents, "k": k, "seed": 1},
                   "T": "1/4", "alpha": 5, "f": 1,
                   "x0": {"generator": "constant", "value": 0},
                   "v0": {"generator": "constant", "value": 0}, "steps": 1}, f)
    return path


# --- tau: at most 10^7; the history ring of tau + 1 (exact) or tau + 2
# (fast) rows of n agents must fit. 5 agents at tau = 10^7: the fast
# engine's 5 * (10^7 + 2) * 8 bytes = 0.4 GB fit in 1 GiB, the exact
# engine's 5 * (10^7 + 1) * 48 bytes = 2.4 GB do not.
expect("tau = 10^8", ["simulate", scenario("tau-1e8", tau=10**8)], 2,
       "error: tau: 100000000 is outside [0, 10000000]")
expect("tau = 2^63 - 1", ["simulate", scenario("tau-max", tau=2**63 - 1)], 2,
       "error: tau: 9223372036854775807 is outside [0, 10000000]")
expect("tau = 10^7 + 1", ["simulate", scenario("tau-above", tau=10**7 + 1), "--engine", "fast"],
       2, "error: tau: 10000001 is outside [0, 10000000]")
expect("tau = 10^7 fast", ["simulate", scenario("tau-bound", tau=10**7), "--engine", "fast"],
       0, "outcome")
expect("tau = 10^7 exact", ["simulate", scenario("tau-bound", tau=10**7)], 2,
       "error: tau: 5 agents, 12 edges and tau = 10000000 on the exact engine need about 2.4 GB")

# --- f: at most n; at least every normal in-degree (here 3) warns.
expect("f = 2^31 - 1", ["simulate", scenario("f-huge", f=2**31 - 1)], 2,
       "error: f: 2147483647 is outside [0, 5]")
expect("f = n + 1", ["simulate", scenario("f-above", f=6)], 2, "error: f: 6 is outside [0, 5]")
expect("f = n", ["simulate", scenario("f-bound", f=5)], 0,
       "warning: f: f = 5 is at least the in-degree of every normal agent (at most 3)")
expect("steps = 0", ["simulate", scenario("steps-zero", steps=0)], 0,
       "warning: steps: 0: no step is run")

# --- steps * n at most 2^62: 2^62 / 5 = 922337203685477580.8.
expect("steps * n above 2^62", ["simulate", scenario("steps-above"), "--steps",
                                 "922337203685477581"], 2,
       "error: steps: 922337203685477581 is outside [0, 922337203685477580]")

# --- --decimal: 1..1000 digits.
expect("--decimal 2000000000", ["simulate", scenario("decimal"), "--decimal", "2000000000"], 2,
       "error: --decimal: 2000000000 is outside [1, 1000]")
expect("--decimal 1001", ["simulate", scenario("decimal"), "--decimal", "1001"], 2,
       "error: --decimal: 1001 is outside [1, 1000]")
expect("--decimal 1000", ["simulate", scenario("decimal"), "--decimal", "1000", "--csv", "-"],
       0, "outcome")

# --- generated graphs, against the address-space limit and physical
# memory. 40,000 agents with k = 39,999: 1.6 * 10^9 edges at 24 bytes are
# 38 GB; 10^6 agents with k = 40 need 4 * 10^7 * 24 + 10^6 * 500 + 2 * 10^6
# * 8 (two history rows) bytes = 1.48 GB: more than 1 GiB, less than any
# machine that runs this suite.
expect("k-in 40000 agents k = 39999", ["simulate", generated("dense", 40000, 39999)], 2,
       "error: graph.agents: 40000 agents with k = 39999 (the fast engine's estimate) need "
       "about 38.4 GB")
expect("k-in beyond RLIMIT_AS", ["simulate", generated("rlimit", 1000000, 40)], 2,
       "error: graph.agents: 1000000 agents with k = 40 (the fast engine's estimate) need about "
       "1.48 GB, more than the 1.07 GB this process may use")

# --- attack --tau: at most 10^7, and the exact engine's estimate.
fig1 = os.path.join(work, "fig1.txt")
with open(fig1, "w") as f:
    f.write("agents 5\n1 2\n1 4\n1 5\n2 1\n2 3\n2 4\n3 1\n3 2\n3 5\n4 3\n4 5\n5 2\n5 3\n")
attack = ["attack", fig1, "--format", "edgelist", "--f", "1", "--strategy", "constant",
          "--async", "--tau"]
expect("attack --tau 10^9", attack + ["1000000000"], 2,
       "error: --tau: 1000000000 is outside [1, 10000000]")
expect("attack --tau 10^7 + 1", attack + ["10000001"], 2,
       "error: --tau: 10000001 is outside [1, 10000000]")
expect("attack --tau 10^7", attack + ["10000000"], 2,
       "error: --tau: 5 agents, 13 edges and tau = 10000000 on the exact engine need about 2.4 GB")

# --- attack --steps: the frozen attack's positions, 48 bytes per agent and
# step: 10^12 steps of 5 agents are 2.4 * 10^14 bytes.
expect("attack --steps 10^12", ["attack", fig1, "--format", "edgelist", "--f", "1", "--strategy",
                                "random", "--steps", "1000000000000"], 2,
       "error: --steps: the positions of 1000000000000 steps of up to 5 malicious agents need "
       "about 2.4e+05 GB")

# --- verify --tau-max: 1..100.
k4 = os.path.join(work, "k4.g6")
with open(k4, "w") as f:
    f.write("C~\n")
verify = ["verify", k4, "--theorem", "async", "--f", "1", "--tau-max"]
expect("verify --tau-max 2000000000", verify + ["2000000000"], 2,
       "error: --tau-max: 2000000000 is outside [1, 100]")
expect("verify --tau-max 101", verify + ["101"], 2, "error: --tau-max: 101 is outside [1, 100]")

# --- verify: a graph beyond 16384 agents is refused as it is read, naming
# its line, before the graphs ahead of it run. graph6 of n = 16385 without
# edges: '~', n in three 6-bit groups (4, 0, 1) plus 63, then
# ceil(16385 * 16384 / 2 / 6) bytes '?'.
n = 16385
big = os.path.join(work, "big.g6")
with open(big, "w") as f:
    f.write("C~\n~" + "".join(chr(63 + (n >> s & 63)) for s in (12, 6, 0)) +
            "?" * -(-(n * (n - 1) // 2) // 6) + "\n")
expect("verify oversized graph", ["verify", big, "--theorem", "sync", "--f", "1"], 2,
       f"error: {big}:2: 16385 agents is outside [2, 16384]")

shutil.rmtree(work)
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all limit checks passed")
