#!/usr/bin/env python3
"""Usage: faults_test.py DPMSR_BINARY EXAMPLES_DIR

Fault injection for every output of dpmsr: each command's standard output
and output files are sent where writes fail, and each run must exit 1 with
"error: PATH: REASON" (or "error: standard output: REASON"), print no
success message and leave no target or temporary file behind.

Two faults: /dev/full, where every write fails with ENOSPC ("No space left
on device"), and a file-size limit of 0 bytes (RLIMIT_FSIZE, SIGXFSZ
ignored), where every write to a regular file fails with EFBIG ("File too
large") while creating one still works, so that the temporary-then-rename
of the small output files is seen to leave nothing. `--hdf5` to a pipe,
which HDF5 cannot write, is refused before it is opened. Every failed
check is reported; the script exits 1 if any failed.
"""

import errno
import glob
import json
import os
import resource
import shutil
import signal
import stat
import subprocess
import sys
import tempfile

DPMSR = sys.argv[1]
EXAMPLES = sys.argv[2]
ENOSPC = os.strerror(28)  # "No space left on device"
EFBIG = os.strerror(27)  # "File too large"
# Words of the commands' success messages ("frozen scenario written to ...",
# simulate's and attack's "outcome: ...").
SUCCESS_WORDS = ("written", "outcome")

failures = []


def fail(name, message):
    failures.append(f"{name}: {message}")
    print(f"FAIL: {name}: {message}")


def limit_file_size():
    # A write to a regular file beyond 0 bytes fails with EFBIG instead of
    # killing the process.
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    resource.setrlimit(resource.RLIMIT_FSIZE, (0, 0))


def close_stdout():
    os.close(1)


def run(args, stdout_to_full=False, size_limit=False, cwd=None, stdout_closed=False):
    """Runs dpmsr ARGS; returns (status, stdout, stderr). With `stdout_closed`
    the child starts with file descriptor 1 closed (as `>&-` does)."""
    out = open("/dev/full", "w") if stdout_to_full else subprocess.PIPE
    preexec = limit_file_size if size_limit else (close_stdout if stdout_closed else None)
    try:
        r = subprocess.run([DPMSR] + args, stdout=out, stderr=subprocess.PIPE,
                           stdin=subprocess.DEVNULL, timeout=60, cwd=cwd,
                           restore_signals=not size_limit, preexec_fn=preexec)
    finally:
        if stdout_to_full:
            out.close()
    return r.returncode, (r.stdout or b"").decode(errors="replace"), r.stderr.decode(
        errors="replace")


def expect_failed_write(name, result, error_line):
    """The run exited 1, its stderr has `error_line`, and no success message."""
    status, out, err = result
    if status != 1:
        fail(name, f"exit status {status}, expected 1; stderr: {err!r}")
    if error_line not in err.splitlines():
        fail(name, f"stderr lacks the line {error_line!r}; stderr: {err!r}")
    for word in SUCCESS_WORDS:
        if word in out or word in err:
            fail(name, f"a success message ({word!r}) was printed: {out!r} {err!r}")


def expect_no_device_temporaries(name):
    # A device is written in place: no PATH.tmp-* beside /dev/full.
    left = glob.glob("/dev/full.tmp-*")
    if left:
        fail(name, f"left temporaries {left}")


work = tempfile.mkdtemp(prefix="dpmsr-faults-")
# The Fig. 1 graph of the paper as an edge list (dpmsr graph --construction fig1).
fig1 = os.path.join(work, "fig1.txt")
with open(fig1, "w") as f:
    f.write("agents 5\n1 2\n1 4\n1 5\n2 1\n2 3\n2 4\n3 1\n3 2\n3 5\n4 3\n4 5\n5 2\n5 3\n")
# K4 in graph6 ("C~": n = 4, all six edge bits set).
k4 = os.path.join(work, "k4.g6")
with open(k4, "w") as f:
    f.write("C~\n")
