"""Processes of the deployment tests: started with their output in a log, waited for
by a condition (a ready file, a health check) with a generous deadline, stopped with
SIGTERM and reaped (SIGKILL after 20 s)."""

import os
import signal
import socket
import subprocess
import time


def wait_until(condition, what, timeout=60, process=None):
    """Polls `condition` until it is true; raises naming `what` (with the process's
    log) at `timeout` or when `process` exits first."""
    end = time.monotonic() + timeout
    while not condition():
        if process is not None and process.popen.poll() is not None:
            raise RuntimeError(f"{process.name} exited ({process.popen.returncode}) before {what}:\n{process.log()}")
        if time.monotonic() > end:
            log = process.log() if process else ""
            raise RuntimeError(f"timed out waiting for {what}\n{log}")
        time.sleep(0.05)


def free_port():
    """A loopback port that was free a moment ago (for commands with fixed ports)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Process:
    """One process, its log at DIR/NAME.log; with `ready_flag`, a ready file
    DIR/NAME.ready is passed with that flag."""

    def __init__(self, name, argv, directory, env=None, ready_flag=None):
        self.name = name
        self.log_path = os.path.join(directory, name + ".log")
        self.ready_path = os.path.join(directory, name + ".ready") if ready_flag else None
        if ready_flag:
            argv = argv + [ready_flag, self.ready_path]
        with open(self.log_path, "w") as log:
            self.popen = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT,
                                          env={**os.environ, **(env or {})})

    def log(self):
        with open(self.log_path, errors="replace") as f:
            return f.read()

    def wait_ready(self, timeout=60):
        """Waits for the ready file; its "key=value" fields as ints."""
        wait_until(lambda: os.path.exists(self.ready_path), f"{self.name}'s ready file", timeout, self)
        with open(self.ready_path) as f:
            return {k: int(v) for k, v in (field.split("=") for field in f.read().split())}

    def stop(self, sig=signal.SIGTERM):
        """Sends `sig` and reaps the process; its exit status."""
        if self.popen.poll() is None:
            self.popen.send_signal(sig)
            try:
                self.popen.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.popen.kill()
                self.popen.wait()
        return self.popen.returncode
