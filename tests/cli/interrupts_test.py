#!/usr/bin/env python3
"""Usage: interrupts_test.py DPMSR_BINARY VERIFY_GRAPHS [SEED]

SIGINT and SIGTERM sent to long runs of dpmsr at seeded random moments
(the seed is printed; give it to replay): simulate on both engines with
--csv FILE and --hdf5 FILE, simulate --csv -, attack, verify and reproduce. Each
run must exit 128 + the signal, say in its last stderr line where it
stopped and what it kept, and leave no target file and no temporary: only
PATH.incomplete, the CSV's rows whole steps up to the comment line "#
incomplete: ..." that says where it stopped, the HDF5 file an HDF5 file
(simulate_output_test reads one back). verify's lines must each be a
whole graph's and the next graph's line the one to resume from; reproduce
must write no report. A rerun without the signal must then be complete.
attack must stop at a step boundary of the attack, or between the
candidate malicious sets it rates, saying where, with nothing on standard
output and no --out file or temporary, and rerun complete; so must the
adaptive attack's run of simulate, before any output.
VERIFY_GRAPHS is a digraph6 file of many graphs. Every failed check is
reported; the script exits 1 if any failed.
"""

import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

DPMSR = sys.argv[1]
GRAPHS = sys.argv[2]
SEED = int(sys.argv[3]) if len(sys.argv) > 3 else random.SystemRandom().randrange(10**6)
print(f"seed {SEED}")
rng = random.Random(SEED)
SIGNALS = {signal.SIGINT: "SIGINT", signal.SIGTERM: "SIGTERM"}
HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"

failures = []


def fail(name, message):
    failures.append(f"{name}: {message}")
    print(f"FAIL: {name}: {message}")


def interrupted_run(args, sig, delay, stop_within=60):
    """Runs dpmsr ARGS, sends `sig` after `delay` s; (status, stdout, stderr).

    A run that has not stopped `stop_within` s after the signal is killed
    (status None)."""
    p = subprocess.Popen([DPMSR] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         stdin=subprocess.DEVNULL)
    time.sleep(delay)
    p.send_signal(sig)
    try:
        out, err = p.communicate(timeout=stop_within)
        status = p.returncode
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
        status = None
    return status, out.decode(errors="replace"), err.decode(errors="replace")


def run(args, cwd=None):
    r = subprocess.run([DPMSR] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       stdin=subprocess.DEVNULL, cwd=cwd, timeout=300)
    return r.returncode, r.stdout.decode(errors="replace"), r.stderr.decode(errors="replace")


def expect_interrupted(name, status, err, sig, pattern):
    """Exit 128 + sig and the last stderr line matching `pattern`; its match."""
    if status is None:
        fail(name, "did not stop after the signal (killed)")
    elif status != 128 + sig:
        fail(name, f"exit status {status}, expected {128 + sig}; stderr: {err!r}")
    lines = err.splitlines()
    last = lines[-1] if lines else ""
    match = re.fullmatch(f"error: interrupted by {SIGNALS[sig]}: {pattern}", last)
    if not match:
        fail(name, f"last stderr line {last!r} does not match {pattern!r}")
    return match


def check_csv_rows(name, text, every, steps, last_written):
    """The CSV's rows are whole written steps k = 0, every, ... up to last_written."""
    lines = text.splitlines()
    if not lines or lines[0] != "k,agent,x,v":
        fail(name, f"header {lines[:1]}")
        return
    expected = [k for k in range(0, last_written + 1, every)]
    if last_written == steps and (not expected or expected[-1] != steps):
        expected.append(steps)
    ks = [int(line.split(",")[0]) for line in lines[1:]]
    agents = [int(line.split(",")[1]) for line in lines[1:]]
    if ks != [k for k in expected for _ in range(5)] or agents != list(range(1, 6)) * len(expected):
        fail(name, f"rows are not the steps 0..{last_written} every {every}, agents 1..5: "
             f"k from {ks[:1]} to {ks[-1:]}, {len(ks)} rows")