# The complete digraph on 4 agents as an edge list: with --steps 2 the
# synchronous theorem's run cannot agree, so verify writes a counterexample.
k4_edges = os.path.join(work, "k4.txt")
with open(k4_edges, "w") as f:
    f.write("".join(f"{i} {j}\n" for i in range(1, 5) for j in range(1, 5) if i != j))
# One per-graph line of `dpmsr verify --json`.
lines = os.path.join(work, "lines.jsonl")
with open(lines, "w") as f:
    f.write(json.dumps({"graph": "C~", "line": 1, "agents": 4, "class": "3-robust",
                        "runs": 3, "holds": True, "seconds": 0.5}) + "\n")
not_robust = os.path.join(EXAMPLES, "paper-sync-not-robust.json")
necessity = ["attack", not_robust, "--f", "1", "--strategy", "necessity", "--steps", "5"]

# --- standard output to /dev/full, for each command's stdout kinds.
stdout_cases = {
    "graph": ["graph", "--construction", "complete", "--agents", "5"],
    "graph --to graph6": ["graph", "--construction", "complete", "--agents", "5", "--to",
                          "graph6"],
    "robustness": ["robustness", fig1, "--format", "edgelist"],
    "robustness --json": ["robustness", fig1, "--format", "edgelist", "--json"],
    "robustness --r": ["robustness", fig1, "--format", "edgelist", "--r", "2"],
    "verify": ["verify", k4, "--theorem", "sync", "--f", "1"],
    "verify --json": ["verify", k4, "--theorem", "sync", "--f", "1", "--json"],
    "verify --summarize": ["verify", "--summarize", lines],
    "verify --summarize --json": ["verify", "--summarize", lines, "--json"],
    "attack": necessity,
    "attack --json": necessity + ["--json"],
    "simulate --csv -": ["simulate", "--example", "paper-sync-dpmsr", "--steps", "3", "--csv",
                         "-"],
    "simulate --help": ["simulate", "--help"],
    "--version": ["--version"],
}
for name, args in stdout_cases.items():
    expect_failed_write(f"{name} > /dev/full", run(args, stdout_to_full=True),
                        f"error: standard output: {ENOSPC}")
    # A closed standard output: every write fails with EBADF.
    expect_failed_write(f"{name} >&-", run(args, stdout_closed=True),
                        f"error: standard output: {os.strerror(errno.EBADF)}")

# --- output files on /dev/full (a device: written in place).
file_cases = {
    "attack --out": necessity + ["--out", "/dev/full"],
    "robustness --export-opb": ["robustness", fig1, "--format", "edgelist", "--r", "2",
                                "--export-opb", "/dev/full"],
    "robustness --export-lp": ["robustness", fig1, "--format", "edgelist", "--export-lp",
                               "/dev/full"],
    "robustness --export-lp --r": ["robustness", fig1, "--format", "edgelist", "--r", "2",
                                   "--export-lp", "/dev/full"],
    "simulate --csv": ["simulate", "--example", "paper-sync-dpmsr", "--steps", "3", "--csv",
                       "/dev/full"],
}
for name, args in file_cases.items():
    expect_failed_write(f"{name} /dev/full", run(args), f"error: /dev/full: {ENOSPC}")
    expect_no_device_temporaries(f"{name} /dev/full")

# --- small output files under a 0-byte file-size limit: no target and no
# temporary is left, and an existing target keeps its content.
def small_file_cases(target):
    return {
        "attack --out": necessity + ["--out", target],
        "robustness --export-opb": ["robustness", fig1, "--format", "edgelist", "--r", "2",
                                    "--export-opb", target],
        "robustness --export-lp": ["robustness", fig1, "--format", "edgelist", "--export-lp",
                                   target],
    }


