"""Measures microdex-server's memory and CPU under a small load, for the requests and
limits of deploy/k8s (deploy/README.md, "Resources"). Run by hand, not by ctest:
  python3 tests/deploy/measure_server.py build/server/microdex-server build/client/microdex
Phases: idle after start; cold plans (the maps of both built-in objects computed);
warm plans (8 concurrent clients, 32 plans from the cache); a small study through the
server. Prints, per phase, the wall time, the server's CPU seconds and average cores,
and its resident memory (now and peak, from /proc)."""

import concurrent.futures
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import stack_processes  # noqa: E402

TICKS = os.sysconf("SC_CLK_TCK")


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICKS  # utime + stime


def memory_mib(pid):
    values = {}
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            key, _, rest = line.partition(":")
            if key in ("VmRSS", "VmHWM"):
                values[key] = int(rest.split()[0]) / 1024
    return values["VmRSS"], values["VmHWM"]


def main(server_binary, cli):
    with tempfile.TemporaryDirectory() as root:
        server = stack_processes.Process(
            "server", [server_binary, "--listen", "127.0.0.1:0", "--metrics", "off", "--workers", "2",
                       "--cache-dir", os.path.join(root, "cache")], root, ready_flag="--ready-file")
        address = f"127.0.0.1:{server.wait_ready()['grpc']}"
        pid = server.popen.pid

        def plan(obj, out):
            subprocess.run([cli, "plan", "--server", address, "--object", obj, "--out", out],
                           check=True, stdout=subprocess.DEVNULL)

        def phase(name, work):
            cpu0, t0 = cpu_seconds(pid), time.monotonic()
            work()
            cpu, wall = cpu_seconds(pid) - cpu0, time.monotonic() - t0
            rss, peak = memory_mib(pid)
            print(f"{name:28s} wall {wall:7.2f} s  cpu {cpu:7.2f} s  cores {cpu / wall:4.2f}  "
                  f"rss {rss:6.1f} MiB  peak {peak:6.1f} MiB")

        phase("idle (after start)", lambda: time.sleep(2))
        phase("cold plans (maps computed)",
              lambda: [plan(o, os.path.join(root, "cold")) for o in ("builtin:arbitrary", "builtin:polygon")])

        def warm():
            with concurrent.futures.ThreadPoolExecutor(8) as pool:
                list(pool.map(lambda i: plan(("builtin:arbitrary", "builtin:polygon")[i % 2],
                                             os.path.join(root, f"warm{i % 8}")), range(32)))
        phase("warm plans (8 clients, 32)", warm)
        phase("study (2 objects, 2x10x2)", lambda: subprocess.run(
            [cli, "experiment", "--server", address, "--rotations", "90,180", "--trials", "10",
             "--no-images", "--out", os.path.join(root, "study")], check=True, stdout=subprocess.DEVNULL))
        server.stop()
    print("load average:", open("/proc/loadavg").read().split()[:3], "cores:", os.cpu_count())


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
