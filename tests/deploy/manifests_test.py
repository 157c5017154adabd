"""The honesty test of deploy/: every command line of every Kubernetes manifest, the
compose file, the systemd units and the Containerfile runs against the shipped
binaries with --check-config=secrets-later (flags and config parsed, the files they
name checked, nothing started), so that a renamed flag or a missing file breaks the
build. Usage: manifests_test.py SERVER DEVICE CLI [DASHBOARD]"""

import copy
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import deploy_files  # noqa: E402
import host_run  # noqa: E402
import stack_processes  # noqa: E402

BINARIES = {}


class ManifestsTest(unittest.TestCase):
    def check_all(self, commands):
        """Runs every microdex command of `commands`; the ones not run, with why."""
        skipped = []
        with tempfile.TemporaryDirectory() as root:
            for i, command in enumerate(commands):
                name = os.path.basename(command.argv[0])
                if name not in host_run.MICRODEX_BINARIES:
                    skipped.append(f"{command.where}: '{name}' is not a microdex binary")
                    continue
                if not BINARIES.get(name):
                    skipped.append(f"{command.where}: {name} is not in this build")
                    continue
                with self.subTest(command.where):
                    code, output = host_run.run_check_config(command, BINARIES, os.path.join(root, str(i)))
                    self.assertEqual(code, 0, f"{command.where}: {command.argv}\n{output}")
                    self.assertIn("config OK", output, command.where)
        return skipped

    def test_every_command_line_passes_check_config(self):
        commands = deploy_files.all_commands()
        checked_files = {c.where.split(":")[0] for c in commands}
        # Every file that runs something is read (a reader that missed one would pass).
        for name, docs in deploy_files.k8s_documents().items():
            if any(d.get("kind") in ("Deployment", "StatefulSet", "Job") for d in docs):
                self.assertIn(f"k8s/{name}", checked_files)
        for name in os.listdir(os.path.join(deploy_files.DEPLOY, "systemd")):
            self.assertIn(f"systemd/{name}", checked_files)
        self.assertIn("compose.yaml", checked_files)
        skipped = self.check_all(commands)
        ran = len(commands) - len(skipped)
        print(f"checked {ran} command lines; not run:\n  " + "\n  ".join(skipped))
        self.assertGreaterEqual(ran, 20)

    def test_a_renamed_flag_fails(self):
        docs = deploy_files.k8s_documents()
        job = next(d for d in docs["study-job.yaml"] if d["kind"] == "Job")
        container = job["spec"]["template"]["spec"]["containers"][0]
        container["command"] = [("--shards" if a == "--shard" else a) for a in container["command"]]
        commands = [c for c in deploy_files.k8s_commands({"study-job.yaml": [job]}) if "index 1" in c.where]
        with tempfile.TemporaryDirectory() as root:
            code, output = host_run.run_check_config(commands[0], BINARIES, root)
        self.assertEqual(code, 2, output)
        self.assertIn("--shards", output)

    def test_the_dashboard_off_loopback_without_tls_fails(self):
        compose = copy.deepcopy(deploy_files.compose_file())
        command = compose["services"]["dashboard"]["command"]
        for flag in ("--tls-cert", "--tls-key"):
            i = command.index(flag)
            del command[i:i + 2]
        commands = [c for c in deploy_files.compose_commands(compose) if c.where.endswith("service dashboard")]
        with tempfile.TemporaryDirectory() as root:
            code, output = host_run.run_check_config(commands[0], BINARIES, root)
        self.assertEqual(code, 2, output)
        self.assertIn("refusing to serve on non-loopback address", output)

    def test_a_config_naming_a_missing_file_fails(self):
        docs = copy.deepcopy(deploy_files.k8s_documents())
        config_map = next(d for d in docs["precompute-job.yaml"] if d["kind"] == "ConfigMap")
        config_map["data"] = {"other.json": "[]"}  # the list the Job names is gone
        commands = [c for c in deploy_files.k8s_commands({"precompute-job.yaml": docs["precompute-job.yaml"]})
                    if "index 0" in c.where]
        with tempfile.TemporaryDirectory() as root:
            code, output = host_run.run_check_config(commands[0], BINARIES, root)
        self.assertNotEqual(code, 0, output)
        self.assertIn("precompute list", output)
        self.assertIn("does not exist", output)

    def test_a_bad_value_in_a_configmap_fails(self):
        docs = copy.deepcopy(deploy_files.k8s_documents())
        config_map = next(d for d in docs["server-config.yaml"] if d["kind"] == "ConfigMap")
        config_map["data"]["server.json"] = config_map["data"]["server.json"].replace(
            '"expose_metrics": "yes"', '"expose_metrics": "no"')
        commands = [c for c in deploy_files.k8s_commands(docs) if "Deployment" in c.where]
        with tempfile.TemporaryDirectory() as root:
            code, output = host_run.run_check_config(commands[0], BINARIES, root)
        self.assertEqual(code, 2, output)
        self.assertIn("metrics endpoint", output)

    def test_units_pass_systemd_analyze_verify(self):
        """Unknown keys and bad values of the hardening options (which systemd would
        ignore with a warning) fail; ExecStart points to this build's binaries."""
        analyze = shutil.which("systemd-analyze")
        if analyze is None:
            self.skipTest("systemd-analyze is not installed")
        folder = os.path.join(deploy_files.DEPLOY, "systemd")
        with tempfile.TemporaryDirectory() as root:
            for name in sorted(os.listdir(folder)):
                with open(os.path.join(folder, name)) as f:
                    text = f.read()
                binary = re.search(r"^ExecStart=/usr/local/bin/(\S+)", text, re.M).group(1)
                if not BINARIES.get(binary):
                    print(f"systemd/{name}: not verified, {binary} is not in this build")
                    continue
                with open(os.path.join(root, name), "w") as f:
                    f.write(text.replace(f"/usr/local/bin/{binary}", os.path.abspath(BINARIES[binary])))
                result = subprocess.run([analyze, "verify", os.path.join(root, name)], stdout=subprocess.PIPE,
                                        stderr=subprocess.STDOUT, text=True, timeout=60)
                self.assertEqual((result.returncode, result.stdout), (0, ""), name)


