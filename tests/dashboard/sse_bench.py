#!/usr/bin/python3
"""Benchmark (run by hand): what 20 browsers following one study over Server-Sent
Events cost microdex-server, and how late events reach them.

Starts the real microdex-server and microdex-dashboard on 127.0.0.1, warms the map
cache, then runs the same study (the same work each time) alternately with no viewer
(the job list polled once a second) and with VIEWERS SSE viewers on the dashboard,
ROUNDS times each. Reports the server's CPU time (utime + stime from /proc) per study
in both settings and its relative increase, the dashboard's CPU time, and the latency
of live events (same machine, same clock), median, p99 and max: server -> viewer (the
time the viewer's kernel received the event's bytes, SO_TIMESTAMPNS, less the server's
emitted_unix_us), split
into server -> dashboard (the dashboard's dash_us, when its upstream watch got the
event) and dashboard -> viewer, the dashboard's own share (its fan-out, buffering and
the socket). The viewers stand for browsers on other machines: one process of its
own session (so that Linux's autogroup scheduling gives it its own share of the CPUs
instead of taking the server's and the dashboard's), one thread reading every socket
(epoll); each read carries the kernel's receive time of its newest bytes, so that
neither the viewers' own work nor their wait for a CPU counts (an event read together
with later ones gets their later time: an upper bound). The load average (`uptime`) is printed before and after: on a shared
machine it explains more of the tail than anything measured.

    sse_bench.py BUILD_DIR [VIEWERS=20] [ROUNDS=3] [TRIALS=40]
    sse_bench.py --viewers PORT VIEWERS   (the viewers' process: reads the job id from
                                           standard input, prints JSON)

MICRODEX_BENCH_DASHBOARD=FILE runs that dashboard binary instead of BUILD_DIR's (to
compare two builds in one run of the machine).
"""

import http.client
import json
import os
import struct
import re
import selectors
import socket
import statistics
import subprocess
import sys
import tempfile
import time

VIEWERS_MODE = len(sys.argv) > 1 and sys.argv[1] == "--viewers"
if not VIEWERS_MODE:
    BUILD = sys.argv[1]
    VIEWERS = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    ROUNDS = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    TRIALS = sys.argv[4] if len(sys.argv) > 4 else "40"
TICKS = os.sysconf("SC_CLK_TCK")
SO_TIMESTAMPNS = 35  # Linux's socket option (Python's socket module does not name it)
TIMESPEC = struct.Struct("@ll")
READ_BYTES = 2048  # about one event
LARGE_EVENT_BYTES = 64 << 10


def wait_file(path, process, timeout=120):
    deadline = time.time() + timeout
    while not os.path.exists(path):
        if process.poll() is not None or time.time() > deadline:
            raise RuntimeError("did not start: " + path)
        time.sleep(0.05)
    return dict(item.split("=") for item in open(path).read().split())


def cpu_seconds(pid):
    fields = open("/proc/%d/stat" % pid).read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICKS


def run_queue(pid):
    """Of every thread of `pid` (from /proc/PID/task/*/schedstat): seconds on a CPU,
    seconds runnable but waiting for one, and the number of times it ran."""
    totals = [0.0, 0.0, 0]
    for task in os.listdir("/proc/%d/task" % pid):
        try:
            on_cpu, waiting, runs = open("/proc/%d/task/%s/schedstat" % (pid, task)).read().split()
        except OSError:  # the thread ended
            continue
        totals[0] += int(on_cpu) / 1e9
        totals[1] += int(waiting) / 1e9
        totals[2] += int(runs)
    return totals


def load_average():
    return open("/proc/loadavg").read().split()[:3]


def request(port, method, path, body=None):
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=600)
    connection.request(method, path, body=json.dumps(body) if body is not None else None,
                       headers={"Content-Type": "application/json"})
    response = connection.getresponse()
    data = response.read()
    if response.status != 200:
        raise RuntimeError(data.decode())
    return json.loads(data)


# The two times an event carries: the server's (proto JSON prints an int64 as a string)
# and the dashboard's.
EMITTED = re.compile(rb'"emitted_unix_us":"?([0-9]+)')
DASHBOARD_TIME = re.compile(rb'"dash_us":([0-9]+)')


