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
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import deploy_files  # noqa: E402
import host_run  # noqa: E402
import stack_processes  # noqa: E402

BINARIES = {"redis-server": shutil.which("redis-server")}
ADDRESS = re.compile(r"\b(0\.0\.0\.0|127\.0\.0\.1|localhost|[a-z][a-z0-9-]*):(\d{2,5})\b")


def start_order(compose):
    """The services in an order that starts each after what it depends on."""
    order, services = [], compose["services"]

    def visit(name):
        if name not in order:
            for dependency in services[name].get("depends_on", []):
                visit(dependency)
            order.append(name)
    for name in services:
        visit(name)
    return order


def texts_of(command):
    """Everything of `command` that may hold an address: its arguments, environment and
    the text files mounted into it."""
    texts = list(command.argv) + list(command.env.values())
    for mount in command.mounts:
        if mount.content:
            texts += mount.content.values()
        elif mount.source and os.path.isfile(mount.source) and not mount.secret:
            with open(mount.source, encoding="utf-8") as f:
                texts.append(f.read())
    return texts


class StackTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        root = cls.dir.name
        secrets = os.path.join(root, "secrets")
        subprocess.run(["bash", os.path.join(deploy_files.DEPLOY, "make-test-certs.sh"), secrets],
                       check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(secrets, "redis-password")) as f:
            cls.redis_password = f.read().strip()
        compose = deploy_files.compose_file()
        commands = {c.where.split("service ")[1]: c for c in deploy_files.compose_commands(compose)
                    if "healthcheck" not in c.where}
        for command in commands.values():
            for mount in command.mounts:
                if mount.secret:
                    mount.source = os.path.join(secrets, os.path.basename(mount.source))
        # One port of the test's own per (network namespace, container port).
        ports = {}
        for name, command in commands.items():
            for text in texts_of(command):
                for host, port in ADDRESS.findall(text):
                    owner = commands[host].network if host in commands else command.network
                    ports.setdefault((owner, port), stack_processes.free_port())
        for (network, port), host_port in ports.items():
            if network in commands and "redis" in commands[network].argv[0]:
                cls.redis_port = host_port
        domain = 1 + os.getpid() % 230  # a DDS domain of this test's own
        cls.processes, cls.skipped, cls.published = [], [], {}
        for name in start_order(compose):
            command = commands[name]
            binary = BINARIES.get(os.path.basename(command.argv[0]))
            if binary is None:
                cls.skipped.append(f"{name}: {command.argv[0]} is not in this build")
                continue
            addresses = {"0.0.0.0": "127.0.0.1"}
            for (network, port), host_port in ports.items():
                if network == command.network:
                    for host in ("0.0.0.0", "127.0.0.1", "localhost"):
                        addresses[f"{host}:{port}"] = f"127.0.0.1:{host_port}"
                for service, other in commands.items():
                    if other.network == network:
                        addresses[f"{service}:{port}"] = f"127.0.0.1:{host_port}"
            argv, env = host_run.lay_out(command, os.path.join(root, name), addresses, with_secrets=True)
            argv = cls.own_ports_and_domain(argv, ports, command.network, domain)
            process = stack_processes.Process(name, [binary] + argv[1:], root, env)
            cls.processes.append(process)
            cls.wait_serving(name, command, argv, process)
            for published in compose["services"][name].get("ports", []):
                container_port = published.split(":")[-1]
                cls.published[name] = ports[(command.network, container_port)]

    @classmethod
    def own_ports_and_domain(cls, argv, ports, network, domain):
        """Redis's --port and the DDS domain flags, which are not "host:port"s."""
        out = list(argv)
        for i in range(len(out) - 1):
            if out[i] == "--port":
                out[i + 1] = str(ports[(network, out[i + 1])])
            elif out[i] in ("--domain", "--device-domain"):
                out[i + 1] = str(domain)
        return out

    @classmethod
    def wait_serving(cls, name, command, argv, process):
        if "redis" in argv[0]:
            stack_processes.wait_until(lambda: cls.redis("PING") == "PONG", "Redis answering PING", process=process)
        elif "microdex-server" in argv[0]:
            with open(argv[argv.index("--config") + 1]) as f:
                health = json.load(f)["health_listen"]  # the probe's port, as compose's healthcheck
            stack_processes.wait_until(
                lambda: subprocess.run([BINARIES["microdex-server"], "--health-check", health],
                                       stdout=subprocess.DEVNULL).returncode == 0,
                f"{name} SERVING on {health}", process=process)
        elif "--ready-file" in argv:
            ready = argv[argv.index("--ready-file") + 1]
            stack_processes.wait_until(lambda: os.path.exists(ready), f"{name}'s ready file", process=process)

    @classmethod
    def redis(cls, *args):
        result = subprocess.run(["redis-cli", "-h", "127.0.0.1", "-p", str(cls.redis_port), "--no-auth-warning",
                                 "-a", cls.redis_password] + list(args),
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        return result.stdout.strip()

    @classmethod
    def tearDownClass(cls):
        for process in reversed(getattr(cls, "processes", [])):
            process.stop()
        cls.dir.cleanup()

    def cli(self, server, *args, token=True):
        secrets = os.path.join(self.dir.name, "secrets")
        flags = ["--server", f"localhost:{self.published[server]}", "--ca-file", os.path.join(secrets, "ca.crt")]
        if token:
            flags += ["--token-file", os.path.join(secrets, "token")]
        out = tempfile.mkdtemp(dir=self.dir.name)
        command = [BINARIES["microdex"], args[0]] + flags + list(args[1:])
        if args[0] == "plan":
            command += ["--out", out]
        return subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600,
                              env={k: v for k, v in os.environ.items() if k != "MICRODEX_TOKEN"})

    def test_1_both_replicas_plan_the_same_from_the_shared_store(self):
        print("not started:", self.skipped or "none")
        a = self.cli("server-a", "plan")
        self.assertEqual(a.returncode, 0, a.stdout)
        # server-a stores its maps in Redis just after it answers.
        stack_processes.wait_until(lambda: self.redis("DBSIZE") not in ("0", ""), "server-a's maps in Redis")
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

    def test_4_sigterm_drains_and_stops_every_process(self):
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