class ManifestsAgreeTest(unittest.TestCase):
    """What the manifests say of the server that --check-config cannot see."""

    def test_ports_of_the_deployment_are_the_configs(self):
        docs = deploy_files.k8s_documents()
        config = json.loads(docs["server-config.yaml"][0]["data"]["server.json"])
        deployment = docs["server-deployment.yaml"][0]["spec"]["template"]
        ports = {p["name"]: p["containerPort"] for p in deployment["spec"]["containers"][0]["ports"]}
        self.assertEqual(ports["grpc"], int(config["listen"].rsplit(":", 1)[1]))
        self.assertEqual(ports["metrics"], int(config["metrics"].rsplit(":", 1)[1]))
        self.assertEqual(deployment["metadata"]["annotations"]["prometheus.io/port"], str(ports["metrics"]))
        for probe in ("startupProbe", "readinessProbe", "livenessProbe"):
            command = deployment["spec"]["containers"][0][probe]["exec"]["command"]
            self.assertEqual(command[command.index("--health-check") + 1], config["health_listen"])

    def test_the_autoscaler_metric_is_exported(self):
        hpa = deploy_files.k8s_documents()["server-hpa.yaml"][0]
        names = [m["pods"]["metric"]["name"] for m in hpa["spec"]["metrics"] if m["type"] == "Pods"]
        self.assertTrue(names)
        with tempfile.TemporaryDirectory() as root:
            server = stack_processes.Process(
                "server", [BINARIES["microdex-server"], "--listen", "127.0.0.1:0", "--metrics", "127.0.0.1:0",
                           "--cache-dir", os.path.join(root, "cache")], root, ready_flag="--ready-file")
            try:
                port = server.wait_ready()["metrics"]
                text = urllib.request.urlopen(f"http://127.0.0.1:{port}/metrics", timeout=30).read().decode()
            finally:
                server.stop()
        for name in names:
            self.assertRegex(text, re.compile(rf"^{re.escape(name)}(\{{| )", re.M), f"{name} is not exported")


if __name__ == "__main__":
    names = ("microdex-server", "microdex-device", "microdex", "microdex-dashboard")
    for name, path in zip(names, sys.argv[1:]):
        BINARIES[name] = path if path and os.path.exists(path) else None
    unittest.main(argv=[sys.argv[0]], verbosity=2)