class Latencies:
    """Milliseconds per live event: total (server -> viewer) and its two legs."""

    def __init__(self):
        self.total, self.upstream, self.fan_out = [], [], []
        self.large = []  # total, of events over LARGE_EVENT_BYTES (the study's figures)
        self.bytes = 0

    def add(self, received_us, line, since_us):
        """One "data: " line of an event whose last byte arrived at `received_us`."""
        emitted = EMITTED.search(line)
        if not emitted or int(emitted.group(1)) <= since_us:  # replayed to a late viewer, not live
            return
        emitted_us = int(emitted.group(1))
        dashboard_us = int(DASHBOARD_TIME.search(line).group(1))
        self.total.append((received_us - emitted_us) / 1000)
        self.upstream.append((dashboard_us - emitted_us) / 1000)
        self.fan_out.append((received_us - dashboard_us) / 1000)
        if len(line) > LARGE_EVENT_BYTES:
            self.large.append(self.total[-1])

    def merge(self, other):
        """Adds the figures of `other` (a vars() of Latencies)."""
        for name in ("total", "upstream", "fan_out", "large"):
            getattr(self, name).extend(other[name])
        self.bytes += other["bytes"]
        print("viewers' process: %.2f s on a CPU, %.2f s waiting for one, %d runs" % tuple(other["viewers_cpu"]))


def follow(port, job_id, viewers, latencies):
    """VIEWERS viewers of the job's events, read to their end by this one thread,
    cheaply (no JSON parsing, each byte looked at once): it must keep up. What was
    emitted before a viewer began to connect is history (sent at once to whoever
    asks), not live; what came after reaches it live, however long its connection
    took to be accepted."""
    selector = selectors.EpollSelector()
    request_bytes = ("GET /api/jobs/events?id=%s HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n" % job_id).encode()
    # Connected without blocking, so that a viewer whose connection is slow to be
    # accepted holds up no other.
    for _ in range(viewers):
        sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        sock.setsockopt(socket.SOL_SOCKET, SO_TIMESTAMPNS, 1)
        sock.setblocking(False)
        # The pieces of an unfinished line; when the viewer began to connect.
        state = {"pending": [], "since_us": time.time() * 1e6}
        sock.connect_ex(("127.0.0.1", port))
        selector.register(sock, selectors.EVENT_WRITE, state)
    open_sockets = viewers
    while open_sockets:
        for key, mask in selector.select():
            if mask & selectors.EVENT_WRITE:  # connected: ask (a few bytes, sent at once)
                key.fileobj.sendall(request_bytes)
                selector.modify(key.fileobj, selectors.EVENT_READ, key.data)
                continue
            state = key.data
            pending = state["pending"]
            ended = False
            # Small reads: the kernel stamps a read with the receive time of the last
            # segment it takes, so that a large read would give early events a late time.
            while not ended:
                try:
                    data, ancillary, _, _ = key.fileobj.recvmsg(READ_BYTES, socket.CMSG_SPACE(TIMESPEC.size))
                except BlockingIOError:
                    break
                latencies.bytes += len(data)
                ended = not data
                received_us = time.time() * 1e6
                for level, kind, value in ancillary:
                    if level == socket.SOL_SOCKET and kind == SO_TIMESTAMPNS:
                        seconds, nanoseconds = TIMESPEC.unpack(value[:TIMESPEC.size])
                        received_us = seconds * 1e6 + nanoseconds / 1e3
                if b"\n" not in data:
                    pending.append(data)
                    continue
                lines = (b"".join(pending) + data).split(b"\n")
                pending[:] = [lines.pop()]
                for line in lines:
                    if line.startswith(b"data: "):
                        latencies.add(received_us, line, state["since_us"])
                    elif line.startswith(b"event: end"):
                        ended = True
            if ended:
                selector.unregister(key.fileobj)
                key.fileobj.close()
                open_sockets -= 1


