#!/usr/bin/env python3
"""Runs `dpmsr reproduce --budget quick` and checks its report.

Usage: reproduce_test.py DPMSR REGISTRY_JSON REPRODUCTION_MD

Checks: the run exits 0; report.json lists every claim of the registry, in
its order, with its statement, kind and command, a known status, nonempty
evidence and files that exist; report.md has a table row per claim with the
same status and shows every figure; the statuses equal those of the
committed full-budget report (the table of docs/reproduction.md); and an
unknown --claim, an unknown --budget and an unwritable --out exit 2 naming
the option. Exits 1 with every failure printed.
"""

import json
import os
import re
import subprocess
import sys
import tempfile

STATUSES = {"reproduced", "refuted", "differs", "not checkable"}
ROW = re.compile(r"^\| `(?P<label>[^`]*)` \|.*\| (?P<status>reproduced|refuted|differs|not checkable) \|")


def table_statuses(markdown):
    """label -> status from the rows of a report table."""
    out = {}
    for line in markdown.splitlines():
        m = ROW.match(line)
        if m:
            out[m.group("label").replace("\\|", "|")] = m.group("status")
    return out


def main():
    dpmsr, registry_path, reproduction_md = sys.argv[1:4]
    failures = []
    with open(registry_path, encoding="utf-8") as f:
        registry = json.load(f)["claims"]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "report")
        run = subprocess.run([dpmsr, "reproduce", "--budget", "quick", "--out", out],
                             capture_output=True, text=True)
        if run.returncode != 0:
            failures.append(f"reproduce exited {run.returncode}: {run.stderr[-2000:]}")
        for i, claim in enumerate(registry):
            if f"[{i + 1}/{len(registry)}] {claim['label']} ..." not in run.stderr:
                failures.append(f"no progress line for {claim['label']}")
        with open(os.path.join(out, "report.json"), encoding="utf-8") as f:
            report = json.load(f)
        claims = report["claims"]
        if [c["label"] for c in claims] != [c["label"] for c in registry]:
            failures.append("report.json does not list the registry's claims in order")
        for entry, claim in zip(registry, claims):
            label = claim["label"]
            for key in ("statement", "kind", "command"):
                if claim.get(key) != entry[key]:
                    failures.append(f"{label}: {key} differs from the registry")
            if claim.get("status") not in STATUSES:
                failures.append(f"{label}: status {claim.get('status')!r}")
            if not claim.get("evidence"):
                failures.append(f"{label}: no evidence")
            if claim.get("status") in ("refuted", "differs") and not claim.get("files"):
                failures.append(f"{label}: a finding without a file that reruns")
            if not isinstance(claim.get("seconds"), (int, float)):
                failures.append(f"{label}: no seconds")
            for path in claim.get("files", []):
                if not os.path.isfile(os.path.join(out, path)):
                    failures.append(f"{label}: file {path} missing")
        with open(os.path.join(out, "report.md"), encoding="utf-8") as f:
            markdown = f.read()
        quick = table_statuses(markdown)
        for claim in claims:
            if quick.get(claim["label"]) != claim["status"]:
                failures.append(f"{claim['label']}: report.md says {quick.get(claim['label'])}")
            for path in claim.get("files", []):
                if path.endswith(".png") and f"]({path})" not in markdown:
                    failures.append(f"report.md does not show {path}")
        figures = [p for c in claims for p in c.get("files", []) if p.endswith(".png")]
        for name in ("syncposconventional", "syncposrobust", "syncposnotrobust",
                     "asyncposnotrobust", "asyncposrobust"):
            for ext in ("png", "svg"):
                if f"figures/fig-{name}.{ext}" not in [p for c in claims for p in c.get("files", [])]:
                    failures.append(f"figure fig-{name}.{ext} missing")
        if not figures:
            failures.append("no figures")

        with open(reproduction_md, encoding="utf-8") as f:
            committed = table_statuses(f.read())
        for claim in claims:
            if committed.get(claim["label"]) != claim["status"]:
                failures.append(f"{claim['label']}: quick budget {claim['status']}, "
                                f"docs/reproduction.md {committed.get(claim['label'])}")
        if set(committed) != {c["label"] for c in claims}:
            failures.append("docs/reproduction.md lists other claims than the registry")

        blocker = os.path.join(tmp, "a-file")
        with open(blocker, "w", encoding="utf-8") as f:
            f.write("x")
        for args, option in ((["--claim", "fig:nothing"], "--claim"),
                             (["--budget", "huge"], "--budget"),
                             (["--out", os.path.join(blocker, "out"), "--claim", "fig:robustgraph"],
                              "--out")):
            bad = subprocess.run([dpmsr, "reproduce"] + args, capture_output=True, text=True)
            if bad.returncode != 2 or f"error: {option}:" not in bad.stderr:
                failures.append(f"{args}: exit {bad.returncode}, stderr {bad.stderr.strip()!r}")

    for failure in failures:
        print("FAIL:", failure)
    print(f"{len(registry)} claims checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
