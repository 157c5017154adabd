#!/usr/bin/python3
"""The Python client against a real microdex-server on 127.0.0.1 (port 0): health,
server info, a plan and its SVG plot through client/python/plan_example.py, an
INVALID_ARGUMENT with its reason.

    python_client_test.py SERVER_BINARY STUBS_DIR CLIENT_DIR
"""

import os
import subprocess
import sys
import tempfile
import time
import unittest

SERVER, STUBS, CLIENT_DIR = sys.argv[1:4]
os.environ["MICRODEX_PYTHON_STUBS"] = STUBS
sys.path.insert(0, CLIENT_DIR)

import grpc  # noqa: E402

import microdex_client as mc  # noqa: E402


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
        cls.client = mc.Client(cls.address)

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

    def test_example_plans_and_plots(self):
        svg = os.path.join(self.dir.name, "plan.svg")
        done = subprocess.run(
            [sys.executable, os.path.join(CLIENT_DIR, "plan_example.py"), "--server", self.address,
             "--object", "polygon", "--svg", svg],
            capture_output=True, text=True, timeout=300)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("polygon: found", done.stdout)
        with open(svg) as f:
            self.assertIn("<polyline", f.read())

    def test_reflection_lists_the_planner(self):
        # ServerReflectionRequest{list_services: ""} (field 7), spoken without stubs.
        call = self.client.channel.stream_stream(
            "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo",
            request_serializer=lambda data: data, response_deserializer=lambda data: data)
        replies = list(call(iter([b"\x3a\x00"]), timeout=10))
        self.assertEqual(len(replies), 1)
        self.assertIn(b"microdex.v1.Planner", replies[0])

    def test_bad_parameter_is_invalid_argument_with_reason(self):
        with self.assertRaises(grpc.RpcError) as caught:
            self.client.plan(builtin="polygon", params={"mu": -0.5})
        self.assertEqual(caught.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)
        self.assertIn("mu", caught.exception.details())
        self.assertIn("-0.5", caught.exception.details())


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
