#!/usr/bin/env python3
"""Checks the links and headings of Markdown files as GitHub renders them.

Usage: check_links.py ROOT PATH...

PATHs are Markdown files or folders (every *.md below them), relative to
ROOT or absolute. For every file: every ATX heading renders (a space after the hashes, at
most three spaces of indentation), every `](#anchor)` names the GitHub
anchor of one of its headings, every relative link or image names an
existing file or folder (and, for `FILE.md#anchor`, a heading of that
file), and no relative link leaves ROOT. Fenced code blocks and inline
code are skipped. Prints `FILE:LINE: what is wrong` for each problem and
exits 1 if there is one, else 0.
"""

import os
import re
import sys
import urllib.parse

FENCE = re.compile(r"^ {0,3}(```|~~~)")
ATX = re.compile(r"^ {0,3}(#{1,6})(?:[ \t]+(.*?))?[ \t]*#*[ \t]*$")
LOOKS_LIKE_HEADING = re.compile(r"^ {0,3}#{1,6}[^#\s]")
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]*)>?(?:\s+\"[^\"]*\")?\s*\)")
INLINE_CODE = re.compile(r"(`+)(.+?)\1")


def github_anchor(text):
    """The anchor GitHub gives a heading whose Markdown text is `text`."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)  # links: their text
    text = text.replace("`", "")
    text = re.sub(r"(\*\*|__|\*|(?<!\w)_|_(?!\w))", "", text)  # emphasis
    text = re.sub(r"<[^>]+>", "", text)  # inline HTML
    text = text.strip().lower()
    text = "".join(c for c in text if c.isalnum() or c in " -_")
    return text.replace(" ", "-")


def scan(path):
    """The file's anchors and its links as (line number, target)."""
    anchors, links, problems = set(), [], []
    seen = {}
    fence = None
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            m = FENCE.match(line)
            if m:
                if fence is None:
                    fence = m.group(1)
                elif m.group(1) == fence:
                    fence = None
                continue
            if fence is not None:
                continue
            heading = ATX.match(line)
            if heading:
                base = github_anchor(heading.group(2) or "")
                count = seen.get(base, 0)
                seen[base] = count + 1
                anchors.add(base if count == 0 else f"{base}-{count}")
            elif LOOKS_LIKE_HEADING.match(line):
                problems.append((number, "heading without a space after the hashes: " + line))
            for target in LINK.findall(INLINE_CODE.sub("", line)):
                links.append((number, target))
    return anchors, links, problems


def main(argv):
    if len(argv) < 3:
        print("usage: check_links.py ROOT PATH...", file=sys.stderr)
        return 2
    root = os.path.realpath(argv[1])
    files = []
    for given in argv[2:]:
        path = os.path.realpath(os.path.join(root, given))
        if os.path.isdir(path):
            files += sorted(os.path.join(folder, name) for folder, _, names in os.walk(path)
                            for name in names if name.endswith(".md"))
        elif os.path.isfile(path):
            files.append(path)
        else:
            print(f"error: {given}: no such file or folder", file=sys.stderr)
            return 2
    cache = {}

    def anchors_of(path):
        if path not in cache:
            cache[path] = scan(path)
        return cache[path][0]

    failures = []
    for path in files:
        shown = os.path.relpath(path, root)
        _, links, problems = cache.setdefault(path, scan(path))
        failures += [f"{shown}:{n}: {what}" for n, what in problems]
        for number, target in links:
            if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I):
                continue  # https:, mailto:, ...
            file_part, _, anchor = target.partition("#")
            anchor = urllib.parse.unquote(anchor)
            if file_part:
                linked = os.path.realpath(
                    os.path.join(os.path.dirname(path), urllib.parse.unquote(file_part)))
                if not (linked == root or linked.startswith(root + os.sep)):
                    failures.append(f"{shown}:{number}: {target}: leaves the repository")
                    continue
                if not os.path.exists(linked):
                    failures.append(f"{shown}:{number}: {target}: no such file")
                    continue
            else:
                linked = path
            if anchor and linked.endswith(".md") and anchor not in anchors_of(linked):
                failures.append(f"{shown}:{number}: {target}: no heading with anchor #{anchor}")
    for failure in failures:
        print(failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
