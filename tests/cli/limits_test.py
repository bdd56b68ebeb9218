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
       "error: --decimal: must be in [1, 1000], got 2000000000")
expect("--decimal 1001", ["simulate", scenario("decimal"), "--decimal", "1001"], 2,
       "error: --decimal: must be in [1, 1000], got 1001")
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
       "error: --tau: must be in [1, 10000000], got 1000000000")
expect("attack --tau 10^7 + 1", attack + ["10000001"], 2,
       "error: --tau: must be in [1, 10000000], got 10000001")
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
       "error: --tau-max: must be in [1, 100], got 2000000000")
expect("verify --tau-max 101", verify + ["101"], 2, "error: --tau-max: must be in [1, 100], got 101")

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

# --- simulate --every: 1..2^62, the most steps of a run (a larger N
# writes only k = 0 and the last step, as 2^62 does).
every_csv = os.path.join(work, "every.csv")
expect("simulate --every 2^62", ["simulate", scenario("every"), "--csv", every_csv, "--every",
                                 str(2**62)], 0, "outcome")
expect("simulate --every 2^62 + 1", ["simulate", scenario("every"), "--csv", every_csv,
                                     "--every", str(2**62 + 1)], 2,
       f"error: --every: must be in [1, {2**62}], got {2**62 + 1}")
expect("simulate --every 2^64", ["simulate", scenario("every"), "--csv", every_csv, "--every",
                                 str(2**64)], 2,
       f"error: --every: must be in [1, {2**62}], got {2**64}")

# --- updates.period: any int64 >= 1. The fast engine adds the period to k
# only below 2^31 (k + period <= 2^62 + 2^31 cannot overflow); beyond, the
# agent's update times are computed as k = offset + m * period by
# division. Agent 2 updates at k = 0 and never again: with tau = 3 and 3
# steps its effective delay reaches 3.
for engine in ("exact", "fast"):
    expect(f"updates.period 2^63 - 1 ({engine})",
           ["simulate", scenario("period-max", steps=3, tau=3,
                                 updates={"2": {"period": 2**63 - 1, "offset": 2**63 - 2}}),
            "--engine", engine], 0, "outcome")
expect("updates.period 2^63", ["simulate", scenario("period-above", steps=3, tau=3,
                                                    updates={"2": {"period": 2**63}})], 2,
       f"error: updates.2.period: expected an integer, got {2**63}")

# --- robustness --r: 1..8192 = ceil(16384 / 2), the largest graph the
# decision searches having 16384 agents. Above ceil(n/2) of a graph the
# answer is no, with a warning (a stream of graphs of several sizes
# answers its small graphs rather than stopping). --s: 1..16384, and at most
# each graph's agents (the decision's contract), refused before any graph
# is decided.
robust = ["robustness", fig1, "--format", "edgelist"]
expect("robustness --r 8192", robust + ["--r", "8192"], 0,
       "warning: --r: 8192 is above ceil(n/2) = 3 for graph 1 (5 agents), which is therefore "
       "not 8192-robust")
expect("robustness --r 8193", robust + ["--r", "8193"], 2,
       "error: --r: must be in [1, 8192], got 8193")
expect("robustness --r 2^63 - 1", robust + ["--r", str(2**63 - 1)], 2,
       f"error: --r: must be in [1, 8192], got {2**63 - 1}")
expect("robustness --s 5 of 5 agents", robust + ["--r", "1", "--s", "5"], 0, "")
expect("robustness --s 6 of 5 agents", robust + ["--r", "1", "--s", "6"], 2,
       "error: --s: must be in [1, 5], got 6 (the agents of graph 1)")
expect("robustness --s 16384", robust + ["--r", "1", "--s", "16384"], 2,
       "error: --s: must be in [1, 5], got 16384 (the agents of graph 1)")
expect("robustness --s 16385", robust + ["--r", "1", "--s", "16385"], 2,
       "error: --s: must be in [1, 16384], got 16385")

# --- graph: --agents 1..10000, --f 1..1428 (7f agents), --seed 0..2^64 - 1
# (CLI11 alone reads -1 and 2^64 as 2^64 - 1); and the construction's
# edges, 48 bytes each, within memory: the complete graph on 10^4 agents
# has 99990000 edges (4.8 GB), the proposition's graph of f = 1428 has
# 7 * 1428 * 5711 = 57087156 edges (2.74 GB).
expect("graph --agents 10000", ["graph", "--construction", "kin", "--agents", "10000", "--k",
                                "1"], 0, "")
expect("graph --agents 10001", ["graph", "--construction", "kin", "--agents", "10001", "--k",
                                "1"], 2, "error: --agents: must be in [1, 10000], got 10001")
expect("graph complete 10000 agents", ["graph", "--construction", "complete", "--agents",
                                       "10000"], 2,
       "error: --agents: the complete construction's 99990000 edges need about 4.8 GB")
expect("graph --f 1428", ["graph", "--construction", "proposition", "--f", "1428"], 2,
       "error: --f: the proposition construction's 57087156 edges need about 2.74 GB")
expect("graph --f 1429", ["graph", "--construction", "proposition", "--f", "1429"], 2,
       "error: --f: must be in [1, 1428], got 1429 (7f agents)")
kin = ["graph", "--construction", "kin", "--agents", "5", "--k", "1", "--seed"]
expect("graph --seed 2^64 - 1", kin + [str(2**64 - 1)], 0, "")
expect("graph --seed 2^64", kin + [str(2**64)], 2,
       f"error: --seed: must be in [0, {2**64 - 1}], got {2**64}")