def run_study(port, pids, seed, viewers, latencies):
    """One study: the CPU seconds of each process in `pids` while it ran."""
    form = {"args": ["--object", "builtin:polygon", "--rotations", "45,90,135,180", "--trials", TRIALS,
                     "--seed", str(seed)]}
    if viewers:  # started first, so that they connect as soon as the job has an id
        viewing = subprocess.Popen([sys.executable, os.path.abspath(__file__), "--viewers", str(port),
                                    str(viewers)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                                   start_new_session=True)
        viewing.stdout.readline()  # "ready"
    before = [cpu_seconds(pid) for pid in pids]
    job = request(port, "POST", "/api/jobs/start", form)
    if viewers == 0:  # nobody watches: poll the list of jobs until it is done
        while True:
            time.sleep(1)
            jobs = request(port, "GET", "/api/jobs")["jobs"]
            if [j for j in jobs if j["job_id"] == job["job_id"] and j["state"] == "JOB_STATE_SUCCEEDED"]:
                break
    else:
        viewing.stdin.write(job["job_id"] + "\n")
        viewing.stdin.flush()
        measured = viewing.stdout.read()
        viewing.wait()
        if viewing.returncode != 0:
            raise RuntimeError("the viewers failed")
        latencies.merge(json.loads(measured))
    return [cpu_seconds(pid) - b for pid, b in zip(pids, before)]


def describe(name, values):
    values = sorted(values)
    if not values:
        return "%s: no events" % name
    p99 = values[min(len(values) - 1, int(0.99 * len(values)))]
    return "%s: median %.1f ms, p99 %.1f ms, max %.1f ms" % (name, statistics.median(values), p99, values[-1])


def main():
    print("load average before: %s" % " ".join(load_average()))
    with tempfile.TemporaryDirectory() as tmp:
        server = subprocess.Popen(
            [os.path.join(BUILD, "server", "microdex-server"), "--listen", "127.0.0.1:0", "--metrics", "off",
             "--cache-dir", os.path.join(tmp, "cache"), "--ready-file", os.path.join(tmp, "server.ready"),
             "--workers", "2", "--map-threads", "2"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        grpc_port = wait_file(os.path.join(tmp, "server.ready"), server)["grpc"]
        dashboard_binary = os.environ.get("MICRODEX_BENCH_DASHBOARD",
                                          os.path.join(BUILD, "client", "dashboard", "microdex-dashboard"))
        dashboard = subprocess.Popen(
            [dashboard_binary, "--server", "127.0.0.1:" + grpc_port,
             "--http", "127.0.0.1:0", "--ready-file", os.path.join(tmp, "dashboard.ready")],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port = int(wait_file(os.path.join(tmp, "dashboard.ready"), dashboard)["http"])
        pids = [server.pid, dashboard.pid]
        try:
            run_study(port, pids, 1000, 0, Latencies())  # warms the map cache
            alone, watched, dashboard_cpu, latencies = [], [], [], Latencies()
            queue = [0.0, 0.0, 0]  # the dashboard's threads while viewers watched
            for _ in range(ROUNDS):
                alone.append(run_study(port, pids, 1, 0, Latencies())[0])
                before = run_queue(dashboard.pid)
                server_cpu, dash_cpu = run_study(port, pids, 1, VIEWERS, latencies)
                after = run_queue(dashboard.pid)
                for i in range(3):
                    queue[i] += after[i] - before[i]
                watched.append(server_cpu)
                dashboard_cpu.append(dash_cpu)
            a, w = statistics.median(alone), statistics.median(watched)
            print("server CPU per study: no viewer %s s (median %.2f), %d viewers %s s (median %.2f): %+.1f %%"
                  % (["%.2f" % x for x in alone], a, VIEWERS, ["%.2f" % x for x in watched], w, 100 * (w - a) / a))
            print("dashboard CPU per study with %d viewers: %s s" % (VIEWERS, ["%.2f" % x for x in dashboard_cpu]))
            print("dashboard threads while watched: %.2f s on a CPU, %.2f s runnable waiting for one, "
                  "%d runs (mean wait %.2f ms a run)" % (queue[0], queue[1], queue[2], 1000 * queue[1] / max(1, queue[2])))
            print("live events: %d (%d viewers), %.1f MB read" % (len(latencies.total), VIEWERS, latencies.bytes / 1e6))
            print(describe("latency server -> viewer", latencies.total))
            print(describe("  server -> dashboard", latencies.upstream))
            print(describe("  dashboard -> viewer", latencies.fan_out))
            print(describe("of which the %d events over %d KiB (the figures)" % (len(latencies.large), LARGE_EVENT_BYTES >> 10),
                           latencies.large))
        finally:
            dashboard.terminate()
            server.terminate()
            dashboard.wait(timeout=30)
            server.wait(timeout=30)
    print("load average after: %s" % " ".join(load_average()))


if __name__ == "__main__":
    if VIEWERS_MODE:
        measured = Latencies()
        print("ready", flush=True)
        follow(int(sys.argv[2]), sys.stdin.readline().strip(), int(sys.argv[3]), measured)
        measured.viewers_cpu = run_queue(os.getpid())
        json.dump(vars(measured), sys.stdout)
    else:
        main()
