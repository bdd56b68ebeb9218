#!/usr/bin/env python3
"""A straightforward exact model of synchronous DP-MSR with Python's fractions.

Written independently of the C++ engine, as the exact engine's yardstick: the
paper's synchronous example (Section `sect: simulations`: Fig. 1 graph,
T = 0.3, alpha = 3.67, f = 1, agent 1 malicious and fixed at 10, weights
1/(1 + kept)). Usage:

  python_fractions_model.py STEPS [--repeat R] [--print-final]

prints `seconds=S` (the best of R timed runs of the simulation alone) and,
with --print-final, the final positions and velocities as exact fractions,
one `agent,x,v` line per agent, for cross-checking the C++ engine.
"""
import sys
import time
from fractions import Fraction

IN_NEIGHBOURS = {1: [2, 4], 2: [1, 4], 3: [2, 4, 5], 4: [1, 2], 5: [1, 2, 4]}
T = Fraction(3, 10)
ALPHA = Fraction(367, 100)
F = 1
MALICIOUS = {1: Fraction(10)}


def trim(relative):
    """relative: list of (value, agent) in ascending agent order -> kept agents."""
    upper = sorted((p for p in relative if p[0] >= 0), key=lambda p: (-p[0], p[1]))
    lower = sorted((p for p in relative if p[0] <= 0), key=lambda p: (p[0], p[1]))
    dropped = {a for _, a in upper[:F]} | {a for _, a in lower[:F]}
    return [a for _, a in relative if a not in dropped]


def simulate(steps):
    x = {1: Fraction(10), 2: Fraction(4), 3: Fraction(5, 2), 4: Fraction(1), 5: Fraction(8)}
    v = {1: Fraction(0), 2: Fraction(-6), 3: Fraction(-5), 4: Fraction(1), 5: Fraction(4)}
    for _ in range(steps):
        nx, nv = {}, {}
        for i in x:
            if i in MALICIOUS:
                target = MALICIOUS[i]
                nx[i] = target
                nv[i] = 2 * (target - x[i]) / T - v[i]
                continue
            kept = trim([(x[j] - x[i], j) for j in IN_NEIGHBOURS[i]])
            a = Fraction(1, 1 + len(kept))
            u = sum((a * (x[j] - x[i]) for j in kept), Fraction(0)) - ALPHA * v[i]
            nx[i] = x[i] + T * v[i] + T * T / 2 * u
            nv[i] = v[i] + T * u
        x, v = nx, nv
    return x, v


def main():
    steps = int(sys.argv[1])
    repeat = int(sys.argv[sys.argv.index("--repeat") + 1]) if "--repeat" in sys.argv else 1
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        x, v = simulate(steps)
        best = min(best, time.perf_counter() - start)
    print(f"seconds={best:.6f}")
    if "--print-final" in sys.argv:
        for i in sorted(x):
            print(f"{i},{x[i]},{v[i]}")


if __name__ == "__main__":
    main()
