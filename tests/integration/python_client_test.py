#!/usr/bin/python3
"""The Python package `microdex` against a real microdex-server on 127.0.0.1 (port 0):
health, server info, a plan (plan() returns the Plan, status_name works on it), the
example examples/plan_rotation.py run as the README shows it, an invalid parameter
with its reason.

    python_client_test.py SERVER_BINARY PACKAGE_DIR SOURCE_DIR

PACKAGE_DIR is the package as the build assembles it (<build>/client/python/package),
the same files that scripts/install.sh installs.
"""

import os
import subprocess
import sys
import tempfile
import time
import unittest

SERVER, PACKAGE, SOURCE = sys.argv[1:4]
sys.path.insert(0, PACKAGE)

import microdex  # noqa: E402


class PythonClientTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        ready = os.path.join(cls.dir.name, "ready")
        cls.log = open(os.path.join(cls.dir.name, "server.log"), "w")
        cls.server = subprocess.Popen(
            [SERVER, "--listen", "127.0.0.1:0", "--metrics", "off", "--cache-dir",
             os.path.join(cls.dir.name, "cache"), "--ready-file", ready],
            stdout=cls.log, stderr=subprocess.STDOUT)
        deadline = time.time() + 60
        while not os.path.exists(ready):
            if cls.server.poll() is not None or time.time() > deadline:
                raise RuntimeError("server did not start")
            time.sleep(0.05)
        port = open(ready).read().split()[0].split("=")[1]
        cls.address = "127.0.0.1:" + port
        cls.client = microdex.Client(cls.address)

    @classmethod
    def tearDownClass(cls):
        cls.server.terminate()
        cls.server.wait(timeout=30)
        cls.log.close()
        cls.dir.cleanup()

    def test_health_answers_serving(self):
        self.assertTrue(self.client.serving())

    def test_server_info_names_the_model(self):
        info = self.client.server_info()
        self.assertEqual(info.model_version, "microdex-model-1")
        self.assertIn("polygon", info.builtin_objects)

    def run_example(self, *args):
        # As written in its docstring, from the repository root; the package comes from
        # PYTHONPATH here, from the install directory after scripts/install.sh.
        return subprocess.run(
            ["/usr/bin/python3", "examples/plan_rotation.py", "--server", self.address] + list(args),
            cwd=SOURCE, env=dict(os.environ, PYTHONPATH=PACKAGE), capture_output=True,
            text=True, timeout=300)

    def test_example_plans_and_plots(self):
        svg = os.path.join(self.dir.name, "plan.svg")
        done = self.run_example("--object", "builtin:polygon", "--rotate", "206", "--svg", svg)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("builtin:polygon: found", done.stdout)
        self.assertIn("requested 206.00", done.stdout)
        with open(svg) as f:
            self.assertIn("<polyline", f.read())

    def test_example_takes_an_object_file(self):
        triangle = os.path.join(self.dir.name, "triangle.json")
        with open(triangle, "w") as f:
            f.write('{"kind": "polygon", "vertices_um": [[0, 0], [60, 0], [30, 51.96]]}')
        done = self.run_example("--object", triangle, "--svg", os.path.join(self.dir.name, "t.svg"))
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn(": found", done.stdout)

    def test_example_help_is_complete(self):
        done = self.run_example("--help")
        self.assertEqual(done.returncode, 0, done.stderr)
        for flag in ("--server", "--object", "--rotate", "--svg", "--token-file", "--ca-file"):
            self.assertIn(flag, done.stdout)
        self.assertIn("invalid start (as `microdex plan`)", done.stdout)

    def test_plan_returns_the_plan(self):
        plan = self.client.plan(builtin="polygon", rotate=90)
        self.assertEqual(microdex.status_name(plan), "found")
        self.assertAlmostEqual(plan.rotation_deg_requested, 90.0)
        self.assertGreater(len(plan.steps), 1)
        reply = self.client.plan_reply(builtin="polygon", rotate=90)
        self.assertEqual(microdex.status_name(reply), "found")
        self.assertIn(reply.cache_tier, ("memory", "disk", "shared", "computed", "coalesced"))

    def test_no_path_status_name(self):
        # Two non-sticky fingers on a triangle: no equilibrium pair (contacts on two sides
        # have normals 120 degrees apart, beyond two friction cones of 16.7), no plan.
        plan = self.client.plan(
            shape=microdex.make_shape("triangle", "polygon", [(0, 0), (60, 0), (30, 51.96)]),
            params={"fingers": 2, "pull_off_uN": 0, "step_um": 2})
        self.assertEqual(microdex.status_name(plan), "no_path")

    def test_reflection_lists_the_planner(self):
        # ServerReflectionRequest{list_services: ""} (field 7), spoken without stubs.
        call = self.client.channel.stream_stream(
            "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo",
            request_serializer=lambda data: data, response_deserializer=lambda data: data)
        replies = list(call(iter([b"\x3a\x00"]), timeout=10))
        self.assertEqual(len(replies), 1)
        self.assertIn(b"microdex.v1.Planner", replies[0])

    def test_bad_parameter_is_rejected_with_reason(self):
        with self.assertRaises(microdex.PlanRejected) as caught:
            self.client.plan(builtin="polygon", params={"mu": -0.5})
        self.assertIn("mu", str(caught.exception))
        self.assertIn("-0.5", str(caught.exception))

if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
