#!/usr/bin/env python3
"""Checks the project's layering against the build graph.

Usage: check_layering.py BUILD_DIR/layering.json

The manifest (written by dpmsr_write_layering_manifest, cmake/DpmsrLibrary.cmake)
lists every project library with its layer and folder, and every project
executable, each with its sources and direct links. Exits 1, printing every
violation, when
  * a library links a project library of the same or a higher layer
    (layers, lowest first: model, distribution, engines, analyses, studies, claims, testing,
    cli), or one of
    the testing layer (test support is for test, property and bench
    executables only);
  * an executable outside cli/ links a library of the cli layer;
  * a source or header includes "FOLDER/..." where FOLDER is a top-level
    folder of the project that no library in the target's link closure
    (itself, what it links, and what those export publicly) exports.
Exits 0 and prints a one-line summary otherwise.
"""

import json
import os
import re
import sys

# The executables that may link the CLI library: the dpmsr binary, and the
# fuzz target of its argument layer (tests/fuzz/targets/cli_fuzz.cc), which runs
# the commands in-process.
CLI_EXECUTABLES = {"dpmsr", "fuzz_cli", "fuzz_cli_replay"}
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"/]+)/[^"]*"', re.MULTILINE)
LINK_ONLY = re.compile(r"^\$<LINK_ONLY:(.*)>$")


def project_links(items, libraries):
    """The project libraries among link items (LINK_ONLY items excluded)."""
    return [item for item in items if item in libraries]


def closure(target, targets, libraries):
    """Libraries whose headers `target` may include: itself, its direct links,
    and transitively what each of those exports publicly."""
    seen = {target} if target in libraries else set()
    todo = project_links(targets[target]["links"] or targets[target]["public"], libraries)
    while todo:
        lib = todo.pop()
        if lib in seen:
            continue
        seen.add(lib)
        todo.extend(project_links(targets[lib]["public"], libraries))
    return seen


def files_of(name, entry):
    """The files whose includes count for a target: its listed sources, and
    for a library every header of its folder (subfolders hold other targets)."""
    paths = [s if os.path.isabs(s) else os.path.join(entry["dir"], s) for s in entry["sources"]]
    if entry["layer"]:
        paths += [os.path.join(entry["dir"], f) for f in os.listdir(entry["dir"]) if f.endswith(".h")]
    return sorted({p for p in paths if os.path.isfile(p) and p.endswith((".h", ".cc"))})


def main():
    with open(sys.argv[1]) as f:
        manifest = json.load(f)
    source_dir = manifest["source_dir"]
    layers = manifest["layers"]
    targets = manifest["targets"]
    libraries = {name for name, t in targets.items() if t["layer"]}
    exported = {targets[lib]["folder"]: lib for lib in libraries}
    top_folders = {d for d in os.listdir(source_dir) if os.path.isdir(os.path.join(source_dir, d))}
    rank = {layer: i for i, layer in enumerate(layers)}
    problems = []

    for name, entry in sorted(targets.items()):
        direct = project_links(entry["links"] or entry["public"], libraries)
        for dep in direct:
            dep_layer = targets[dep]["layer"]
            if entry["layer"]:
                if rank[dep_layer] >= rank[entry["layer"]]:
                    problems.append(f"{name} (layer {entry['layer']}) links {dep} "
                                    f"(layer {dep_layer}): a library links only lower layers")
                elif dep_layer == "testing":
                    problems.append(f"{name} links the test support {dep}")
            elif dep_layer == "cli" and name not in CLI_EXECUTABLES:
                problems.append(f"executable {name} links {dep}: only the dpmsr "
                                "binary and the argument fuzz target link the CLI")
        allowed = closure(name, targets, libraries)
        for path in files_of(name, entry):
            with open(path, errors="replace") as f:
                text = f.read()
            for folder in INCLUDE.findall(text):
                if folder not in top_folders and folder not in exported:
                    continue  # a system or third-party header
                lib = exported.get(folder)
                if lib is None or lib not in allowed:
                    what = f"{lib}, which it does not link" if lib else "a folder no library exports"
                    rel = os.path.relpath(path, source_dir)
                    problems.append(f"{rel} (target {name}) includes a header of {folder}/: {what}")

    for p in sorted(set(problems)):
        print("layering:", p)
    if problems:
        return 1
    print(f"layering: {len(libraries)} libraries and {len(targets) - len(libraries)} "
          "executables follow the layers " + " < ".join(layers))
    return 0


if __name__ == "__main__":
    sys.exit(main())
