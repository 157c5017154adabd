#!/usr/bin/python3
"""Fails when a tracked file outside tests/ (but for docs/reproduction.md) mentions a
file outside the repository: ../shared, MODEL.md, ARCHITECTURE.md or STYLE.md. Users and
maintainers read the repository only; the model is docs/model.md.

    no_outside_references.py SOURCE_DIR
"""

import os
import re
import subprocess
import sys

FORBIDDEN = re.compile(r"\.\./shared|MODEL\.md|ARCHITECTURE\.md|STYLE\.md")
EXEMPT = {"docs/reproduction.md"}


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], capture_output=True, check=True)
        return [p for p in out.stdout.decode().split("\0") if p]
    except (OSError, subprocess.CalledProcessError):
        # Not a git checkout (a source tarball): every file but the build trees.
        files = []
        for base, dirs, names in os.walk(root):
            dirs[:] = [d for d in dirs if d not in (".git", "build", "out") and not d.startswith("build-")]
            files += [os.path.relpath(os.path.join(base, n), root) for n in names]
        return files


def main():
    root = sys.argv[1]
    offenders = []
    for path in tracked_files(root):
        if path.startswith("tests/") or path in EXEMPT:
            continue
        try:
            with open(os.path.join(root, path), encoding="utf-8") as f:
                lines = f.read().split("\n")
        except (UnicodeDecodeError, FileNotFoundError, IsADirectoryError):
            continue  # binary files (figures) and files deleted in the work tree
        for number, line in enumerate(lines, 1):
            if FORBIDDEN.search(line):
                offenders.append("%s:%d: %s" % (path, number, line.strip()))
    for offender in offenders:
        print(offender)
    if offenders:
        print("%d line(s) refer to files outside the repository; point to docs/ instead"
              % len(offenders))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
