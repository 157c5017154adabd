#!/usr/bin/env python3
"""Writes docs/cli.md, the reference of the `microdex` command line, from the --help
texts of the binary itself, with an example or two per command.

    python3 tools/make_cli_docs.py MICRODEX_BINARY [docs/cli.md]   write the page
    python3 tools/make_cli_docs.py MICRODEX_BINARY docs/cli.md --check
                                  fail (status 1) when the page differs from a fresh one

`cmake --build build --target cli_docs` runs the first form; the ctest docs_cli_up_to_date
the second. The examples below run as written from the repository root after the build
(the ctest docs_examples runs them).
"""
import os
import subprocess
import sys

COMMANDS = ["plan", "maps", "experiment", "experiment merge", "contour", "report", "execute",
            "watch", "replay"]

# Examples per command: each line runs as written from the repository's root. Commands
# that need a running server or device are marked so by their --server flag (the
# examples test skips them).
EXAMPLES = {
    "plan": [
        "build/client/microdex plan --object builtin:polygon --out out",
        "build/client/microdex plan --config examples/non-sticky.json --rotate 90 --no-files",
        "build/client/microdex plan --config examples/custom-hand.json --json --no-files",
        "build/client/microdex plan --start random:7 --csv out/trajectory.csv --no-files",
        "build/client/microdex plan --server 127.0.0.1:50051 --object builtin:polygon",
    ],
    "maps": [
        "build/client/microdex maps --object builtin:polygon --out out",
        "build/client/microdex maps --object builtin:disk --step-um 2 --json --no-images",
    ],
    "experiment": [
        "build/client/microdex experiment --object builtin:polygon --rotations 90 --trials 5 --out out/study",
        "build/client/microdex experiment --trials 5 --rotations 45 --shard 0/2 --out out/shards",
    ],
    "experiment merge": [
        "build/client/microdex experiment --trials 5 --rotations 45 --shard 1/2 --out out/shards",
        "build/client/microdex experiment merge --out out/merged out/shards/experiment.shard-0-of-2.json out/shards/experiment.shard-1-of-2.json",
    ],
    "contour": [
        "build/client/microdex contour part.png --um-per-px 0.25 --out part.json",
    ],
    "report": [
        "build/client/microdex report --pose noisy --out out/report",
    ],
    "execute": [
        "build/client/microdex execute --server 127.0.0.1:50051 --mode closed",
    ],
    "watch": [
        "build/client/microdex watch --server 127.0.0.1:50051 --count 5",
    ],
}

HEADER = """# `microdex` command line

Generated from the `--help` texts by `tools/make_cli_docs.py` (run
`cmake --build build --target cli_docs` after changing a help text; the test
`docs_cli_up_to_date` fails while this page is stale). Every command also takes
`--help`. Exit statuses: [exit-codes.md](exit-codes.md); file formats:
[formats.md](formats.md); the model behind the numbers: [model.md](model.md).

Examples run from the repository root after `bash scripts/build.sh`; commands with
`--server` need a running `microdex-server` (and, for `execute` and `watch`, a
`microdex-device`; see the README).
"""


def help_text(binary, command):
    args = [binary] + (command.split() if command else []) + ["--help"]
    done = subprocess.run(args, capture_output=True, text=True, check=True)
    return done.stdout.rstrip("\n")


def page(binary):
    parts = [HEADER, "## `microdex`\n\n```text\n" + help_text(binary, "") + "\n```\n"]
    for command in COMMANDS:
        parts.append("## `microdex %s`\n\n```text\n%s\n```\n" % (command, help_text(binary, command)))
        examples = EXAMPLES.get(command)
        if examples:
            parts.append("Examples:\n\n```sh\n" + "\n".join(examples) + "\n```\n")
    return "\n".join(parts)


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    binary = sys.argv[1]
    target = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "docs", "cli.md")
    fresh = page(binary)
    if "--check" in sys.argv[3:]:
        try:
            with open(target) as f:
                current = f.read()
        except FileNotFoundError:
            current = ""
        if current != fresh:
            print("%s is stale: regenerate it with 'cmake --build build --target cli_docs'" % target)
            return 1
        return 0
    with open(target, "w") as f:
        f.write(fresh)
    return 0


if __name__ == "__main__":
    sys.exit(main())