def check_incomplete_csv(name, text, every, steps, k, last_written):
    """An interrupted run's CSV, kept as PATH.incomplete or streamed to
    standard output alike: whole written steps up to last_written, then the
    comment line saying where the run stopped, as the last line."""
    comment = (f"# incomplete: stopped at k = {k} of {steps}; the rows hold the written "
               f"steps k = 0..{last_written}")
    if not text.endswith("\n"):
        fail(name, "the CSV does not end with a newline")
    body, _, tail = text.rstrip("\n").rpartition("\n")
    if tail != comment:
        fail(name, f"the CSV ends with {tail!r}, expected {comment!r}")
    check_csv_rows(name, body, every, steps, last_written)


# --- simulate: both engines, --csv FILE and --hdf5 FILE, each signal at
# seeded moments. The paper's example (5 agents); the step counts are far
# beyond what either engine runs in the delay.
SIMULATE = {
    "exact": ["--engine", "exact", "--steps", "10000000", "--every", "101"],
    "fast": ["--engine", "fast", "--steps", "4000000000", "--every", "9973"],
}
work = tempfile.mkdtemp(prefix="dpmsr-interrupts-")
for engine, options in SIMULATE.items():
    steps = int(options[3])
    every = int(options[5])
    for sig in SIGNALS:
        for trial in range(2):
            delay = rng.uniform(0.3, 1.5)
            name = f"simulate {engine} {SIGNALS[sig]} after {delay:.2f} s"
            folder = tempfile.mkdtemp(dir=work)
            csv = os.path.join(folder, "run.csv")
            h5 = os.path.join(folder, "run.h5")
            args = ["simulate", "--example", "paper-sync-dpmsr"] + options + ["--csv", csv]
            if trial == 1:
                args += ["--hdf5", h5]
            status, out, err = interrupted_run(args, sig, delay)
            kept = f"the CSV kept as {re.escape(csv)}.incomplete"
            if trial == 1:
                kept += f" and the HDF5 file kept as {re.escape(h5)}.incomplete"
            match = expect_interrupted(
                name, status, err, sig,
                rf"stopped at k = (\d+) of {steps}; {kept} \(written steps k = 0\.\.(\d+)\)")
            expected_files = {"run.csv.incomplete"} | ({"run.h5.incomplete"} if trial else set())
            if set(os.listdir(folder)) != expected_files:
                fail(name, f"the folder holds {sorted(os.listdir(folder))}, expected "
                     f"{sorted(expected_files)}")
            if not match or not os.path.exists(csv + ".incomplete"):
                continue
            k, last_written = int(match.group(1)), int(match.group(2))
            if not (0 <= k - last_written < every):
                fail(name, f"last written step {last_written} is not the last of k <= {k}")
            with open(csv + ".incomplete") as f:
                check_incomplete_csv(name, f.read(), every, steps, k, last_written)
            if trial == 1 and os.path.exists(h5 + ".incomplete"):
                with open(h5 + ".incomplete", "rb") as f:
                    if f.read(8) != HDF5_SIGNATURE:
                        fail(name, "the kept HDF5 file has no HDF5 signature")
            # A rerun without the signal (fewer steps) is complete and
            # removes the incomplete files of the earlier run.
            rerun = [a if a != options[3] else "30" for a in args]
            status, out, err = run(rerun)
            if status != 0 or "outcome:" not in err:
                fail(name + " (rerun)", f"exit status {status}; stderr: {err!r}")
            expected_files = {"run.csv"} | ({"run.h5"} if trial else set())
            if set(os.listdir(folder)) != expected_files:
                fail(name + " (rerun)", f"the folder holds {sorted(os.listdir(folder))}")
            with open(csv) as f:
                check_csv_rows(name + " (rerun)", f.read(), every, 30, 30)

# --- simulate --csv -: the rows on standard output (a pipe) end with the
# same comment line as the file form's.
for sig in SIGNALS:
    delay = rng.uniform(0.3, 1.0)
    name = f"simulate --csv - {SIGNALS[sig]} after {delay:.2f} s"
    status, out, err = interrupted_run(
        ["simulate", "--example", "paper-sync-dpmsr", "--engine", "fast", "--steps", "4000000000",
         "--every", "9973", "--csv", "-"], sig, delay)
    match = expect_interrupted(
        name, status, err, sig,
        r"stopped at k = (\d+) of 4000000000; the CSV on standard output is incomplete "
        r"\(written steps k = 0\.\.(\d+)\)")
    if match:
        check_incomplete_csv(name, out, 9973, 4000000000, int(match.group(1)),
                             int(match.group(2)))

