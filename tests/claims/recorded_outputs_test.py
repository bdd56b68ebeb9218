#!/usr/bin/env python3
"""Checks claims/recorded_runs.json against the outputs it names.

Usage: recorded_outputs_test.py RECORDED_RUNS_JSON EVIDENCE_DIR

For every recorded run: each output under EVIDENCE_DIR exists and has its
SHA-256; the counts of the outputs' per-graph lines (graphs, graphs by
class, runs, gap outcomes) and their violation lines equal the record's,
and so do the outputs' own summary lines (`dpmsr verify` writes one per
shard). A run recorded through an extract of outputs too large to commit
(extract_of) is checked on what the extract holds: its lines are those of
every graph not in class neither and every violation line, so the record's
counts of those classes, runs of those graphs and violations are
recomputed, and the record's neither count is what the full outputs' lines
leave. Then a control: the same check on a record with one count changed
must fail. Exits 1 with every failure printed.
"""

import copy
import gzip
import hashlib
import json
import os
import sys


def read_lines(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def check_run(run, evidence, where):
    """The failures of one recorded run against its committed outputs."""
    failures = []
    graphs, runs, classes, gap, violations = 0, 0, {}, {}, []
    summaries = []
    for output in run["outputs"]:
        path = os.path.join(evidence, output["file"])
        if not os.path.isfile(path):
            failures.append(f"{where}: output {output['file']} is missing")
            continue
        with open(path, "rb") as f:
            digest = hashlib.sha256(f.read()).hexdigest()
        if digest != output["sha256"]:
            failures.append(f"{where}: {output['file']} has SHA-256 {digest}, "
                            f"the record {output['sha256']}")
        for line in read_lines(path):
            if "summary" in line:
                summaries.append(line["summary"])
                continue
            graphs += 1
            runs += line["runs"]
            classes[line["class"]] = classes.get(line["class"], 0) + 1
            outcome = (line.get("gap") or {}).get("outcome")
            if outcome:
                gap[outcome] = gap.get(outcome, 0) + 1
            if not line["holds"]:
                violations.append({"graph": line["graph"], "class": line["class"],
                                   "violation": line["violation"]})
    extract = "extract_of" in run
    recorded_classes = dict(run["classes"])
    if extract:
        # Only the lines of graphs not in class neither (and violation lines)
        # are committed; the neither count is what the full outputs leave.
        full_graphs = sum(o["lines"] - o["summaries"] for o in run["extract_of"])
        if full_graphs != run["graphs"]:
            failures.append(f"{where}: the full outputs hold {full_graphs} graphs, "
                            f"the record {run['graphs']}")
        neither = recorded_classes.pop("neither", 0)
        classes.pop("neither", None)
        if neither + sum(recorded_classes.values()) != run["graphs"]:
            failures.append(f"{where}: classes do not add up to {run['graphs']}")
        if runs + neither * run["runs_per_neither_graph"] != run["runs"]:
            failures.append(f"{where}: {runs} runs in the extract plus {neither} x "
                            f"{run['runs_per_neither_graph']} is not {run['runs']}")
    else:
        if graphs != run["graphs"]:
            failures.append(f"{where}: {graphs} graphs in the outputs, the record {run['graphs']}")
        if runs != run["runs"]:
            failures.append(f"{where}: {runs} runs in the outputs, the record {run['runs']}")
    if classes != recorded_classes:
        failures.append(f"{where}: classes {classes} in the outputs, the record {recorded_classes}")
    if gap != run.get("gap", {}):
        failures.append(f"{where}: gap {gap} in the outputs, the record {run.get('gap', {})}")
    if violations != run["violations"]:
        failures.append(f"{where}: violations {violations} in the outputs, "
                        f"the record {run['violations']}")
    # The summary lines `dpmsr verify` wrote, added over the shards.
    if summaries:
        total = {"graphs": 0, "runs": 0, "violations": 0, "classes": {}, "gap": {}}
        for s in summaries:
            for key in ("graphs", "runs", "violations"):
                total[key] += s[key]
            for key in ("classes", "gap"):
                for name, n in s.get(key, {}).items():
                    total[key][name] = total[key].get(name, 0) + n
        expected = {"graphs": run["graphs"], "runs": run["runs"],
                    "violations": len(run["violations"]), "classes": run["classes"],
                    "gap": run.get("gap", {})}
        if total != expected:
            failures.append(f"{where}: the outputs' summaries say {total}, the record {expected}")
    elif not extract:
        failures.append(f"{where}: no summary line in the outputs")
    return failures


def check(record, evidence):
    failures = []
    for i, run in enumerate(record["runs"]):
        where = f"runs[{i}] ({run['theorem']}, f = {run['f']}, {run['family']})"
        failures += check_run(run, evidence, where)
    return failures


def main():
    recorded_path, evidence = sys.argv[1:3]
    with open(recorded_path, encoding="utf-8") as f:
        record = json.load(f)
    failures = check(record, evidence)
    # Control: one count off by one must be caught in every run.
    for i, run in enumerate(record["runs"]):
        changed = copy.deepcopy(run)
        name = sorted(changed["classes"])[0]
        changed["classes"][name] += 1
        if not check_run(changed, evidence, f"runs[{i}]"):
            failures.append(f"control: runs[{i}] with classes.{name} one more still passes")
    for failure in failures:
        print("FAIL:", failure)
    print(f"{len(record['runs'])} recorded runs checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
