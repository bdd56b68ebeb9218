#!/usr/bin/python3
"""The synchronous DP-MSR step in NumPy: what a user would write instead of
the fast engine, as the benchmark's point of comparison.

The step is `eqn: SecondOrderDynamicsDicrete` with the control law
`eqn: DelayControl1` at tau = 0 on a graph where every agent has the same
in-degree d (k-in digraphs): each agent sorts the relative positions
r_j = x_j - x_i of its in-neighbours, ignores the t = f largest of those
>= 0 and the t smallest of those <= 0 (step 2 of DP-MSR), and uses the
weight a_ij = 1 / (1 + m_i) for its m_i kept neighbours (weights "kept").
Ties between equal relative values are broken by position in the sorted row,
which drops the same number of values as the paper's rule and so gives the
same sums; which of two equal neighbours is dropped does not change x[k+1].

Modes:
  bench: throughput in agent-steps per second for each --n, on a random k-in
         digraph (each agent draws d distinct in-neighbours other than
         itself), integer positions in [-1000, 1000], v0 = 0, T = 1/4,
         alpha = 5, f = 2 (the fast engine's benchmark scenario); JSON lines
         on stdout or --json FILE.
  check: writes a scenario with explicit edges and dyadic positions, runs
         `DPMSR simulate --engine fast --csv` on it, and compares every
         position and velocity at every step with this implementation:
         |numpy - dpmsr| <= 1e-9 (1 + |x|). The values are the same sums in
         a different order, so they differ by a few ulps; positions stay
         below 2^10, so 1e-9 is far above rounding, and a wrong trimming
         decision in the first steps (position gaps >= 2^-4) moves a value
         by orders of magnitude more. Exits 1 on a disagreement.

Usage:
  numpy_step.py bench [--n N ...] [--degree D] [--f F] [--steps K] [--json FILE]
  numpy_step.py check --dpmsr PATH [--n N] [--degree D] [--f F] [--steps K]

Run it with Debian's python3 (/usr/bin/python3), where python3-numpy lives.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
except ImportError:
    # As a test ("check"), a missing numpy skips (ctest's skip code 77)
    # with the package named, except in CI, which must run every test.
    message = ("numpy: not importable by %s; install python3-numpy and run /usr/bin/python3"
               % sys.executable)
    if "check" in sys.argv[1:2] and os.environ.get("CI", "") in ("", "false"):
        print("SKIP: needs " + message)
        sys.exit(77)
    sys.exit("error: " + message)

T = 0.25
ALPHA = 5.0


def random_kin(n, d, rng):
    """in_nbrs[i] = d distinct agents other than i, ascending (n x d)."""
    nbrs = np.empty((n, d), dtype=np.int64)
    for start in range(0, n, 1 << 16):
        stop = min(n, start + (1 << 16))
        rows = stop - start
        # d draws from the n - 1 others: shift draws >= i by one; redraw
        # rows with a repeat (rare for d << n).
        draw = rng.integers(0, n - 1, size=(rows, d))
        own = np.arange(start, stop)[:, None]
        draw = draw + (draw >= own)
        draw.sort(axis=1)
        bad = np.nonzero((np.diff(draw, axis=1) == 0).any(axis=1))[0]
        for r in bad:
            others = np.delete(np.arange(n), start + r)
            draw[r] = np.sort(rng.choice(others, size=d, replace=False))
        nbrs[start:stop] = draw
    return nbrs


def step(x, v, nbrs, f):
    """One synchronous DP-MSR step; returns (x[k+1], v[k+1])."""
    d = nbrs.shape[1]
    r = x[nbrs] - x[:, None]
    s = np.sort(r, axis=1)
    upper = np.minimum(f, (r >= 0).sum(axis=1))  # dropped from the top
    lower = np.minimum(f, (r <= 0).sum(axis=1))  # dropped from the bottom
    col = np.arange(d)[None, :]
    kept = (col >= lower[:, None]) & (col < d - upper[:, None])
    m = kept.sum(axis=1)
    u = np.where(kept, s, 0.0).sum(axis=1) / (1 + m) - ALPHA * v
    return x + T * v + (T * T / 2) * u, v + T * u


def bench(args):
    out = open(args.json, "w") if args.json else sys.stdout
    rng = np.random.default_rng(1)
    for n in args.n:
        nbrs = random_kin(n, args.degree, rng)
        x = rng.integers(-1000, 1001, size=n).astype(np.float64)
        v = np.zeros(n)
        step(x, v, nbrs, args.f)  # warm-up: page faults, NumPy's caches
        best = float("inf")
        for _ in range(args.repeat):
            xs, vs = x, v
            start = time.perf_counter()
            for _ in range(args.steps):
                xs, vs = step(xs, vs, nbrs, args.f)
            best = min(best, time.perf_counter() - start)
        rate = n * args.steps / best
        print(json.dumps({"implementation": "numpy", "n": n, "degree": args.degree,
                          "f": args.f, "steps": args.steps, "seconds": best,
                          "agent_steps_per_second": rate,
                          "numpy": np.__version__}), file=out, flush=True)
    return 0


def check(args):
    n, d = args.n[0], args.degree
    rng = np.random.default_rng(7)
    nbrs = random_kin(n, d, rng)
    # Dyadic positions k / 16: read exactly by both, distinct enough that a
    # trimming mistake shows.
    x = rng.integers(-16000, 16001, size=n) / 16.0
    v = np.zeros(n)
    scenario = {
        "description": "numpy_step.py check: random in-degree-%d digraph" % d,
        "agents": n,
        "edges": [[int(nbrs[i, q]) + 1, i + 1] for i in range(n) for q in range(d)],
        "T": "1/4", "alpha": 5, "f": args.f,
        "x0": [repr(float(a)) for a in x], "v0": [0] * n,
        "steps": args.steps,
    }
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "scenario.json")
        with open(path, "w") as fh:
            json.dump(scenario, fh)
        csv = os.path.join(tmp, "out.csv")
        run = subprocess.run([args.dpmsr, "simulate", path, "--engine", "fast", "--csv", csv],
                             capture_output=True, text=True)
        if run.returncode != 0:
            sys.stderr.write(run.stderr)
            print("error: dpmsr: exit %d" % run.returncode, file=sys.stderr)
            return 1
        rows = np.loadtxt(csv, delimiter=",", skiprows=1)
    worst = 0.0
    for k in range(args.steps + 1):
        at = rows[rows[:, 0] == k]
        if at.shape[0] != n:
            print("error: csv: %d rows at k = %d, expected %d" % (at.shape[0], k, n),
                  file=sys.stderr)
            return 1
        order = np.argsort(at[:, 1])
        for name, ours, theirs in (("x", x, at[order, 2]), ("v", v, at[order, 3])):
            gap = np.abs(ours - theirs)
            tol = 1e-9 * (1 + np.abs(ours))
            if (gap > tol).any():
                i = int(np.argmax(gap - tol))
                print("error: %s of agent %d at k = %d: numpy %r, dpmsr %r" %
                      (name, i + 1, k, ours[i], theirs[i]), file=sys.stderr)
                return 1
            worst = max(worst, float(gap.max()))
        if k < args.steps:
            x, v = step(x, v, nbrs, args.f)
    print("numpy step agrees with dpmsr --engine fast: %d agents, in-degree %d, f = %d, "
          "%d steps, largest difference %.3g" % (n, d, args.f, args.steps, worst))
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mode", choices=["bench", "check"])
    parser.add_argument("--n", type=int, nargs="+", default=[10**3, 10**4, 10**5, 10**6])
    parser.add_argument("--degree", type=int, default=10)
    parser.add_argument("--f", type=int, default=2)
    parser.add_argument("--steps", type=int, default=None)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json")
    parser.add_argument("--dpmsr")
    args = parser.parse_args()
    for name, value, low in (("--degree", args.degree, 1), ("--f", args.f, 0),
                             ("--repeat", args.repeat, 1)):
        if value < low:
            parser.error("%s: must be >= %d, got %d" % (name, low, value))
    if any(n <= args.degree for n in args.n):
        parser.error("--n: every n must exceed --degree (%d)" % args.degree)
    if args.steps is None:
        args.steps = 10 if args.mode == "bench" else 20
    if args.steps < 1:
        parser.error("--steps: must be >= 1, got %d" % args.steps)
    if args.mode == "check":
        if not args.dpmsr:
            parser.error("--dpmsr: check needs the dpmsr binary")
        if len(args.n) != 1:
            parser.error("--n: check takes one n")
        return check(args)
    return bench(args)


if __name__ == "__main__":
    sys.exit(main())