# --- verify: whole graphs' lines, the line to resume from, complete
# counterexample files; the rest of the input then completes the run.
with open(GRAPHS) as f:
    graph_lines = [i + 1 for i, line in enumerate(f) if line.strip()]
for sig in SIGNALS:
    delay = rng.uniform(0.5, 2.0)
    name = f"verify {SIGNALS[sig]} after {delay:.2f} s"
    folder = tempfile.mkdtemp(dir=work)
    status, out, err = interrupted_run(
        ["verify", GRAPHS, "--theorem", "sync", "--f", "1", "--steps", "3", "--json",
         "--counterexamples", folder], sig, delay)
    match = expect_interrupted(
        name, status, err, sig,
        rf"stopped after (\d+) of {len(graph_lines)} graphs \(each graph's line written whole, "
        r"no summary\); resume from input line (\d+)")
    done_lines = []
    for line in out.splitlines():
        try:
            j = json.loads(line)
        except json.JSONDecodeError:
            fail(name, f"a line that is not a whole graph's: {line!r}")
            continue
        if "summary" in j:
            fail(name, "a summary line was written")
        else:
            done_lines.append(j["line"])
        if j.get("counterexample"):
            with open(j["counterexample"]) as c:
                if "edges" not in json.load(c):
                    fail(name, f"{j['counterexample']} is not a whole scenario")
    if any(".tmp-" in f for f in os.listdir(folder)):
        fail(name, f"temporaries left: {os.listdir(folder)}")
    if not match:
        continue
    done, resume = int(match.group(1)), int(match.group(2))
    if done_lines != graph_lines[:done]:
        fail(name, f"{len(done_lines)} lines written for {done} graphs done")
    if done >= len(graph_lines) or resume != graph_lines[done]:
        fail(name, f"resume line {resume}, expected the next graph's")
        continue
    # The rest of the input, from the line named: with the lines written,
    # every graph once.
    rest = os.path.join(folder, "rest.d6")
    with open(GRAPHS) as f, open(rest, "w") as r:
        r.writelines(f.readlines()[resume - 1:resume + 19])
    status, out, err = run(["verify", rest, "--theorem", "sync", "--f", "1", "--steps", "3",
                            "--json", "--counterexamples", folder])
    last = out.splitlines()[-1] if out else ""
    if status != 0 or '"summary"' not in last or json.loads(last)["summary"]["graphs"] != 20:
        fail(name + " (rest)", f"exit status {status}; last line {last!r}; stderr {err!r}")

# --- attack: stops at a step boundary of the attack, or between the
# candidate sets it rates, writing neither a report nor the --out file; a
# rerun without the signal writes both.
fig1 = os.path.join(work, "fig1.txt")
kin = os.path.join(work, "kin60.txt")
for path, construction in [(fig1, ["fig1"]),
                           (kin, ["kin", "--agents", "60", "--k", "6", "--seed", "1"])]:
    with open(path, "w") as f:
        subprocess.run([DPMSR, "graph", "--construction"] + construction, stdout=f, check=True)
