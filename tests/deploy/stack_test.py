"""The stack of deploy/compose.yaml as plain processes on loopback, started from the
compose file's own command lines: Redis with its password, two server replicas with
TLS and tokens sharing it, the simulated device in server-a's "network namespace"
(its DDS domain, on loopback), the dashboard once it exists. Each container's network
namespace becomes a set of loopback ports of the test's own (every address of a
service, and every "service:port" that names it, is mapped), the mounts become files
under a temporary directory, and the secrets come from make-test-certs.sh. Then it
plans through both replicas, executes through server-a on the device, and stops
everything with SIGTERM. Usage: stack_test.py SERVER DEVICE CLI [DASHBOARD]"""

import json
import os
import re
import shutil
import subprocess
import sys
import ssl
import tempfile
import unittest
import urllib.error
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compose_stack  # noqa: E402
import host_run  # noqa: E402
import stack_processes  # noqa: E402

BINARIES = {"redis-server": shutil.which("redis-server")}


class StackTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        root = cls.dir.name
        cls.stack = compose_stack.ComposeStack(root)
        cls.processes, cls.skipped = [], []
        for name in cls.stack.start_order():
            command = cls.stack.commands[name]
            binary = BINARIES.get(os.path.basename(command.argv[0]))
            if binary is None:
                cls.skipped.append(f"{name}: {command.argv[0]} is not in this build")
                continue
            argv, env = host_run.lay_out(command, os.path.join(root, name), cls.stack.addresses(name),
                                         with_secrets=True)
            argv = cls.stack.own_flags(name, argv)
            process = stack_processes.Process(name, [binary] + argv[1:], root, env)
            cls.processes.append(process)
            cls.wait_serving(name, argv, process)

    @classmethod
    def wait_serving(cls, name, argv, process):
        if "redis" in argv[0]:
            stack_processes.wait_until(lambda: cls.stack.redis("PING") == "PONG", "Redis answering PING",
                                       process=process)
        elif "microdex-server" in argv[0]:
            with open(argv[argv.index("--config") + 1]) as f:
                health = json.load(f)["health_listen"]  # the probe's port, as the image's HEALTHCHECK
            stack_processes.wait_until(
                lambda: subprocess.run([BINARIES["microdex-server"], "--health-check", health],
                                       stdout=subprocess.DEVNULL).returncode == 0,
                f"{name} SERVING on {health}", process=process)
        elif "--ready-file" in argv:
            ready = argv[argv.index("--ready-file") + 1]
            stack_processes.wait_until(lambda: os.path.exists(ready), f"{name}'s ready file", process=process)

    @classmethod
    def tearDownClass(cls):
        for process in reversed(getattr(cls, "processes", [])):
            process.stop()
        cls.dir.cleanup()

    def cli(self, server, command, token=True):
        return self.stack.client(BINARIES["microdex"], server, command, tempfile.mkdtemp(dir=self.dir.name),
                                 token)

    def test_1_both_replicas_plan_the_same_from_the_shared_store(self):
        print("not started:", self.skipped or "none")
        a = self.cli("server-a", "plan")
        self.assertEqual(a.returncode, 0, a.stdout)
        # server-a stores its maps in Redis just after it answers.
        stack_processes.wait_until(lambda: self.stack.redis("DBSIZE") not in ("0", ""), "server-a's maps in Redis")
        b = self.cli("server-b", "plan")
        self.assertEqual(b.returncode, 0, b.stdout)
        cost = re.compile(r"cost[^\n]*")
        self.assertEqual(cost.findall(a.stdout), cost.findall(b.stdout))
        self.assertTrue(cost.findall(a.stdout), a.stdout)

    def test_2_a_call_without_token_is_refused(self):
        result = self.cli("server-b", "plan", token=False)
        self.assertNotEqual(result.returncode, 0, result.stdout)
        self.assertIn("UNAUTHENTICATED", result.stdout.upper())

    def test_3_server_a_executes_on_the_device(self):
        result = self.cli("server-a", "execute")
        self.assertEqual(result.returncode, 0, result.stdout)

    def test_4_the_dashboard_serves_https_to_viewers_with_a_token(self):
        if not BINARIES.get("microdex-dashboard"):
            self.skipTest("microdex-dashboard is not in this build")
        url = f"https://localhost:{self.stack.published('dashboard')}/api/overview"
        tls = ssl.create_default_context(cafile=os.path.join(self.stack.secrets, "ca.crt"))
        with open(os.path.join(self.stack.secrets, "token")) as f:
            token = f.read().strip()
        request = urllib.request.Request(url, headers={"Authorization": f"Bearer {token}"})
        with urllib.request.urlopen(request, context=tls, timeout=60) as reply:
            overview = json.load(reply)
        self.assertEqual(overview["health"], "SERVING", overview)
        self.assertNotIn("error", overview["info"], overview)  # the dashboard reached server-a with TLS and its token
        with self.assertRaises(urllib.error.HTTPError) as refused:
            urllib.request.urlopen(url, context=tls, timeout=60)
        self.assertEqual(refused.exception.code, 401)

    def test_5_sigterm_drains_and_stops_every_process(self):
        for process in reversed(self.processes):
            self.assertEqual(process.stop(), 0, process.log())
        for process in self.processes:
            if process.name.startswith("server"):
                self.assertIn("microdex-server: stopped", process.log())


if __name__ == "__main__":
    names = ("microdex-server", "microdex-device", "microdex", "microdex-dashboard")
    for name, path in zip(names, sys.argv[1:]):
        BINARIES[name] = path if path and os.path.exists(path) else None
    unittest.main(argv=[sys.argv[0]], verbosity=2)
