#!/usr/bin/env python3
"""Usage: mpi_test.py DPMSR_BINARY MPIRUN DIGRAPHS5 [SEED]

dpmsr verify and stream robustness on MPI ranks (docs/scale-out.md),
against the same commands in one process:
  * mpirun -np 2 and -np 3 (oversubscribed) on shards of the 5-agent
    digraphs (DIGRAPHS5, digraph6), both theorems, and on nauty's connected
    6-agent graphs for robustness --profile (text, and --json --certificate):
    the output byte-identical (--omit-times), the counterexample files the
    same files with the same bytes;
  * a run with --resume FILE whose rank 1 is sent SIGKILL after some
    graphs: FILE holds only whole lines, each a line of the uncut output;
    the error names the command to rerun; the rerun with --resume makes
    FILE identical to the uncut output;
  * outputs cut at seeded random bytes (the seed is printed; give it to
    replay), then continued by --resume on 2 ranks: identical to uncut;
  * bad input (a malformed line of the stream, a bad option): every rank
    exits 2 and standard error holds exactly one "error:" line.
Every failed check is reported; exits 1 if any failed. Skipped (exit 77)
without nauty-geng, except in CI.
"""

import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

DPMSR, MPIRUN, DIGRAPHS5 = sys.argv[1:4]
SEED = int(sys.argv[4]) if len(sys.argv) > 4 else random.SystemRandom().randrange(10**6)
print(f"seed {SEED}")
rng = random.Random(SEED)
# mpirun refuses root unless told (OpenMPI's documented variables).
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
for name in list(ENV):
    if name.startswith(("OMPI_COMM_WORLD", "PMIX_", "PMI_")):
        del ENV[name]  # this script is no MPI process itself

failures = []


def fail(name, message):
    failures.append(f"{name}: {message}")
    print(f"FAIL: {name}: {message}")


def mpi(np, args):
    return [MPIRUN, "--oversubscribe", "-np", str(np), DPMSR] + args


def run(command, name, cwd, expect=0):
    """Runs `command` in `cwd`; its (stdout, stderr)."""
    r = subprocess.run(command, cwd=cwd, env=ENV, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, timeout=300)
    if r.returncode != expect:
        fail(name, f"exit status {r.returncode}, expected {expect}: {r.stderr.decode()[-800:]}")
    return r.stdout, r.stderr.decode(errors="replace")


def folder_files(path):
    return {f: open(os.path.join(path, f), "rb").read() for f in sorted(os.listdir(path))}


if shutil.which("nauty-geng") is None:
    # Skipped (ctest's skip code) with the package named, except in CI,
    # which must run every test.
    if os.environ.get("CI", "") not in ("", "false"):
        print("FAIL: nauty-geng is not on PATH (Debian package nauty); CI must run every test")
        sys.exit(1)
    print("SKIP: needs nauty-geng (Debian package nauty: apt-get install nauty)")
    sys.exit(77)

work = tempfile.mkdtemp(prefix="dpmsr-mpi-test-")
nauty = subprocess.run(["nauty-geng", "-q", "-c", "6"], stdout=subprocess.PIPE, check=True)
graphs6 = os.path.join(work, "connected6.g6")
with open(graphs6, "wb") as f:
    f.write(nauty.stdout)

VERIFY = ["verify", DIGRAPHS5, "--format", "digraph6", "--f", "1", "--json", "--omit-times"]
SYNC = VERIFY + ["--theorem", "sync", "--shard", "0/128"]
# The shard with two gap findings (lines 5121 and 9217): counterexample files.
ASYNC = VERIFY + ["--theorem", "async", "--shard", "0/1024"]
PROFILE = ["robustness", graphs6, "--format", "graph6", "--profile", "--omit-times"]
PROFILE_JSON = PROFILE + ["--json", "--certificate"]
PROFILE_CERTIFICATE = PROFILE + ["--certificate"]

# --- identical to one process
uncut = {}
for name, args, ranks in [("sync", SYNC, (2, 3)), ("async", ASYNC, (3,)),
                          ("profile", PROFILE, (2, 3)), ("profile-json", PROFILE_JSON, (3,)),
                          ("profile-certificate", PROFILE_CERTIFICATE, (2,))]:
    one = os.path.join(work, f"{name}-1")
    os.mkdir(one)
    expected, _ = run([DPMSR] + args + ["--counterexamples", "."] * (args[0] == "verify"),
                      f"{name} one process", one)
    uncut[name] = expected
    if name == "async" and len(folder_files(one)) != 2:
        fail(name, f"expected 2 counterexample files, got {sorted(folder_files(one))}")
    for np in ranks:
        here = os.path.join(work, f"{name}-{np}")
        os.mkdir(here)
        got, _ = run(mpi(np, args + ["--counterexamples", "."] * (args[0] == "verify")),
                     f"{name} -np {np}", here)
        if got != expected:
            fail(f"{name} -np {np}", f"output differs from one process's "
                 f"({len(got)} bytes, expected {len(expected)})")
        if folder_files(here) != folder_files(one):
            fail(f"{name} -np {np}", f"counterexamples {sorted(folder_files(here))}, "
                 f"expected {sorted(folder_files(one))}")

