#!/usr/bin/python3
"""Benchmark (run by hand): what 20 browsers following one study over Server-Sent
Events cost microdex-server, and how late events reach them.

Starts the real microdex-server and microdex-dashboard on 127.0.0.1, warms the map
cache, then runs the same study (the same work each time) alternately with no viewer
(the job list polled once a second) and with VIEWERS SSE viewers on the dashboard, ROUNDS times each. Reports the
server's CPU time (utime + stime from /proc) per study in both settings, its relative
increase, and the latency server -> viewer of live events (now - the server's
emitted_unix_us; same machine, same clock): median and p99.

    sse_bench.py BUILD_DIR [VIEWERS=20] [ROUNDS=3] [TRIALS=40]
"""

import http.client
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time

BUILD = sys.argv[1]
VIEWERS = int(sys.argv[2]) if len(sys.argv) > 2 else 20
ROUNDS = int(sys.argv[3]) if len(sys.argv) > 3 else 3
TRIALS = sys.argv[4] if len(sys.argv) > 4 else "40"
TICKS = os.sysconf("SC_CLK_TCK")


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


def request(port, method, path, body=None):
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=600)
    connection.request(method, path, body=json.dumps(body) if body is not None else None,
                       headers={"Content-Type": "application/json"})
    response = connection.getresponse()
    data = response.read()
    if response.status != 200:
        raise RuntimeError(data.decode())
    return json.loads(data)


def follow(port, job_id, latencies, lock, connected):
    """One viewer: reads the job's events to their end; latencies of live events, ms."""
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=600)
    connection.request("GET", "/api/jobs/events?id=" + job_id)
    response = connection.getresponse()
    since_us = time.time() * 1e6
    connected.release()
    mine = []
    while True:
        line = response.fp.readline()
        if not line or line.startswith(b"event: end"):
            break
        if not line.startswith(b"data: "):
            continue
        now_us = time.time() * 1e6
        envelope = json.loads(line[6:])
        emitted = int(envelope.get("data", {}).get("emitted_unix_us", 0) or 0)
        if emitted > since_us:  # live, not replayed
            mine.append((now_us - emitted) / 1000)
    with lock:
        latencies.extend(mine)


def run_study(port, server_pid, seed, viewers, latencies):
    form = {"args": ["--object", "builtin:polygon", "--rotations", "45,90,135,180", "--trials", TRIALS,
                     "--seed", str(seed)]}
    before = cpu_seconds(server_pid)
    started = time.time()
    job = request(port, "POST", "/api/jobs/start", form)
    if viewers == 0:  # nobody watches: poll the list of jobs until it is done
        while True:
            time.sleep(1)
            jobs = request(port, "GET", "/api/jobs")["jobs"]
            if [j for j in jobs if j["job_id"] == job["job_id"] and j["state"] == "JOB_STATE_SUCCEEDED"]:
                break
    lock = threading.Lock()
    connected = threading.Semaphore(0)
    threads = [threading.Thread(target=follow, args=(port, job["job_id"], latencies, lock, connected))
               for _ in range(viewers)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    return cpu_seconds(server_pid) - before, time.time() - started


def main():
    with tempfile.TemporaryDirectory() as tmp:
        server = subprocess.Popen(
            [os.path.join(BUILD, "server", "microdex-server"), "--listen", "127.0.0.1:0", "--metrics", "off",
             "--cache-dir", os.path.join(tmp, "cache"), "--ready-file", os.path.join(tmp, "server.ready"),
             "--workers", "2", "--map-threads", "2"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        grpc_port = wait_file(os.path.join(tmp, "server.ready"), server)["grpc"]
        dashboard = subprocess.Popen(
            [os.path.join(BUILD, "client", "dashboard", "microdex-dashboard"), "--server", "127.0.0.1:" + grpc_port,
             "--http", "127.0.0.1:0", "--ready-file", os.path.join(tmp, "dashboard.ready")],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port = int(wait_file(os.path.join(tmp, "dashboard.ready"), dashboard)["http"])
        try:
            run_study(port, server.pid, 1000, 0, [])  # warms the map cache
            alone, watched, latencies = [], [], []
            for r in range(ROUNDS):
                alone.append(run_study(port, server.pid, 1, 0, [])[0])
                watched.append(run_study(port, server.pid, 1, VIEWERS, latencies)[0])
            a, w = statistics.median(alone), statistics.median(watched)
            latencies.sort()
            p99 = latencies[min(len(latencies) - 1, int(0.99 * len(latencies)))] if latencies else float("nan")
            print("server CPU per study: no viewer %s s (median %.2f), %d viewers %s s (median %.2f): %+.1f %%"
                  % (["%.2f" % x for x in alone], a, VIEWERS, ["%.2f" % x for x in watched], w, 100 * (w - a) / a))
            print("latency server -> viewer over %d live events: median %.1f ms, p99 %.1f ms, max %.1f ms"
                  % (len(latencies), statistics.median(latencies) if latencies else float("nan"), p99,
                     latencies[-1] if latencies else float("nan")))
        finally:
            dashboard.terminate()
            server.terminate()
            dashboard.wait(timeout=30)
            server.wait(timeout=30)


if __name__ == "__main__":
    main()
