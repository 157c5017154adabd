"""deploy/compose.yaml's stack mapped onto this host's loopback, for the tests that
start it (as processes: stack_test.py; as containers on the host's loopback:
images_test.py). Each container's network namespace becomes a set of loopback ports
of the test's own: every "host:port" of a service, and every "service:port" that names
it, is mapped to 127.0.0.1 and a free port; the DDS domain becomes one of the test's
own; the secrets come from make-test-certs.sh."""

import os
import re
import subprocess

import deploy_files
import stack_processes

ADDRESS = re.compile(r"\b(0\.0\.0\.0|127\.0\.0\.1|localhost|[a-z][a-z0-9-]*):(\d{2,5})\b")


def texts_of(command):
    """Everything of `command` that may hold an address: its arguments, environment and
    the text files mounted into it."""
    texts = list(command.argv) + list(command.env.values())
    for mount in command.mounts:
        if mount.source and os.path.isfile(mount.source) and not mount.secret:
            with open(mount.source, encoding="utf-8") as f:
                texts.append(f.read())
    return texts


class ComposeStack:
    def __init__(self, root):
        self.secrets = os.path.join(root, "secrets")
        subprocess.run(["bash", os.path.join(deploy_files.DEPLOY, "make-test-certs.sh"), self.secrets],
                       check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(self.secrets, "redis-password")) as f:
            self.redis_password = f.read().strip()
        self.compose = deploy_files.compose_file()
        self.commands = {c.where.split("service ")[1]: c for c in deploy_files.compose_commands(self.compose)
                         if "healthcheck" not in c.where}
        for command in self.commands.values():
            for mount in command.mounts:
                if mount.secret:
                    mount.source = os.path.join(self.secrets, os.path.basename(mount.source))
        # One port of the test's own per (network namespace, container port).
        self.ports = {}
        for command in self.commands.values():
            for text in texts_of(command):
                for host, port in ADDRESS.findall(text):
                    owner = self.commands[host].network if host in self.commands else command.network
                    self.ports.setdefault((owner, port), stack_processes.free_port())
        self.domain = 1 + os.getpid() % 230  # a DDS domain of this test's own
        redis = next(n for n, c in self.commands.items() if "redis" in c.argv[0])
        self.redis_port = self.ports[(redis, self.fixed_port_flag(self.commands[redis].argv))]

    @staticmethod
    def fixed_port_flag(argv):
        return argv[argv.index("--port") + 1]

    def start_order(self):
        """The services in an order that starts each after what it depends on."""
        order, services = [], self.compose["services"]

        def visit(name):
            if name not in order:
                for dependency in services[name].get("depends_on", []):
                    visit(dependency)
                order.append(name)
        for name in services:
            visit(name)
        return order

    def addresses(self, name):
        """{container address: host address} for service `name`."""
        network = self.commands[name].network
        out = {"0.0.0.0": "127.0.0.1"}
        for (owner, port), host_port in self.ports.items():
            if owner == network:
                for host in ("0.0.0.0", "127.0.0.1", "localhost"):
                    out[f"{host}:{port}"] = f"127.0.0.1:{host_port}"
            for service, other in self.commands.items():
                if other.network == owner:
                    out[f"{service}:{port}"] = f"127.0.0.1:{host_port}"
        return out

    def own_flags(self, name, argv):
        """`argv` with Redis's --port and the DDS domain flags, which are not
        "host:port"s, made the test's own."""
        out = list(argv)
        for i in range(len(out) - 1):
            if out[i] == "--port":
                out[i + 1] = str(self.ports[(self.commands[name].network, out[i + 1])])
            elif out[i] in ("--domain", "--device-domain"):
                out[i + 1] = str(self.domain)
        return out

    def published(self, name):
        """The host port of the published port of `name`."""
        container_port = self.compose["services"][name]["ports"][0].split(":")[-1]
        return self.ports[(self.commands[name].network, container_port)]

    def redis(self, *args):
        result = subprocess.run(["redis-cli", "-h", "127.0.0.1", "-p", str(self.redis_port), "--no-auth-warning",
                                 "-a", self.redis_password] + list(args),
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        return result.stdout.strip()

    def client(self, cli, server, command, out_dir, token=True):
        """Runs `microdex COMMAND` against service `server` with TLS (and the token)."""
        argv = [cli, command, "--server", f"localhost:{self.published(server)}",
                "--ca-file", os.path.join(self.secrets, "ca.crt")]
        if token:
            argv += ["--token-file", os.path.join(self.secrets, "token")]
        if command == "plan":
            argv += ["--out", out_dir]
        return subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600,
                              env={k: v for k, v in os.environ.items() if k != "MICRODEX_TOKEN"})
