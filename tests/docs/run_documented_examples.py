#!/usr/bin/python3
"""Runs every `build/client/microdex ...` command of the ```sh blocks of README.md and
docs/*.md (but docs/reproduction.md), in order, in a fresh directory that looks like the
repository root (build/client/microdex, examples/, deploy/), and fails when one exits
non-zero. Commands with --server 127.0.0.1:50051 run against a real microdex-server
started here on a port of its own (the address replaced); `execute` and `watch` need a
device too and are skipped (tests/integration covers them). Synopses belong in
```text blocks.

    run_documented_examples.py MICRODEX_BINARY SOURCE_DIR SERVER_BINARY
"""

import glob
import os
import re
import shlex
import struct
import subprocess
import sys
import tempfile
import time
import zlib

PREFIX = "build/client/microdex "
DOCUMENTED_SERVER = "127.0.0.1:50051"
NEEDS_DEVICE = ("build/client/microdex execute", "build/client/microdex watch")
SKIPPED_PAGES = {"reproduction.md"}
# The fewest commands the pages must show; fewer means the parsing went wrong.
MIN_COMMANDS = 15


def sh_commands(path):
    """The lines of the ```sh blocks of `path`, continuation lines joined."""
    commands, in_block, pending = [], False, ""
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("```"):
                in_block = line.strip() == "```sh"
                continue
            if not in_block:
                continue
            pending += line.rstrip("\\").strip() + " " if line.endswith("\\") else line.strip()
            if not line.endswith("\\"):
                commands.append(re.sub(r"\s+#.*$", "", pending).strip())
                pending = ""
    return commands


def write_png(path, size=200, radius=60):
    """A grey-level PNG of a bright disc on a dark background (for `contour`)."""
    rows = b""
    for y in range(size):
        row = bytes(255 if (x - size / 2) ** 2 + (y - size / 2) ** 2 < radius ** 2 else 0
                    for x in range(size))
        rows += b"\x00" + row

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", size, size, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def start_server(binary, root):
    """A microdex-server on 127.0.0.1, port chosen by the kernel; (process, address)."""
    ready = os.path.join(root, "server.ready")
    log = open(os.path.join(root, "server.log"), "w")
    server = subprocess.Popen([binary, "--listen", "127.0.0.1:0", "--metrics", "off", "--cache-dir",
                               os.path.join(root, "cache"), "--ready-file", ready],
                              stdout=log, stderr=subprocess.STDOUT)
    deadline = time.time() + 120
    while not (os.path.exists(ready) and os.path.getsize(ready) > 0):
        if server.poll() is not None or time.time() > deadline:
            raise RuntimeError("microdex-server did not start")
        time.sleep(0.05)
    with open(ready) as f:
        port = re.search(r"grpc=(\d+)", f.read()).group(1)
    return server, "127.0.0.1:" + port


def main():
    binary, source, server_binary = sys.argv[1], sys.argv[2], sys.argv[3]
    pages = [os.path.join(source, "README.md")] + sorted(
        p for p in glob.glob(os.path.join(source, "docs", "*.md"))
        if os.path.basename(p) not in SKIPPED_PAGES)
    failures = []
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "build", "client"))
        os.symlink(binary, os.path.join(root, "build", "client", "microdex"))
        for folder in ("examples", "deploy"):
            os.symlink(os.path.join(source, folder), os.path.join(root, folder))
        write_png(os.path.join(root, "part.png"))
        server, address = start_server(server_binary, root)
        try:
            ran, skipped = run_pages(pages, source, root, address, failures)
        finally:
            server.terminate()
            server.wait(timeout=60)
    print("%d commands ran, %d needing a device skipped, %d failed" % (ran, skipped, len(failures)))
    if ran < MIN_COMMANDS:
        print("expected at least %d documented commands" % MIN_COMMANDS)
        return 1
    return 1 if failures else 0


def run_pages(pages, source, root, address, failures):
    """Runs the commands of `pages` in `root`; (commands run, commands skipped)."""
    ran, skipped = 0, 0
    for page in pages:
        for command in sh_commands(page):
            if not command.startswith(PREFIX):
                continue
            if command.startswith(NEEDS_DEVICE):
                skipped += 1
                continue
            done = subprocess.run(shlex.split(command.replace(DOCUMENTED_SERVER, address)), cwd=root,
                                  capture_output=True, text=True, timeout=600)
            ran += 1
            status = "ok" if done.returncode == 0 else "FAILED (%d)" % done.returncode
            print("%s: %s: %s" % (os.path.relpath(page, source), command, status))
            if done.returncode != 0:
                failures.append(command)
                print(done.stderr)
    return ran, skipped


if __name__ == "__main__":
    sys.exit(main())
