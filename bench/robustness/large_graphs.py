#!/usr/bin/python3
"""`dpmsr robustness` on the networks above 64 agents, as a user runs it.

Two reports, each from the CLI end to end (wall time of the whole process:
reading, the sufficient conditions, the searches, the output):

  constructions: the full profile (`dpmsr robustness FILE --json`) of every
    construction of `dpmsr graph` at n = 101, 128, 256 (complete; circulant
    with k = 2 and k = n/4; preferential attachment with r = 3 and r = 8;
    the Proposition's graph for the largest f with 7f <= n; Erdos-Renyi
    p = 0.5; k-in with k = 8), with the default algorithm and with each
    single exact algorithm (bnb, sat), each capped at --cap seconds. Reports
    default / best single algorithm per graph.
  kin: k-in digraphs with --kin-n agents and k = 8, 10: the largest r the
    sufficient conditions prove (`--r R --certificate`, R from 1 up while a
    proof answers, each run timed), and the decisions r = 2 and r = 3 by the
    default algorithm with --kin-cap seconds.

JSON lines on stdout or --json FILE, then a Markdown summary on stderr.

Usage: large_graphs.py --dpmsr PATH [--reports constructions kin]
                       [--n 101 128 256] [--cap 10] [--kin-n 1000 2000 10000]
                       [--kin-cap 60] [--json FILE]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time


def construction_args(family, n):
    """`dpmsr graph` arguments for a family at about n agents, or None."""
    if family == "complete":
        return ["--construction", "complete", "--agents", str(n)]
    if family == "circulant-2":
        return ["--construction", "circulant", "--agents", str(n), "--k", "2"]
    if family == "circulant-n/4":
        return ["--construction", "circulant", "--agents", str(n), "--k", str(n // 4)]
    if family == "attachment-3":
        return ["--construction", "attachment", "--agents", str(n), "--r", "3"]
    if family == "attachment-8":
        return ["--construction", "attachment", "--agents", str(n), "--r", "8"]
    if family == "proposition":
        return ["--construction", "proposition", "--f", str(n // 7)]
    if family == "er-0.5":
        return ["--construction", "er", "--agents", str(n), "--p", "0.5"]
    if family == "kin-8":
        return ["--construction", "kin", "--agents", str(n), "--k", "8"]
    raise ValueError(family)


FAMILIES = ["complete", "circulant-2", "circulant-n/4", "attachment-3", "attachment-8",
            "proposition", "er-0.5", "kin-8"]


def write_graph(dpmsr, args, folder):
    path = os.path.join(folder, "graph.txt")
    with open(path, "w") as out:
        subprocess.run([dpmsr, "graph"] + args, stdout=out, check=True)
    return path


def timed(cmd, timeout):
    """(seconds, parsed JSON line or None, exit code) of one CLI run."""
    start = time.monotonic()
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return time.monotonic() - start, None, "timeout"
    seconds = time.monotonic() - start
    line = done.stdout.strip().splitlines()
    result = json.loads(line[-1]) if done.returncode == 0 and line else None
    return seconds, result, done.returncode


def constructions(dpmsr, sizes, cap, algorithms, families, emit):
    with tempfile.TemporaryDirectory() as folder:
        for n in sizes:
            for family in families:
                path = write_graph(dpmsr, construction_args(family, n), folder)
                row = {"report": "constructions", "family": family, "n_requested": n}
                for algorithm in algorithms:
                    cmd = [dpmsr, "robustness", path, "--format", "edgelist", "--json",
                           "--time-limit", str(cap), "--algorithm", algorithm]
                    seconds, result, code = timed(cmd, cap * 3 + 30)
                    complete = bool(result) and "profile" in result
                    row[algorithm] = {"seconds": round(seconds, 4), "complete": complete,
                                      "exit": code}
                    if result:
                        row["agents"] = result["agents"]
                        row["edges"] = result["edges"]
                        if complete:
                            row["max_r"] = result["max_r"]
                        else:
                            row.setdefault("max_r_bounds", result.get("max_r_bounds"))
                emit(row)


def kin(dpmsr, sizes, cap, emit):
    with tempfile.TemporaryDirectory() as folder:
        for n in sizes:
            for k in [8, 10]:
                path = write_graph(dpmsr, ["--construction", "kin", "--agents", str(n),
                                           "--k", str(k), "--seed", "1"], folder)
                proved, proof_seconds = 0, 0.0
                for r in range(1, k + 1):
                    # A cap of 1 s: the conditions take milliseconds; past
                    # them the search starts, and the proof has failed.
                    cmd = [dpmsr, "robustness", path, "--format", "edgelist", "--r", str(r),
                           "--json", "--certificate", "--time-limit", "1"]
                    seconds, result, _ = timed(cmd, 60)
                    if not result or "proof" not in result:
                        break
                    proved, proof_seconds = r, seconds
                row = {"report": "kin", "n": n, "k": k, "proved_r": proved,
                       "proof_seconds": round(proof_seconds, 4)}
                for r in [2, 3]:
                    cmd = [dpmsr, "robustness", path, "--format", "edgelist", "--r", str(r),
                           "--json", "--time-limit", str(cap)]
                    seconds, result, code = timed(cmd, cap * 3 + 30)
                    row[f"r{r}"] = {"seconds": round(seconds, 3),
                                    "status": result["status"] if result else f"exit {code}"}
                emit(row)


def summary(rows):
    lines = []
    cons = [r for r in rows if r["report"] == "constructions"]
    if cons:
        lines += ["| family | n | edges | max r | default | bnb | sat | default / best |",
                  "|---|---|---|---|---|---|---|---|"]
        for r in cons:
            def cell(a):
                x = r.get(a)
                if not x:
                    return "-"
                return f"{x['seconds']:.2f} s" + ("" if x["complete"] else " (undecided)")
            done = [r[a]["seconds"] for a in ["bnb", "sat"] if a in r and r[a]["complete"]]
            default = r.get("portfolio", {"complete": False})
            ratio = (f"{default['seconds'] / min(done):.2f}" if done and default["complete"]
                     else ("best undecided" if not done else "default undecided"))
            max_r = r.get("max_r", r.get("max_r_bounds"))
            lines.append(f"| {r['family']} | {r.get('agents')} | {r.get('edges')} | {max_r} | "
                         f"{cell('portfolio')} | {cell('bnb')} | {cell('sat')} | {ratio} |")
    kins = [r for r in rows if r["report"] == "kin"]
    if kins:
        lines += ["", "| n | k | r proved without search (time) | r = 2 | r = 3 |",
                  "|---|---|---|---|---|"]
        for r in kins:
            lines.append(f"| {r['n']} | {r['k']} | {r['proved_r']} ({r['proof_seconds']:.2f} s) | "
                         f"{r['r2']['status']} ({r['r2']['seconds']:.1f} s) | "
                         f"{r['r3']['status']} ({r['r3']['seconds']:.1f} s) |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dpmsr", required=True)
    ap.add_argument("--reports", nargs="+", default=["constructions", "kin"])
    ap.add_argument("--n", nargs="+", type=int, default=[101, 128, 256])
    ap.add_argument("--cap", type=float, default=10)
    ap.add_argument("--algorithms", nargs="+", default=["portfolio", "bnb", "sat"],
                    help="constructions: the algorithms to run (the summary needs all three)")
    ap.add_argument("--families", nargs="+", default=FAMILIES, choices=FAMILIES)
    ap.add_argument("--kin-n", nargs="+", type=int, default=[1000, 2000, 10000])
    ap.add_argument("--kin-cap", type=float, default=60)
    ap.add_argument("--json")
    a = ap.parse_args()
    out = open(a.json, "w") if a.json else sys.stdout
    rows = []

    def emit(row):
        rows.append(row)
        print(json.dumps(row), file=out, flush=True)

    if "constructions" in a.reports:
        constructions(a.dpmsr, a.n, a.cap, a.algorithms, a.families, emit)
    if "kin" in a.reports:
        kin(a.dpmsr, a.kin_n, a.kin_cap, emit)
    print(summary(rows), file=sys.stderr)


if __name__ == "__main__":
    main()
