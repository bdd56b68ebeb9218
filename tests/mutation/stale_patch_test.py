#!/usr/bin/env python3
"""The harness refuses a mutant whose patch no longer applies.

Copies run_mutants.py, mutants.json, the patches and the files they change
into a temporary tree; there every patch applies (--check exits 0). Then,
one at a time: a refactored line of reference/trimming.h that only the patch
of trim_strict removes, the old lines of that patch's hunk occurring twice,
and the file removed must each make --check, --ci and --mutant trim_strict
exit 2 before any build, with `mutant 'trim_strict'` and reference/trimming.h
in the error; an extra patch that no mutant names must too.
"""

import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
FILE = "reference/trimming.h"
LINE = "    if (!(relative[q] < zero)) upper.push_back(q);  // r >= 0\n"
REFACTORED = "    if (relative[q] >= zero) upper.push_back(q);\n"


def old_lines(mutant):
    """The old lines (context and removed) of the mutant's first hunk."""
    with open(os.path.join(HERE, "patches", mutant + ".diff"), encoding="utf-8") as f:
        lines = f.read().splitlines(keepends=True)
    hunk = []
    for line in lines[3:]:
        if line.startswith("@@"):
            break
        if not line.startswith("+"):
            hunk.append(line[1:])
    return "".join(hunk)


def make_tree(root):
    """A tree holding the harness, its data and every file a patch changes."""
    shutil.copytree(HERE, os.path.join(root, "tests", "mutation"),
                    ignore=shutil.ignore_patterns("__pycache__"))
    for name in os.listdir(os.path.join(HERE, "patches")):
        with open(os.path.join(HERE, "patches", name), encoding="utf-8") as f:
            file = f.readline()[len("--- a/"):].rstrip("\n")
        os.makedirs(os.path.join(root, os.path.dirname(file)), exist_ok=True)
        shutil.copyfile(os.path.join(SOURCE, file), os.path.join(root, file))


def harness(root, *args):
    build_root = os.path.join(root, "build", "mutants")
    result = subprocess.run([sys.executable, os.path.join(root, "tests", "mutation",
                                                          "run_mutants.py"),
                             "--no-baseline", "--build-root", build_root, *args],
                            capture_output=True, text=True)
    built = os.path.exists(build_root)
    return result.returncode, result.stdout + result.stderr, built


def expect(failures, what, root, args, status, words):
    code, output, built = harness(root, *args)
    missing = [w for w in words if w not in output]
    if code != status or missing or (status != 0 and built):
        failures.append(f"{what}, {' '.join(args)}: exit {code} (want {status}), "
                        f"missing {missing}, build root created: {built}\n{output}")


def main():
    hunk = old_lines("trim_strict")
    failures = []
    with tempfile.TemporaryDirectory(prefix="stale-patch-") as root:
        make_tree(root)
        expect(failures, "fresh copy", root, ["--check"], 0, ["applies"])
        path = os.path.join(root, FILE)
        with open(path, encoding="utf-8") as f:
            original = f.read()
        if original.count(LINE) != 1 or original.count(hunk) != 1:
            failures.append(f"{FILE} no longer holds the lines this test changes: {LINE!r} "
                            "and the hunk of trim_strict")
            original = ""
        cases = [
            ("refactored line", original.replace(LINE, REFACTORED), "matches nowhere"),
            ("hunk twice", original.replace(hunk, hunk + hunk), "matches at 2 places"),
            ("file removed", None, "No such file"),
        ]
        for what, text, reason in cases if original else []:
            if text is None:
                os.remove(path)
            else:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(text)
            for args in (["--check"], ["--ci"], ["--mutant", "trim_strict"]):
                expect(failures, what, root, args, 2,
                       ["mutant 'trim_strict'", FILE, "no longer applies", reason])
            with open(path, "w", encoding="utf-8") as f:
                f.write(original)
        orphan = os.path.join(root, "tests", "mutation", "patches", "dropped.diff")
        shutil.copyfile(os.path.join(HERE, "patches", "trim_strict.diff"), orphan)
        expect(failures, "orphan patch", root, ["--check"], 2,
               ["dropped.diff", "belong to no mutant"])
    for f in failures:
        print("FAIL:", f)
    print(f"stale_patch_test: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
