"""The container images, built and started with podman (root, runc, no network):
build-images.sh builds them from the build tree; each binary finds its libraries in
its image; they run as the non-root user; the server's HEALTHCHECK turns healthy;
the device in the server's network namespace executes a plan through it over DDS on
that namespace's loopback; `podman stop` (SIGTERM) drains the server, which exits 0.
The server runs with a read-only root file system and no capabilities. Then
compose.yaml's stack in its images on the host's loopback (ComposeStackInContainersTest).
Exits 77 (skipped) when podman or the base image (deploy/containers/make-base.sh) is
missing. Usage: images_test.py BUILD_DIR"""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import unittest
import uuid

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compose_stack  # noqa: E402
import host_run  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
CONTAINERS = os.path.normpath(os.path.join(HERE, "..", "..", "deploy", "containers"))
PODMAN = ["podman", "--runtime", "runc"]
RUN = PODMAN + ["run", "--pull=never", "--ulimit", "nofile=4096:4096", "--ulimit", "nproc=4096:4096"]
BUILD_DIR = None


def podman(*args, check=True, timeout=600):
    result = subprocess.run(list(args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            timeout=timeout)
    if check and result.returncode != 0:
        raise AssertionError(f"{' '.join(args)} failed ({result.returncode}):\n{result.stdout}")
    return result


def skip_reason():
    if shutil.which("podman") is None:
        return "podman is not installed"
    if os.geteuid() != 0:
        return "the images are built and run by root podman"
    if podman(*PODMAN, "image", "exists", "localhost/microdex-base:bookworm", check=False).returncode != 0:
        return "no base image localhost/microdex-base:bookworm (run deploy/containers/make-base.sh)"
    return None


def wait_until(condition, what, timeout=120):
    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.5)


def setUpModule():
    podman("bash", os.path.join(CONTAINERS, "build-images.sh"), BUILD_DIR, timeout=1500)


class ImagesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.names = []

    @classmethod
    def tearDownClass(cls):
        for name in cls.names:
            podman(*PODMAN, "rm", "-f", "-t", "0", name, check=False)

    def start(self, image, *args, network="none", env=(), extra=()):
        name = f"microdex-test-{uuid.uuid4().hex[:8]}"
        self.names.append(name)
        flags = [f"--env={e}" for e in env] + list(extra)
        podman(*RUN, "-d", "--name", name, f"--network={network}", *flags, image, *args)
        return name

    def test_binaries_find_their_libraries_and_run_as_non_root(self):
        for binary in ("microdex-server", "microdex-device", "microdex"):
            out = podman(*RUN, "--rm", "--network=none", "--entrypoint", "ldd",
                         "localhost/microdex-server:latest", f"/usr/local/bin/{binary}").stdout
            self.assertNotIn("not found", out, binary)
        out = podman(*RUN, "--rm", "--network=none", "--entrypoint", "id", "localhost/microdex-device:latest").stdout
        self.assertIn("uid=10001(microdex)", out)
        inspect = podman(*PODMAN, "image", "inspect", "--format", "{{json .Config.Healthcheck}}",
                         "localhost/microdex-server:latest").stdout
        self.assertIn("--health-check", inspect)

    def test_server_turns_healthy_executes_on_the_device_and_drains(self):
        # As the Deployment runs it: read-only root, the cache a scratch volume owned by
        # the user (":U", as fsGroup does for the emptyDir; podman 4.3 ignores a tmpfs
        # mode= here), no capabilities, no privilege escalation.
        server = self.start("localhost/microdex-server:latest", "--config", "/etc/microdex/server.json",
                            "--device-domain", "0", env=["CYCLONEDDS_URI=file:///etc/microdex/cyclonedds.xml"],
                            extra=["--read-only", "--tmpfs", "/var/cache/microdex:U",
                                   "--cap-drop=ALL", "--security-opt=no-new-privileges"])
        wait_until(lambda: podman(*PODMAN, "healthcheck", "run", server, check=False).returncode == 0,
                   "the server's HEALTHCHECK")
        self.start("localhost/microdex-device:latest", network=f"container:{server}")
        plan = podman(*PODMAN, "exec", server, "microdex", "plan", "--server", "127.0.0.1:50051",
                      "--out", "/tmp/plan")
        self.assertIn("cost", plan.stdout)
        execute = podman(*PODMAN, "exec", server, "microdex", "execute", "--server", "127.0.0.1:50051")
        self.assertEqual(execute.returncode, 0, execute.stdout)
        podman(*PODMAN, "stop", "-t", "30", server)
        code = podman(*PODMAN, "inspect", "--format", "{{.State.ExitCode}}", server).stdout.strip()
        logs = podman(*PODMAN, "logs", server).stdout
        self.assertEqual(code, "0", logs)
        self.assertIn("microdex-server: draining (signal 15)", logs)
        self.assertIn("microdex-server: stopped", logs)