# --- a rank killed, then --resume
out = os.path.join(work, "killed.jsonl")
p = subprocess.Popen(mpi(2, SYNC + ["--resume", out]), cwd=work, env=ENV,
                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
killed = None
deadline = time.monotonic() + 120
while killed is None and time.monotonic() < deadline and p.poll() is None:
    time.sleep(0.02)
    if os.path.exists(out) and open(out, "rb").read().count(b"\n") >= 10:
        for child in subprocess.run(["pgrep", "-P", str(p.pid)], stdout=subprocess.PIPE,
                                    text=True).stdout.split():
            try:
                environ = open(f"/proc/{child}/environ", "rb").read().split(b"\0")
            except OSError:
                continue
            if b"OMPI_COMM_WORLD_RANK=1" in environ:
                os.kill(int(child), signal.SIGKILL)
                killed = child
_, err = p.communicate(timeout=120)
err = err.decode(errors="replace")
if killed is None:
    fail("kill", "rank 1 was not found running after 10 graphs")
elif p.returncode == 0:
    fail("kill", "mpirun exited 0 after a rank was killed")
cut = open(out, "rb").read() if os.path.exists(out) else b""
lines = uncut["sync"].split(b"\n")
if cut and not cut.endswith(b"\n"):
    fail("kill", f"the cut output ends with a partial line: {cut[-80:]!r}")
for k, line in enumerate(cut.split(b"\n")[:-1]):
    if line != lines[k]:
        fail("kill", f"line {k + 1} of the cut output is not the uncut run's: {line[:80]!r}")
        break
if cut == uncut["sync"]:
    fail("kill", "the run was not cut (finished before the kill)")
if killed is not None and f"rerun the same command to continue {out}" not in err:
    fail("kill", f"the error does not name the rerun: {err[-600:]}")
run(mpi(3, SYNC + ["--resume", out]), "resume after the kill", work)
if not os.path.exists(out) or open(out, "rb").read() != uncut["sync"]:
    fail("resume after the kill", "the resumed output differs from the uncut run's")

# --- outputs cut at random bytes, continued
for name, args in [("sync", SYNC), ("profile", PROFILE), ("profile-json", PROFILE_JSON),
                   ("profile-certificate", PROFILE_CERTIFICATE)]:
    whole = uncut[name]
    for at in [0, len(whole)] + [rng.randrange(max(1, len(whole))) for _ in range(2)]:
        resumed = os.path.join(work, f"resumed-{name}-{at}")
        with open(resumed, "wb") as f:
            f.write(whole[:at])
        run(mpi(2, args + ["--resume", resumed]), f"{name} cut at byte {at}", work)
        if open(resumed, "rb").read() != whole:
            fail(f"{name} cut at byte {at}", "the resumed output differs from the uncut run's")

# --- bad input: exit 2 on every rank, one error line
bad = os.path.join(work, "bad.d6")
with open(DIGRAPHS5) as f:
    good = [line for line in f][:6]
with open(bad, "w") as f:
    f.write("".join(good[:3]) + "&Dzz!!\n" + "".join(good[3:]))
# Each rank's exit status, through a shell around each.
WRAP = ["sh", "-c", '"$0" "$@"; echo "rank exit $?"']
for name, args in [("malformed line", ["verify", bad, "--format", "digraph6", "--theorem", "sync",
                                       "--f", "1"]),
                   ("bad option", ["verify", bad, "--theorem", "synchronous", "--f", "1"]),
                   ("unknown option", ["robustness", graphs6, "--profil"]),
                   ("malformed robustness line", ["robustness", bad, "--format", "digraph6"])]:
    r = subprocess.run([MPIRUN, "--oversubscribe", "-np", "3"] + WRAP + [DPMSR] + args, cwd=work,
                       env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       stdin=subprocess.DEVNULL, timeout=120)
    statuses = sorted(r.stdout.decode().split())
    if statuses != ["2"] * 3 + ["exit"] * 3 + ["rank"] * 3:
        fail(name, f"rank exit statuses {r.stdout.decode()!r}, expected 2 on each of 3")
    errors = [line for line in r.stderr.decode().splitlines() if line.startswith("error:")]
    if len(errors) != 1:
        fail(name, f"{len(errors)} error lines, expected 1: {errors}")

shutil.rmtree(work)
if failures:
    print(f"{len(failures)} failures (seed {SEED})")
    sys.exit(1)
print("mpi_test: all checks passed")