expect("graph --seed -1", kin + ["-1"], 2, f"error: --seed: must be in [0, {2**64 - 1}], got -1")

# --- attack: --f below the graph's agents, --horizon 1..16, --steps
# 0..2^62 / n, --seed 0..2^64 - 1.
bare = ["attack", fig1, "--format", "edgelist"]
expect("attack --f 4 of 5 agents", bare + ["--f", "4", "--strategy", "constant", "--steps", "2"],
       0, "")
expect("attack --f 5 of 5 agents", bare + ["--f", "5", "--strategy", "constant"], 2,
       "error: --f: must be in [0, 4], got 5 (below the graph's agents)")
worst = bare + ["--f", "1", "--strategy", "worst-case", "--malicious", "1", "--steps", "0",
                "--horizon"]
expect("attack --horizon 16", worst + ["16"], 0, "")
expect("attack --horizon 17", worst + ["17"], 2, "error: --horizon: must be in [1, 16], got 17")
steps = bare + ["--f", "1", "--strategy", "constant", "--steps"]
expect("attack --steps 2^62 / 5", steps + ["922337203685477580"], 2,
       "error: --steps: the positions of 922337203685477580 steps of up to 5 malicious agents")
expect("attack --steps 2^62 / 5 + 1", steps + ["922337203685477581"], 2,
       "error: --steps: must be in [0, 922337203685477580], got 922337203685477581 (2^62 "
       "agent-steps over 5 agents)")
seed = bare + ["--f", "1", "--strategy", "random", "--steps", "2", "--seed"]
expect("attack --seed 2^64 - 1", seed + [str(2**64 - 1)], 0, "")
expect("attack --seed 2^64", seed + [str(2**64)], 2,
       f"error: --seed: must be in [0, {2**64 - 1}], got {2**64}")

# --- verify: --steps and --freeze-steps 1..10^6 (an exact run's time grows
# with the square of its steps: days at 10^6); --f 0..16383, below every
# graph's agents; --shard I/N with N in 1..2^31 - 1. K4 is (2,2)-robust:
# its runs agree within a few steps, and it has no frozen runs.
sync = ["verify", k4, "--theorem", "sync"]
expect("verify --steps 10^6", sync + ["--f", "0", "--steps", "1000000"], 0, "")
expect("verify --steps 10^6 + 1", sync + ["--f", "1", "--steps", "1000001"], 2,
       "error: --steps: must be in [1, 1000000], got 1000001")
expect("verify --steps 2^63 - 1", sync + ["--f", "1", "--steps", str(2**63 - 1)], 2,
       f"error: --steps: must be in [1, 1000000], got {2**63 - 1}")
expect("verify --freeze-steps 10^6", sync + ["--f", "0", "--freeze-steps", "1000000"], 0, "")
expect("verify --freeze-steps 10^6 + 1", sync + ["--f", "1", "--freeze-steps", "1000001"], 2,
       "error: --freeze-steps: must be in [1, 1000000], got 1000001")
# --look-ahead 1..16 (as attack --horizon), --random-states 0..100 (each
# state reruns every set against every adversary), --steps-per-tau
# 0..10^6; with f = 0 there is no malicious set, so no run.
expect("verify --look-ahead 16", sync + ["--f", "0", "--look-ahead", "16"], 0, "")
expect("verify --look-ahead 17", sync + ["--f", "1", "--look-ahead", "17"], 2,
       "error: --look-ahead: must be in [1, 16], got 17")
expect("verify --look-ahead 0", sync + ["--f", "1", "--look-ahead", "0"], 2,
       "error: --look-ahead: must be in [1, 16], got 0")
expect("verify --random-states 100", sync + ["--f", "0", "--random-states", "100"], 0, "")
expect("verify --random-states 101", sync + ["--f", "1", "--random-states", "101"], 2,
       "error: --random-states: must be in [0, 100], got 101")
async_k4 = ["verify", k4, "--theorem", "async"]
expect("verify --steps-per-tau 10^6", async_k4 + ["--f", "0", "--steps-per-tau", "1000000"], 0, "")
expect("verify --steps-per-tau 10^6 + 1", async_k4 + ["--f", "1", "--steps-per-tau", "1000001"], 2,
       "error: --steps-per-tau: must be in [0, 1000000], got 1000001")
expect("verify --initial-states nope", sync + ["--f", "1", "--initial-states", "nope"], 2,
       'error: --initial-states: unknown value "nope" (known: uniform, clusters, apart, one-apart, '
       'velocities, random)')
expect("verify --f 16383", sync + ["--f", "16383"], 2,
       "error: --f: f = 16383 needs at least 16384 agents; the graph on line 1 has 4")
expect("verify --f 16384", sync + ["--f", "16384"], 2,
       "error: --f: must be in [0, 16383], got 16384")
# Shard 1 of 2^31 - 1 holds no graph of the one-graph input.
expect("verify --shard 1/2^31 - 1", sync + ["--f", "1", "--shard", f"1/{2**31 - 1}"], 0, "")
expect("verify --shard 0/2^31", sync + ["--f", "1", "--shard", f"0/{2**31}"], 2,
       f"error: --shard: N must be in [1, {2**31 - 1}], got {2**31}")
expect("verify --shard 0/2^63 - 1", sync + ["--f", "1", "--shard", f"0/{2**63 - 1}"], 2,
       f"error: --shard: N must be in [1, {2**31 - 1}], got {2**63 - 1}")

shutil.rmtree(work)
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all limit checks passed")
