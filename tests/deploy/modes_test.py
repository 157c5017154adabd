"""The deployment modes of the shipped binaries: --check-config of microdex-server,
microdex-device and `microdex experiment` (flags and config parsed, files checked,
nothing started), microdex-server --health-check ADDR against a real server, the
plaintext health-only port (--health-listen) and --expose-metrics. Usage:
modes_test.py SERVER DEVICE CLI DDS_CONFIG"""

import json
import os
import socket
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import stack_processes  # noqa: E402

SERVER = DEVICE = CLI = DDS_CONFIG = None


def run(argv, env=None):
    result = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120,
                            env={**os.environ, **(env or {})})
    return result.returncode, result.stdout


def closed_port():
    """A loopback port that nothing listens on (bound, then released)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class ServerCheckConfigTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.tokens = os.path.join(self.dir.name, "tokens")
        with open(self.tokens, "w") as f:
            f.write("secret-token\n")

    def tearDown(self):
        self.dir.cleanup()

    def config(self, **keys):
        path = os.path.join(self.dir.name, "server.json")
        with open(path, "w") as f:
            json.dump(keys, f)
        return path

    def test_a_good_config_passes_and_starts_nothing(self):
        ready = os.path.join(self.dir.name, "ready")
        code, out = run([SERVER, "--config", self.config(tokens_file=self.tokens), "--ready-file", ready,
                         "--listen", "127.0.0.1:0", "--check-config"])
        self.assertEqual(code, 0, out)
        self.assertIn("config OK", out)
        self.assertNotIn("serving", out)
        self.assertFalse(os.path.exists(ready))  # never got as far as serving

    def test_a_missing_file_fails_naming_it(self):
        missing = os.path.join(self.dir.name, "no-such-tokens")
        code, out = run([SERVER, "--tokens-file", missing, "--check-config"])
        self.assertEqual(code, 2, out)
        self.assertIn(f"tokens file '{missing}' does not exist", out)

    def test_secrets_later_skips_only_the_secret_files(self):
        missing = os.path.join(self.dir.name, "later")
        code, out = run([SERVER, "--tokens-file", missing, "--tls-cert", missing, "--tls-key", missing,
                         "--redis", "127.0.0.1:6379", "--redis-password-file", missing,
                         "--check-config=secrets-later"])
        self.assertEqual(code, 0, out)
        self.assertIn("secret files not checked", out)
        code, out = run([SERVER, "--precompute", missing, "--check-config=secrets-later"])
        self.assertEqual(code, 2, out)
        self.assertIn(f"precompute list '{missing}' does not exist", out)

    def test_a_ready_file_in_a_missing_directory_fails(self):
        ready = os.path.join(self.dir.name, "no-dir", "ready")
        code, out = run([SERVER, "--ready-file", ready, "--check-config"])
        self.assertEqual(code, 2, out)
        self.assertIn("does not exist", out)

    def test_a_renamed_flag_or_key_fails(self):
        code, out = run([SERVER, "--listen-address", "127.0.0.1:1", "--check-config"])
        self.assertEqual(code, 2, out)
        self.assertIn("unknown flag --listen-address (did you mean --listen?)", out)
        code, out = run([SERVER, "--config", self.config(worker=2), "--check-config"])
        self.assertEqual(code, 2, out)
        self.assertIn("unknown key 'worker'", out)

    def test_validation_runs_too(self):
        code, out = run([SERVER, "--listen", "0.0.0.0:50051", "--check-config"])
        self.assertEqual(code, 2, out)
        self.assertIn("refusing to listen on non-loopback", out)

    def test_a_bad_mode_value_fails(self):
        code, out = run([SERVER, "--check-config=later"])
        self.assertEqual(code, 2, out)
        self.assertIn("'later'", out)

    def test_metrics_off_loopback_needs_expose_metrics(self):
        code, out = run([SERVER, "--metrics", "0.0.0.0:9464", "--check-config"])
        self.assertEqual(code, 2, out)
        self.assertIn("metrics endpoint", out)
        code, out = run([SERVER, "--metrics", "0.0.0.0:9464", "--expose-metrics", "yes", "--check-config"])
        self.assertEqual(code, 0, out)
        code, out = run([SERVER, "--expose-metrics", "maybe", "--check-config"])
        self.assertEqual(code, 2, out)
        self.assertIn("'maybe'", out)


class DeviceCheckConfigTest(unittest.TestCase):
    def test_a_good_config_passes(self):
        code, out = run([DEVICE, "--domain", "7", "--stage", "sim", "--check-config"],
                        {"CYCLONEDDS_URI": "file://" + DDS_CONFIG})
        self.assertEqual(code, 0, out)
        self.assertIn("config OK (DDS domain 7", out)

    def test_a_missing_cyclone_config_fails(self):
        code, out = run([DEVICE, "--domain", "7", "--check-config"], {"CYCLONEDDS_URI": "file:///no/such.xml"})
        self.assertEqual(code, 2, out)
        self.assertIn("'/no/such.xml' does not exist", out)

    def test_a_missing_object_file_fails(self):
        code, out = run([DEVICE, "--domain", "7", "--object", "/no/such-object.json", "--check-config"],
                        {"CYCLONEDDS_URI": "file://" + DDS_CONFIG})
        self.assertEqual(code, 2, out)
        self.assertIn("/no/such-object.json", out)

    def test_a_renamed_flag_fails(self):
        code, out = run([DEVICE, "--domain-id", "7", "--check-config"])
        self.assertEqual(code, 2, out)
        self.assertIn("unknown flag --domain-id (did you mean --domain?)", out)


class ExperimentCheckConfigTest(unittest.TestCase):
    def test_a_shard_passes_without_running(self):
        with tempfile.TemporaryDirectory() as out_dir:
            code, out = run([CLI, "experiment", "--trials", "50", "--shard", "2/4", "--out", out_dir,
                             "--check-config"])
            self.assertEqual(code, 0, out)
            self.assertIn("config OK (2 objects, shard 2/4)", out)
            self.assertEqual(os.listdir(out_dir), [])

    def test_bad_flags_fail(self):
        code, out = run([CLI, "experiment", "--shard", "4/4", "--check-config"])
        self.assertEqual(code, 2, out)
        code, out = run([CLI, "experiment", "--token-file", "/no/token", "--check-config"])
        self.assertEqual(code, 2, out)
        self.assertIn("/no/token", out)
        code, out = run([CLI, "experiment", "--token-file", "/no/token", "--check-config=secrets-later"])
        self.assertEqual(code, 0, out)

    def test_merge_checks_its_flags(self):
        code, out = run([CLI, "experiment", "merge", "--out", "/tmp", "a.json", "b.json", "--check-config"])
        self.assertEqual(code, 0, out)
        self.assertIn("2 shard files", out)
        code, out = run([CLI, "experiment", "merge", "--check-config"])
        self.assertEqual(code, 2, out)


class HealthCheckTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.server = stack_processes.Process(
            "server", [SERVER, "--listen", "127.0.0.1:0", "--metrics", "off", "--health-listen", "127.0.0.1:0",
                       "--cache-dir", os.path.join(cls.dir.name, "cache")],
            cls.dir.name, ready_flag="--ready-file")
        ready = cls.server.wait_ready()
        cls.grpc, cls.health = ready["grpc"], ready["health"]

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()
        cls.dir.cleanup()

    def test_serving_server_exits_0(self):
        for port in (self.grpc, self.health):
            code, out = run([SERVER, "--health-check", f"127.0.0.1:{port}"])
            self.assertEqual(code, 0, out)
            self.assertIn("SERVING", out)
        code, out = run([SERVER, "--health-check", f"127.0.0.1:{self.health}", "--service", "microdex.v1.Planner"])
        self.assertEqual(code, 0, out)

    def test_nothing_listening_exits_1(self):
        code, out = run([SERVER, "--health-check", f"127.0.0.1:{closed_port()}"])
        self.assertEqual(code, 1, out)
        self.assertIn("UNREACHABLE", out)

    def test_an_unknown_service_exits_1(self):
        code, out = run([SERVER, "--health-check", f"127.0.0.1:{self.health}", "--service", "no.Such"])
        self.assertEqual(code, 1, out)

    def test_the_health_port_serves_nothing_else(self):
        # The CLI's plan through the health-only port: the Planner is not there.
        code, out = run([CLI, "plan", "--server", f"127.0.0.1:{self.health}", "--out", self.dir.name])
        self.assertNotEqual(code, 0, out)
        self.assertIn("UNIMPLEMENTED", out.upper())

    def test_check_config_of_a_health_check_connects_nowhere(self):
        code, out = run([SERVER, "--health-check", f"127.0.0.1:{closed_port()}", "--check-config"])
        self.assertEqual(code, 0, out)
        code, out = run([SERVER, "--health-check", "127.0.0.1:1", "--ca-file", "/no/ca.crt", "--check-config"])
        self.assertEqual(code, 2, out)
        self.assertIn("/no/ca.crt", out)
        code, out = run([SERVER, "--health-check", "127.0.0.1:1", "--timeout", "3"])
        self.assertEqual(code, 2, out)


if __name__ == "__main__":
    SERVER, DEVICE, CLI, DDS_CONFIG = sys.argv[1:5]
    unittest.main(argv=[sys.argv[0]], verbosity=2)