for name in small_file_cases(""):
    folder = tempfile.mkdtemp(dir=work)
    target = os.path.join(folder, "out.txt")
    args = small_file_cases(target)[name]
    expect_failed_write(f"{name} (size limit)", run(args, size_limit=True),
                        f"error: {target}: {EFBIG}")
    if os.listdir(folder):
        fail(f"{name} (size limit)", f"left {os.listdir(folder)} in the folder")
    # An existing target: its old content stays.
    with open(target, "w") as f:
        f.write("old\n")
    expect_failed_write(f"{name} (size limit, existing target)", run(args, size_limit=True),
                        f"error: {target}: {EFBIG}")
    with open(target) as f:
        if f.read() != "old\n":
            fail(f"{name} (size limit, existing target)", "the old content was lost")
    if os.listdir(folder) != ["out.txt"]:
        fail(f"{name} (size limit, existing target)", f"left {os.listdir(folder)}")
    # Without the limit the same run writes the file (keeping its mode 0640)
    # and prints no error.
    os.chmod(target, 0o640)
    status, out, err = run(args)
    if status != 0 or "error" in err:
        fail(f"{name} (no fault)", f"exit status {status}; stderr: {err!r}")
    with open(target) as f:
        if f.read() in ("", "old\n"):
            fail(f"{name} (no fault)", "the file was not written")
    if stat.S_IMODE(os.stat(target).st_mode) != 0o640:
        fail(f"{name} (no fault)", f"mode {oct(os.stat(target).st_mode)}, expected 0o640")
    if os.listdir(folder) != ["out.txt"]:
        fail(f"{name} (no fault)", f"left {os.listdir(folder)}")

# attack --out names the file only once it is written.
folder = tempfile.mkdtemp(dir=work)
target = os.path.join(folder, "frozen.json")
status, out, err = run(necessity + ["--out", target])
if status != 0 or f"frozen scenario written to {target}" not in out:
    fail("attack --out (no fault)", f"exit status {status}; stdout: {out!r}")
with open(target) as f:
    if "edges" not in json.load(f):
        fail("attack --out (no fault)", "the frozen scenario has no edges")

# verify's counterexample files: the violation's file cannot be written.
folder = tempfile.mkdtemp(dir=work)
expect_failed_write(
    "verify --counterexamples (size limit)",
    run(["verify", k4_edges, "--format", "edgelist", "--theorem", "sync", "--f", "1", "--steps",
         "2", "--counterexamples", folder], size_limit=True),
    f"error: {folder}/verify-1.json: {EFBIG}")
if os.listdir(folder):
    fail("verify --counterexamples (size limit)", f"left {os.listdir(folder)}")

# The CSV trajectory is streamed: a write beyond the limit fails the run,
# naming the file (which keeps what was written, here nothing).
folder = tempfile.mkdtemp(dir=work)
target = os.path.join(folder, "run.csv")
expect_failed_write(
    "simulate --csv FILE (size limit)",
    run(["simulate", "--example", "paper-sync-dpmsr", "--steps", "3", "--csv", target],
        size_limit=True),
    f"error: {target}: {EFBIG}")

# --- outputs onto one file, or onto the input, under different spellings
# (./NAME, ../FOLDER/NAME, symbolic and hard links): refused with exit 2
# naming both options before any file is touched.
folder = tempfile.mkdtemp(dir=work)
shutil.copy(os.path.join(EXAMPLES, "paper-sync-dpmsr.json"), os.path.join(folder, "s.json"))
shutil.copy(not_robust, os.path.join(folder, "n.json"))
with open(os.path.join(folder, "real.out"), "w") as f:
    f.write("old\n")
