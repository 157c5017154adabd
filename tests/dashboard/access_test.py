"""The dashboard's access rules with the real binaries on 127.0.0.1: over HTTPS (the
test CA and certificate of deploy/make-test-certs.sh) it serves the page and the API
to a viewer with a token, refuses one without (401), is not readable as plain HTTP
and is not trusted without the CA; a non-loopback --http is refused without both TLS
and a viewers' tokens file, and accepted with both (by --check-config only: tests
never listen off loopback). Usage: access_test.py REPO BUILD_DIR"""

import json
import os
import ssl
import subprocess
import sys
import tempfile
import unittest
import urllib.error
import urllib.request

REPO, BUILD = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(REPO, "tests", "deploy"))
import stack_processes  # noqa: E402

SERVER = os.path.join(BUILD, "server", "microdex-server")
DASHBOARD = os.path.join(BUILD, "client", "dashboard", "microdex-dashboard")


class HttpsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        root = cls.dir.name
        cls.secrets = os.path.join(root, "secrets")
        subprocess.run(["bash", os.path.join(REPO, "deploy", "make-test-certs.sh"), cls.secrets], check=True,
                       stdout=subprocess.DEVNULL)
        secret = lambda name: os.path.join(cls.secrets, name)  # noqa: E731
        with open(secret("token")) as f:
            cls.token = f.read().strip()
        cls.server = stack_processes.Process(
            "server", [SERVER, "--listen", "127.0.0.1:0", "--metrics", "off", "--cache-dir",
                       os.path.join(root, "cache")], root, ready_flag="--ready-file")
        grpc = cls.server.wait_ready()["grpc"]
        cls.dashboard = stack_processes.Process(
            "dashboard", [DASHBOARD, "--server", f"127.0.0.1:{grpc}", "--http", "127.0.0.1:0",
                          "--tls-cert", secret("server.crt"), "--tls-key", secret("server.key"),
                          "--tokens-file", secret("tokens")], root, ready_flag="--ready-file")
        cls.port = cls.dashboard.wait_ready()["http"]
        cls.tls = ssl.create_default_context(cafile=secret("ca.crt"))

    @classmethod
    def tearDownClass(cls):
        for process in (cls.dashboard, cls.server):
            process.stop()
        cls.dir.cleanup()

    def get(self, path, token=None, context=None):
        headers = {"Authorization": f"Bearer {token}"} if token else {}
        request = urllib.request.Request(f"https://localhost:{self.port}{path}", headers=headers)
        return urllib.request.urlopen(request, context=context or self.tls, timeout=60)

    def test_the_page_and_the_api_over_https_with_a_token(self):
        with self.get("/") as reply:
            self.assertEqual(reply.status, 200)
            self.assertIn("microdex", reply.read().decode())
        with self.get("/api/overview", token=self.token) as reply:
            overview = json.load(reply)
        self.assertEqual(overview["health"], "SERVING", overview)
        self.assertNotIn("error", overview["load"], overview)

    def test_the_api_without_or_with_a_wrong_token_is_refused(self):
        for token in (None, "not-" + self.token):
            with self.assertRaises(urllib.error.HTTPError) as refused:
                self.get("/api/overview", token=token)
            self.assertEqual(refused.exception.code, 401)
            self.assertIn("bearer token", refused.exception.read().decode())

    def test_plain_http_gets_no_page(self):
        with self.assertRaises(Exception) as failed:
            urllib.request.urlopen(f"http://127.0.0.1:{self.port}/", timeout=30).read()
        self.assertNotIsInstance(failed.exception, urllib.error.HTTPError)  # no HTTP answer at all

    def test_a_client_without_the_ca_does_not_trust_it(self):
        with self.assertRaises(urllib.error.URLError) as failed:
            self.get("/", context=ssl.create_default_context())
        self.assertIsInstance(failed.exception.reason, ssl.SSLCertVerificationError)


class NonLoopbackTest(unittest.TestCase):
    def run_dashboard(self, *flags):
        result = subprocess.run([DASHBOARD, "--server", "127.0.0.1:1"] + list(flags), stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, timeout=60)
        return result.returncode, result.stdout

    def test_refused_without_tls_and_tokens(self):
        with tempfile.TemporaryDirectory() as root:
            files = {}
            for name in ("cert", "key", "tokens"):
                files[name] = os.path.join(root, name)
                open(files[name], "w").close()
            tls = ["--tls-cert", files["cert"], "--tls-key", files["key"]]
            tokens = ["--tokens-file", files["tokens"]]
            for address in ("0.0.0.0:0", "[::]:0", "192.0.2.7:8080", "lab.example:8080"):
                for flags in ([], tls, tokens):
                    # A real start, not --check-config: it must refuse before listening.
                    code, output = self.run_dashboard("--http", address, *flags)
                    self.assertEqual(code, 2, (address, flags, output))
                    self.assertIn(f"refusing to serve on non-loopback address '{address}'", output)
                code, output = self.run_dashboard("--http", address, *tls, *tokens, "--check-config")
                self.assertEqual(code, 0, (address, output))
                self.assertIn("config OK", output)

    def test_loopback_names_need_neither(self):
        for address in ("127.0.0.1:0", "localhost:0", "[::1]:0", "127.0.0.2:0"):
            code, output = self.run_dashboard("--http", address, "--check-config")
            self.assertEqual(code, 0, (address, output))


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