class ComposeStackInContainersTest(unittest.TestCase):
    """compose.yaml's services in their images, each container on the host's network
    but bound to loopback only (the ports of compose_stack; a compose bridge network
    would carry traffic off loopback): the real mounts (its config file with the
    addresses mapped, the secrets, scratch volumes owned by the user), the images'
    entrypoints."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.stack = compose_stack.ComposeStack(cls.dir.name)
        cls.names = {}
        for name in cls.stack.start_order():
            command = cls.stack.commands[name]
            image = cls.stack.compose["services"][name]["image"]
            if podman(*PODMAN, "image", "exists", image, check=False).returncode != 0:
                print(f"{name}: no image {image}, not started")
                continue
            rewrite = host_run.Rewriter(cls.stack.addresses(name))
            flags, copies = [], {}
            for i, mount in enumerate(command.mounts):
                if mount.in_image:
                    continue
                if mount.scratch:
                    flags += ["--tmpfs", f"{mount.target}:U"]
                elif mount.secret:
                    flags += ["-v", f"{mount.source}:{mount.target}:ro"]
                else:
                    copy = os.path.join(cls.dir.name, f"{name}-{i}")
                    with open(mount.source) as src, open(copy, "w") as dst:
                        dst.write(rewrite(src.read()))
                    os.chmod(copy, 0o644)
                    copies[mount.target] = copy
                    flags += ["-v", f"{copy}:{mount.target}:ro"]
            flags += [f"--env={k}={rewrite(v)}" for k, v in command.env.items()]
            argv = cls.stack.own_flags(name, [rewrite(a) for a in command.argv])
            container = f"microdex-stack-{name}-{uuid.uuid4().hex[:6]}"
            cls.names[name] = container
            podman(*RUN, "-d", "--name", container, "--network=host", *flags, image, *argv[1:])
            cls.wait_serving(name, container, argv, copies)

    @classmethod
    def wait_serving(cls, name, container, argv, copies):
        if name == "redis":
            wait_until(lambda: cls.stack.redis("PING") == "PONG", "Redis answering PING")
        elif "--config" in argv:
            # The image's HEALTHCHECK asks the health port of the image's own config;
            # here the port is mapped, so the probe runs from the host.
            with open(copies[argv[argv.index("--config") + 1]]) as f:
                health = json.load(f)["health_listen"]
            server = os.path.join(BUILD_DIR, "server", "microdex-server")
            wait_until(lambda: podman(server, "--health-check", health, check=False).returncode == 0,
                       f"{name} SERVING on {health}")
        elif podman(*PODMAN, "image", "inspect", "--format", "{{json .Config.Healthcheck}}",
                    f"{cls.stack.compose['services'][name]['image']}").stdout.strip() not in ("null", ""):
            wait_until(lambda: podman(*PODMAN, "healthcheck", "run", container, check=False).returncode == 0,
                       f"{name}'s HEALTHCHECK")

    @classmethod
    def tearDownClass(cls):
        for container in cls.names.values():
            podman(*PODMAN, "rm", "-f", "-t", "0", container, check=False)
        cls.dir.cleanup()

    def test_plans_on_both_replicas_executes_on_the_device_and_stops(self):
        cli = os.path.join(BUILD_DIR, "client", "microdex")
        out = self.dir.name
        a = self.stack.client(cli, "server-a", "plan", tempfile.mkdtemp(dir=out))
        self.assertEqual(a.returncode, 0, a.stdout)
        wait_until(lambda: self.stack.redis("DBSIZE") not in ("0", ""), "server-a's maps in Redis")
        b = self.stack.client(cli, "server-b", "plan", tempfile.mkdtemp(dir=out))
        self.assertEqual(b.returncode, 0, b.stdout)
        cost = re.compile(r"cost[^\n]*")
        self.assertTrue(cost.findall(a.stdout))
        self.assertEqual(cost.findall(a.stdout), cost.findall(b.stdout))
        execute = self.stack.client(cli, "server-a", "execute", out)
        self.assertEqual(execute.returncode, 0, execute.stdout)
        for name in reversed(list(self.names)):
            podman(*PODMAN, "stop", "-t", "30", self.names[name])
            code = podman(*PODMAN, "inspect", "--format", "{{.State.ExitCode}}", self.names[name]).stdout.strip()
            self.assertEqual(code, "0", podman(*PODMAN, "logs", self.names[name]).stdout)


if __name__ == "__main__":
    BUILD_DIR = sys.argv[1]
    reason = skip_reason()
    if reason:
        print(f"SKIPPED: {reason}")
        sys.exit(77)
    unittest.main(argv=[sys.argv[0]], verbosity=2)
