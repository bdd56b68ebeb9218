#!/usr/bin/env python3
"""Runs `dpmsr reproduce --budget quick` and checks its report.

Usage: reproduce_test.py DPMSR REGISTRY_JSON REPRODUCTION_MD

Skipped (exit 77) without gnuplot, except in CI. Checks: the run exits 0; report.json lists every claim of the registry, in
its order, with its statement, kind and command, a known status, nonempty
evidence and files that exist; every claim has a control that came out as
it must (a nearby false statement refuted, or for a failing check a nearby
true one holding), or says why none can be built; every claim not
reproduced carries what its status promises (the hypotheses its
counterexample meets, the readings, the failing proof step, the missing
data); the bound claims print their margins and the rate is flagged weak;
report.md has a table row per claim with the same status, a headline
counting every status, shows every figure, and every link in it resolves
(docs/check_links.py: each `(#anchor)` to a heading as GitHub anchors it); the statuses equal those of
the committed full-budget report (the table of docs/reproduction.md); the
theorem claims cite as many graphs of the recorded runs as
claims/recorded_runs.json holds in their classes; and an unknown --claim, an unknown --budget and an unwritable --out exit 2
naming the option. Exits 1 with every failure printed.
"""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

STATUSES = ["reproduced", "refuted", "proof step fails", "reading-dependent", "differs",
            "underdetermined", "not checkable"]
ROW = re.compile(r"^\| `(?P<label>[^`]*)` \|.*\| (?P<status>" + "|".join(STATUSES) + r") \|")
# Claims that are bounds: each must print the measured quantity beside it.
BOUNDS = ["eqn:  SafetyInterval", "eqn:  DelaySafetyInterval", "cor:Synch",
          "cor:Synch (from time 1)", "fig:syncposrobust", "fig:asyncposrobust"]
# The theorem claims over graph families: the theorem of the recorded runs
# they cite and the classes of their condition, f spelled out as
# `dpmsr verify` names them ("3-robust" is (2f+1)-robust for f = 1).
ROBUST_2F1 = lambda f: f"{2 * f + 1}-robust"
ROBUST_F1 = lambda f: f"({f + 1},{f + 1})-robust only"
NEITHER = lambda f: "neither"
RECORDED = {
    "NecSufSynch (sufficiency)": ("sync", [ROBUST_2F1, ROBUST_F1]),
    "NecSufSynch (necessity)": ("sync", [NEITHER]),
    "eqn:  SafetyInterval": ("sync", [ROBUST_2F1, ROBUST_F1]),
    "Theorem: DelaySuf (sufficiency)": ("async", [ROBUST_2F1]),
    "Theorem: DelaySuf (necessity)": ("async", [NEITHER]),
    "eqn:  DelaySafetyInterval": ("async", [ROBUST_2F1]),
}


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
    if shutil.which("gnuplot") is None:
        # The figures need gnuplot: skipped (ctest's skip code) with the
        # package named, except in CI, which must run every test.
        if os.environ.get("CI", "") not in ("", "false"):
            print("FAIL: gnuplot is not on PATH (Debian package gnuplot-nox); CI must run every test")
            return 1
        print("SKIP: needs gnuplot (Debian package gnuplot-nox: apt-get install gnuplot-nox)")
        return 77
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
            status = claim.get("status")
            if status in ("refuted", "differs", "proof step fails") and not claim.get("files"):
                failures.append(f"{label}: a finding without a file that reruns")
            control = claim.get("control")
            if control is None and not claim.get("no_control"):
                failures.append(f"{label}: no control and no reason why none")
            if control is not None and not control.get("as_expected"):
                failures.append(f"{label}: the control {control.get('statement')!r} came out "
                                f"{'refuted' if control.get('refuted') else 'holding'}: the "
                                f"check cannot decide the other way")
            if status == "refuted" and not claim.get("hypotheses"):
                failures.append(f"{label}: refuted without the hypotheses its counterexample meets")
            if status == "proof step fails" and not (claim.get("failed_step")):
                failures.append(f"{label}: proof step fails without the step named")
            if status == "reading-dependent" and len(claim.get("readings", [])) < 2:
                failures.append(f"{label}: reading-dependent with fewer than two readings")
            if status == "reading-dependent" and not claim["readings"][0].get("holds"):
                failures.append(f"{label}: the first reading (the charitable one) fails")
            if status == "underdetermined" and not (claim.get("missing") and claim.get("readings")):
                failures.append(f"{label}: underdetermined without the missing data and outcomes")
            if label in BOUNDS and not claim.get("margins"):
                failures.append(f"{label}: a bound without its margin")
            if not isinstance(claim.get("seconds"), (int, float)):
                failures.append(f"{label}: no seconds")
            for path in claim.get("files", []):
                if not os.path.isfile(os.path.join(out, path)):
                    failures.append(f"{label}: file {path} missing")
        with open(os.path.join(os.path.dirname(registry_path), "recorded_runs.json"),
                  encoding="utf-8") as f:
            recorded = json.load(f)["runs"]
        for label, (theorem, classes) in RECORDED.items():
            claim = next((c for c in claims if c["label"] == label), None)
            expected = sum(run["classes"].get(name(run["f"]), 0) for run in recorded
                           if run["theorem"] == theorem for name in classes)
            got = (claim or {}).get("values", {}).get("recorded graphs")
            if got != str(expected):
                failures.append(f"{label}: cites {got} graphs of the recorded runs, "
                                f"claims/recorded_runs.json has {expected}")
            if claim and "recorded runs of `dpmsr verify`" not in claim.get("evidence", ""):
                failures.append(f"{label}: the evidence does not cite the recorded runs")
        rate = next((c for c in claims if c["label"] == "cor:Synch (from time 1)"), None)
        if rate and not any(m.get("weak") for m in rate.get("margins", [])):
            failures.append("cor:Synch (from time 1): the rate bound is not flagged weak")
        with open(os.path.join(out, "report.md"), encoding="utf-8") as f:
            markdown = f.read()
        headline = markdown.split("\n")[2]
        for status in STATUSES:
            if not re.search(r"\d+ " + re.escape(status) + r"\b", headline):
                failures.append(f"the headline does not count {status!r}: {headline!r}")
        quick = table_statuses(markdown)
        for claim in claims:
            if quick.get(claim["label"]) != claim["status"]:
                failures.append(f"{claim['label']}: report.md says {quick.get(claim['label'])}")
            for path in claim.get("files", []):
                if path.endswith(".png") and f"]({path})" not in markdown:
                    failures.append(f"report.md does not show {path}")
        links = subprocess.run(
            [sys.executable, os.path.join(os.path.dirname(reproduction_md), "check_links.py"),
             out, "report.md"], capture_output=True, text=True)
        if links.returncode != 0:
            failures += [f"report.md: {line}" for line in links.stdout.splitlines()]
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