ATTACKS = {
    # The run loop: 10^6 exact steps, far beyond the delay.
    "run": ([fig1, "--f", "1", "--strategy", "two-faced", "--malicious", "1", "--steps",
             "1000000"], r"stopped at k = (\d+) of 1000000 of the attack; no report, "
             r'"{out}" not written'),
    # The rating of the C(60, 2) = 1770 candidate sets, 20 steps each.
    "rating": ([kin, "--f", "2", "--strategy", "constant", "--steps", "30"],
               r"stopped while rating the candidate malicious sets \((\d+) of 1770 rated\), "
               r"before the attack; no report"),
}
for phase, (options, pattern) in ATTACKS.items():
    for sig in SIGNALS:
        delay = rng.uniform(0.3, 1.5)
        name = f"attack ({phase}) {SIGNALS[sig]} after {delay:.2f} s"
        folder = tempfile.mkdtemp(dir=work)
        out_path = os.path.join(folder, "frozen.json")
        args = ["attack", "--format", "edgelist"] + options + ["--out", out_path]
        status, out, err = interrupted_run(args, sig, delay)
        match = expect_interrupted(name, status, err, sig,
                                   pattern.replace("{out}", re.escape(out_path)))
        if out:
            fail(name, f"standard output is not empty: {out[:200]!r}")
        if os.listdir(folder):
            fail(name, f"the folder holds {sorted(os.listdir(folder))}, expected nothing")
        if match and phase == "run" and not int(match.group(1)) < 1000000:
            fail(name, f"stopped at k = {match.group(1)}, not before the end")
    # A rerun without the signal (few steps; the sets given) is complete.
    folder = tempfile.mkdtemp(dir=work)
    out_path = os.path.join(folder, "frozen.json")
    rerun = [a if a not in ("1000000", "30") else "20" for a in options]
    if phase == "rating":
        rerun += ["--malicious", "1,2"]
    status, out, err = run(["attack", "--format", "edgelist"] + rerun + ["--out", out_path])
    if status != 0 or "frozen scenario written" not in out:
        fail(f"attack ({phase}) rerun", f"exit status {status}; stdout {out!r}; stderr {err!r}")
    elif os.listdir(folder) != ["frozen.json"]:
        fail(f"attack ({phase}) rerun", f"the folder holds {sorted(os.listdir(folder))}")

# --- simulate with an adaptive malicious agent: the attack's run on the
# exact engine comes before any output and stops at a step boundary too.
adaptive = os.path.join(work, "adaptive.json")
with open(adaptive, "w") as f:
    json.dump({"agents": 5, "edges": [[i, j] for i in range(1, 6) for j in range(1, 6) if i != j],
               "T": "0.3", "alpha": "3.67",
               "f": 1, "x0": [0, 2, 4, 6, 8], "v0": [0, 0, 0, 0, 0], "steps": 1000000,
               "malicious": {"1": {"strategy": "random", "lo": 0, "hi": 10, "seed": 3}}}, f)
for sig in SIGNALS:
    delay = rng.uniform(0.3, 1.5)
    name = f"simulate (adaptive attack) {SIGNALS[sig]} after {delay:.2f} s"
    folder = tempfile.mkdtemp(dir=work)
    status, out, err = interrupted_run(
        ["simulate", adaptive, "--csv", os.path.join(folder, "run.csv")], sig, delay)
    expect_interrupted(name, status, err, sig,
                       r"stopped at k = \d+ of 1000000 of the malicious strategies' run on the "
                       r"exact engine, before any trajectory was written")
    if os.listdir(folder):
        fail(name, f"the folder holds {sorted(os.listdir(folder))}, expected nothing")

# --- reproduce: stops between claims and writes no report.
for sig in SIGNALS:
    delay = rng.uniform(0.5, 2.0)
    name = f"reproduce {SIGNALS[sig]} after {delay:.2f} s"
    folder = os.path.join(tempfile.mkdtemp(dir=work), "reproduction")
    # The claim being checked when the signal comes runs to its end.
    status, out, err = interrupted_run(["reproduce", "--out", folder, "--budget", "quick"], sig,
                                       delay, stop_within=120)
    expect_interrupted(
        name, status, err, sig,
        rf"stopped before claim (\d+) of (\d+) \((.+)\): (\d+) claims checked, no report written "
        rf"to {re.escape(folder)}")
    for report in ("report.md", "report.json"):
        if os.path.exists(os.path.join(folder, report)):
            fail(name, f"{report} was written")
# A rerun without the signal writes the report.
folder = os.path.join(tempfile.mkdtemp(dir=work), "reproduction")
status, out, err = run(["reproduce", "--out", folder, "--claim", "eqn:  SafetyInterval"])
if status != 0 or not os.path.exists(os.path.join(folder, "report.md")):
    fail("reproduce (rerun)", f"exit status {status}; stderr {err!r}")

shutil.rmtree(work)
if failures:
    print(f"{len(failures)} check(s) failed (seed {SEED})")
    sys.exit(1)
print("all interrupt checks passed")