os.symlink("real.out", os.path.join(folder, "link.out"))
os.link(os.path.join(folder, "s.json"), os.path.join(folder, "hard.json"))
base = os.path.basename(folder)
simulate = ["simulate", "s.json", "--steps", "3"]
same_file_cases = {
    "--csv NAME --hdf5 ./NAME": (simulate + ["--csv", "same.out", "--hdf5", "./same.out"],
                                 'error: --hdf5: "./same.out" is also the --csv file "same.out"'),
    "--csv FILE --hdf5 LINK": (simulate + ["--csv", "real.out", "--hdf5", "link.out"],
                               'error: --hdf5: "link.out" is also the --csv file "real.out"'),
    "--csv the scenario": (simulate + ["--csv", "./s.json"],
                           'error: --csv: "./s.json" is also the scenario file "s.json"'),
    "--hdf5 the scenario": (simulate + ["--hdf5", f"../{base}/s.json"],
                            f'error: --hdf5: "../{base}/s.json" is also the scenario file '
                            '"s.json"'),
    "--csv a hard link of the scenario": (
        ["simulate", "hard.json", "--steps", "3", "--csv", "s.json"],
        'error: --csv: "s.json" is also the scenario file "hard.json"'),
    "attack --out the input": (
        ["attack", "n.json", "--f", "1", "--strategy", "necessity", "--steps", "5", "--out",
         "./n.json"], 'error: --out: "./n.json" is also the input file "n.json"'),
}
before = {name: open(os.path.join(folder, name), "rb").read() for name in os.listdir(folder)}
for name, (args, error_line) in same_file_cases.items():
    status, out, err = run(args, cwd=folder)
    if status != 2 or error_line not in err.splitlines():
        fail(f"same file: {name}", f"exit status {status}, stderr {err!r}; expected 2 and "
             f"{error_line!r}")
    after = {n: open(os.path.join(folder, n), "rb").read() for n in os.listdir(folder)}
    if after != before:
        fail(f"same file: {name}", f"files touched: {sorted(set(after) ^ set(before))} or changed")
        before = after

# --- --hdf5 to a target that cannot seek: HDF5 writes at offsets, so a
# pipe (a FIFO with no reader, which an open would wait for; /dev/stdout
# when standard output is a pipe) is refused before it is opened, exit 2,
# and nothing is created.
folder = tempfile.mkdtemp(dir=work)
fifo = os.path.join(folder, "run.h5")
os.mkfifo(fifo)
for target in (fifo, "/dev/stdout"):
    name = f"--hdf5 {'a FIFO' if target == fifo else '/dev/stdout to a pipe'}"
    status, out, err = run(["simulate", "--example", "paper-sync-dpmsr", "--steps", "3",
                            "--hdf5", target])
    if "built without HDF5" in err:
        print(f"skipped {name}: this dpmsr has no HDF5")
        continue
    expected = (f'error: --hdf5: "{target}" is a pipe: HDF5 writes a file at offsets, which it '
                "cannot take (give a file; --csv - streams)")
    if status != 2 or err.splitlines() != [expected]:
        fail(name, f"exit status {status}, stderr {err!r}; expected 2 and {expected!r}")
    if out:
        fail(name, f"standard output {out[:200]!r}")
    if os.listdir(folder) != ["run.h5"] or not stat.S_ISFIFO(os.stat(fifo).st_mode):
        fail(name, f"the folder holds {sorted(os.listdir(folder))}")

# --- a full small filesystem (a 64 KB tmpfs, mounted when running as
# root): every simulate output kind fails naming its path, and leaves no
# target and no temporary.
if os.geteuid() != 0:
    print("skipped the full-filesystem checks: not running as root (mount needs it)")
else:
    mount = tempfile.mkdtemp(dir=work)
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", mount], check=True)
    try:
        for engine in ("exact", "fast"):
            for option, name in (("--csv", "run.csv"), ("--hdf5", "run.h5")):
                target = os.path.join(mount, name)
                label = f"simulate --engine {engine} {option} (full filesystem)"
                expect_failed_write(
                    label,
                    run(["simulate", "--example", "paper-sync-dpmsr", "--engine", engine,
                         "--steps", "3000", "--decimal", "17", option, target]),
                    f"error: {target}: {ENOSPC}")
                if os.listdir(mount):
                    fail(label, f"left {os.listdir(mount)}")
    finally:
        subprocess.run(["umount", mount], check=True)

shutil.rmtree(work)
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all fault-injection checks passed")
