#!/usr/bin/python3
"""The dashboard in a real browser: scripts/lab.sh starts the real microdex-device
(simulated stage over Cyclone DDS on loopback, a domain of this test's own), the real
microdex-server (requiring a bearer token) and the real microdex-dashboard; headless
Chromium sessions (Selenium, chromium-driver) use the pages, and the real `microdex`
CLI gives the numbers they must show. Screenshots of every page go to SHOTS_DIR.

    dashboard_browser_test.py REPO BUILD_DIR SHOTS_DIR [UNITTEST ARGS]
"""

import json
import os
import re
import shutil
import struct
import zlib
import signal
import subprocess
import sys
import tempfile
import time
import unittest
import urllib.error
import urllib.request

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.common.exceptions import StaleElementReferenceException
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select, WebDriverWait

REPO, BUILD, SHOTS = sys.argv[1:4]
CLI = os.path.join(BUILD, "client", "microdex")
TOKEN = "lab-token-" + str(os.getpid())
LONG = 240  # seconds: generous, for a loaded 2-core machine

# The study both the page and the CLI run.
STUDY = {"rotations": "45,90", "trials": "4", "seed": "7"}


def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--window-size=1400,1100", "--no-proxy-server", "--disable-extensions",
                     "--disable-background-networking", "--disable-component-update",
                     "--disable-sync", "--no-first-run", "--disable-default-apps"):
        options.add_argument(argument)
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)


def wait(driver, condition, timeout=LONG):
    return WebDriverWait(driver, timeout, poll_frequency=0.1).until(lambda d: condition(d))


def open_job_from_list(driver, job_id):
    """Clicks the job's row in the list of jobs (refreshing it); whether it is open.
    The list is redrawn as jobs change, so a row found may be gone when clicked."""
    try:
        driver.find_element(By.ID, "jobs-refresh").click()
        rows = driver.find_elements(By.CSS_SELECTOR, "#jobs-table tr[data-id='%s']" % job_id)
        if rows:
            rows[0].click()
    except StaleElementReferenceException:
        return False
    return driver.find_element(By.ID, "job-id").text == job_id


def write_png(path, width, height, inside):
    """A gray PNG (8 bits, no filter): white where inside(x, y), black elsewhere."""
    rows = b"".join(b"\x00" + bytes(255 if inside(x, y) else 0 for x in range(width)) for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def triangle_png(path):
    """A 120 x 100 image of a white right triangle on black (at 0.5 um per pixel, 40 x 30 um)."""
    write_png(path, 120, 100, lambda x, y: x >= 20 and 20 <= y <= 80 and (x - 20) * 60 <= (80 - y) * 80)


def bad_object_json(path):
    """An object file cut off in the middle of its points."""
    with open(path, "w") as f:
        f.write('{"name": "bad", "points_um": [[0, 0], [1')


def fmt_g(x):
    """A number as JavaScript's String() writes it (an integral double without ".0")."""
    return "%d" % x if float(x).is_integer() else repr(float(x))


def squeeze(text):
    return re.sub(r"\s+", "", text)


def page_rows(driver, table_id):
    """The rows of a table on the page, each as its cells' text joined without spaces."""
    rows = driver.find_elements(By.CSS_SELECTOR, "#%s tr" % table_id)
    return [squeeze("".join(c.text for c in row.find_elements(By.TAG_NAME, "td"))) for row in rows
            if row.find_elements(By.TAG_NAME, "td")]


def cli_tables(stdout):
    """The results and paired rows that `microdex experiment` printed, squeezed."""
    lines = stdout.splitlines()
    results, paired = [], []
    section = None
    for line in lines:
        if line.startswith("object") and "condition" in line:
            section = results
            continue
        if line.startswith("paired over"):
            section = None
            continue
        if line.startswith("object") and "pairs" in line:
            section = paired
            continue
        if not line.strip() or line.startswith("wall time"):
            section = None
            continue
        if section is not None:
            section.append(squeeze(line))
    return results, paired


class DashboardTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.tokens = os.path.join(cls.tmp.name, "tokens")
        with open(cls.tokens, "w") as f:
            f.write(TOKEN + "\n")
        ready = os.path.join(cls.tmp.name, "lab.ready")
        domain = 1 + os.getpid() % 230
        env = dict(os.environ, MICRODEX_LAB_READY_FILE=ready)
        cls.lab_log = open(os.path.join(cls.tmp.name, "lab.out"), "w")
        cls.lab = subprocess.Popen(
            ["bash", os.path.join(REPO, "scripts", "lab.sh"), "--build", BUILD, "--dir",
             os.path.join(cls.tmp.name, "lab"), "--http-port", "0", "--tokens-file", cls.tokens,
             "--domain", str(domain)], stdout=cls.lab_log, stderr=subprocess.STDOUT, env=env)
        deadline = time.time() + LONG
        while not os.path.exists(ready):
            if cls.lab.poll() is not None or time.time() > deadline:
                raise RuntimeError("the lab did not start: " + open(cls.lab_log.name).read())
            time.sleep(0.1)
        with open(ready) as f:
            fields = dict(item.split("=", 1) for item in f.read().split())
        cls.url, cls.server = fields["url"], fields["server"]
        cls.drivers = []
        os.makedirs(SHOTS, exist_ok=True)

    @classmethod
    def tearDownClass(cls):
        for driver in cls.drivers:
            driver.quit()
        cls.lab.send_signal(signal.SIGTERM)
        cls.lab.wait(timeout=60)
        cls.lab_log.close()
        cls.tmp.cleanup()

    def open(self, page):
        driver = browser()
        self.drivers.append(driver)
        driver.get(self.url + "#" + page)
        wait(driver, lambda d: d.execute_script("return document.body.dataset.page") == page)
        return driver

    def set_token(self, driver):
        driver.find_element(By.ID, "token").send_keys(TOKEN)
        driver.find_element(By.CSS_SELECTOR, "#token-form button").click()
        wait(driver, lambda d: "token set" in d.find_element(By.ID, "token-state").text)

    def cli(self, *args, check=True):
        run = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=LONG, cwd=self.tmp.name)
        if check:
            self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
        return run

    def shot(self, driver, name):
        driver.save_screenshot(os.path.join(SHOTS, name + ".png"))

    def fill_study(self, driver):
        Select(driver.find_element(By.ID, "study-object")).select_by_value("builtin:polygon")
        for field, value in (("study-rotations", STUDY["rotations"]), ("study-trials", STUDY["trials"]),
                             ("study-seed", STUDY["seed"])):
            element = driver.find_element(By.ID, field)
            element.clear()
            element.send_keys(value)

    def test_1_control_actions_without_a_token_are_refused(self):
        driver = self.open("studies")
        self.fill_study(driver)
        driver.find_element(By.ID, "study-start").click()
        error = wait(driver, lambda d: d.find_element(By.ID, "study-error").text)
        self.assertIn("missing bearer token", error)
        driver.get(self.url + "#stage")
        driver.find_element(By.ID, "estop-release").click()
        error = wait(driver, lambda d: d.find_element(By.ID, "stage-error").text)
        self.assertIn("bearer token", error)

    def test_2_two_viewers_follow_a_study_and_a_third_opens_it_later(self):
        first = self.open("studies")
        second = self.open("studies")
        self.set_token(first)
        self.fill_study(first)
        first.find_element(By.ID, "study-start").click()
        job_id = wait(first, lambda d: d.find_element(By.ID, "job-id").text)
        # The second viewer opens the running job from the list of jobs.
        wait(second, lambda d: open_job_from_list(d, job_id))
        self.shot(first, "studies-running")
        for driver in (first, second):
            wait(driver, lambda d: d.execute_script("return document.body.dataset.jobEnded") == job_id)
            self.assertEqual(driver.find_element(By.ID, "job-state").text, "succeeded")
        # Both saw the study move: progress while it ran, and every trial as it finished.
        for driver in (first, second):
            fractions = driver.execute_script("return window.microdexJob.fractions")
            self.assertGreaterEqual(len(set(f for f in fractions if f < 1)), 2, fractions)
            trials = driver.execute_script("return [...window.microdexJob.live.values()].reduce((a, c) => a + c.n, 0)")
            self.assertEqual(trials, 2 * 2 * 4)
        self.shot(first, "studies")

        cli = self.cli("experiment", "--server", self.server, "--token-file", self.tokens,
                       "--object", "builtin:polygon", "--rotations", STUDY["rotations"],
                       "--trials", STUDY["trials"], "--seed", STUDY["seed"], "--no-images",
                       "--out", os.path.join(self.tmp.name, "cli-study"))
        results, paired = cli_tables(cli.stdout)
        self.assertEqual(len(results), 4, cli.stdout)
        for driver in (first, second):
            self.assertEqual(page_rows(driver, "results-table"), results)
            self.assertEqual(page_rows(driver, "paired-table"), paired)

        third = self.open("studies")
        wait(third, lambda d: open_job_from_list(d, job_id))
        wait(third, lambda d: d.execute_script("return document.body.dataset.jobEnded") == job_id)
        self.assertEqual(page_rows(third, "results-table"), results)
        self.assertEqual(page_rows(third, "paired-table"), paired)

    def test_2b_studies_page_runs_a_study_over_an_uploaded_object_as_the_cli_does(self):
        # An object file and a configuration (its hand) of the examples, both uploaded.
        object_file = os.path.join(REPO, "examples", "objects", "l_shape.json")
        config = os.path.join(REPO, "examples", "custom-hand.json")
        driver = self.open("studies")
        self.set_token(driver)
        Select(driver.find_element(By.ID, "study-object")).select_by_value("upload")
        driver.find_element(By.ID, "study-upload").send_keys(object_file)
        driver.find_element(By.ID, "study-config").send_keys(config)
        for field, value in (("study-rotations", "90"), ("study-trials", "3"), ("study-seed", "5")):
            element = driver.find_element(By.ID, field)
            element.clear()
            element.send_keys(value)
        driver.find_element(By.ID, "study-start").click()
        job_id = wait(driver, lambda d: d.find_element(By.ID, "job-id").text)
        wait(driver, lambda d: d.execute_script("return document.body.dataset.jobEnded") == job_id)
        self.assertEqual(driver.find_element(By.ID, "job-state").text, "succeeded",
                         driver.find_element(By.ID, "job-error").text)
        # The list of jobs names the upload as the viewer named it.
        wait(driver, lambda d: "l_shape.json" in d.find_element(By.ID, "jobs-table").text)
        cli = self.cli("experiment", "--server", self.server, "--token-file", self.tokens,
                       "--object", object_file, "--config", config, "--rotations", "90", "--trials", "3",
                       "--seed", "5", "--no-images", "--out", os.path.join(self.tmp.name, "cli-upload-study"))
        results, paired = cli_tables(cli.stdout)
        self.assertEqual(len(results), 2, cli.stdout)
        self.assertEqual(page_rows(driver, "results-table"), results)
        self.assertEqual(page_rows(driver, "paired-table"), paired)
        self.shot(driver, "studies-upload")
        self.assert_upload_error_as_the_cli(driver, "study", "experiment")
        self.shot(driver, "studies-upload-error")

    def test_3_plan_page_shows_the_clis_cost_and_an_upload_error(self):
        driver = self.open("plan")
        Select(driver.find_element(By.ID, "plan-object")).select_by_value("builtin:polygon")
        driver.find_element(By.ID, "plan-rotate").send_keys("90")
        driver.find_element(By.ID, "plan-go").click()
        cost = wait(driver, lambda d: d.find_element(By.ID, "plan-summary").get_attribute("data-cost"))
        cli = self.cli("plan", "--server", self.server, "--token-file", self.tokens,
                       "--object", "builtin:polygon", "--rotate", "90", "--no-files")
        self.assertIn("cost      %s um" % cost, cli.stdout)
        wait(driver, lambda d: d.find_element(By.CSS_SELECTOR, "#plan-storyboard svg"))
        self.shot(driver, "plan")

        self.assert_upload_error_as_the_cli(driver, "plan", "plan")
        self.assertEqual(driver.find_element(By.ID, "plan-summary").get_attribute("data-cost"), "")
        self.shot(driver, "plan-upload-error")

    def assert_upload_error_as_the_cli(self, driver, prefix, command):
        """Uploads a malformed object file on the page of picker `prefix` (and submits its
        form): the page shows the error that `microdex COMMAND --object FILE` prints."""
        bad = os.path.join(self.tmp.name, "bad-object.json")
        bad_object_json(bad)
        cli = self.cli(*([command, "--object", bad] + (["--no-files"] if command == "plan" else [])),
                       check=False)
        self.assertEqual(cli.returncode, 2, cli.stderr)
        cli_error = cli.stderr.strip().removeprefix("microdex: error: ")
        # The upload fields show once "upload" is chosen; the scale is an image's only.
        Select(driver.find_element(By.ID, prefix + "-object")).select_by_value("upload")
        driver.find_element(By.ID, prefix + "-um-per-px").clear()
        driver.find_element(By.ID, prefix + "-upload").send_keys(bad)
        driver.find_element(By.CSS_SELECTOR, "#%s-form button[type=submit]" % prefix).click()
        page_error = wait(driver, lambda d: d.find_element(By.ID, prefix + "-error").text)
        # The same message, but for where each process had the file; the page names
        # the upload as the viewer named it.
        self.assertIn("'bad-object.json'", page_error)
        strip_path = lambda text: re.sub(r"'[^']*bad-object\.json'", "'bad-object.json'", text)
        self.assertEqual(strip_path(page_error), strip_path(cli_error))

    def plan_form(self, driver, **fields):
        """Sets the plan form's text fields (id suffix -> value), the other shown ones emptied."""
        for suffix in ("rotate", "compare", "um-per-px", "step"):
            element = driver.find_element(By.ID, "plan-" + suffix)
            if not element.is_displayed():
                continue
            element.clear()
            if fields.get(suffix):
                element.send_keys(fields[suffix])

    def test_4_plan_page_shows_two_plans_side_by_side_as_the_cli_compares_them(self):
        driver = self.open("plan")
        Select(driver.find_element(By.ID, "plan-object")).select_by_value("builtin:polygon")
        # At 270 deg the non-sticky hand must re-grasp (a gaiting step) where the sticky
        # one rolls through: two different plans.
        self.plan_form(driver, rotate="270", compare="sticky,non-sticky")
        driver.find_element(By.ID, "plan-go").click()
        wait(driver, lambda d: d.find_element(By.ID, "plan-side-1-title").get_attribute("data-cost"))
        cli = self.cli("plan", "--server", self.server, "--token-file", self.tokens, "--object",
                       "builtin:polygon", "--rotate", "270", "--compare", "sticky,non-sticky", "--no-files")
        # The CLI's table (after its object line), row by row, as the page shows it.
        cli_rows = [squeeze(line) for line in cli.stdout.splitlines()[2:] if line.strip()]
        page = [squeeze("".join(c.text for c in row.find_elements(By.CSS_SELECTOR, "td")))
                for row in driver.find_elements(By.CSS_SELECTOR, "#plan-compare-table tr")[1:]]
        self.assertEqual(page, cli_rows[:len(page)], cli.stdout)
        self.assertEqual(len(page), 10)
        cost_row = next(line.split() for line in cli.stdout.splitlines() if line.startswith("cost"))
        sides = [driver.find_element(By.ID, "plan-side-%d-title" % i).get_attribute("data-cost") for i in (0, 1)]
        self.assertEqual(sides, cost_row[2:4])
        self.assertNotEqual(sides[0], sides[1])
        # The CLI's comparison figure, and each side's animation.
        self.assertIn("non-sticky", driver.find_element(By.CSS_SELECTOR, "#plan-comparison svg").get_attribute("outerHTML"))
        for i in (0, 1):
            self.assertIn("<svg", driver.find_element(By.ID, "plan-side-%d-animation" % i).get_attribute("srcdoc"))
        self.shot(driver, "plan-compare")
        driver.execute_script("document.querySelector('#plan-compared .sides').scrollIntoView()")
        self.shot(driver, "plan-compare-animations")

    def test_5_plan_page_plans_an_uploaded_image_as_the_cli_does(self):
        good = os.path.join(self.tmp.name, "triangle.png")
        triangle_png(good)
        bad = os.path.join(self.tmp.name, "blank.png")
        write_png(bad, 40, 40, lambda x, y: False)
        driver = self.open("plan")
        Select(driver.find_element(By.ID, "plan-object")).select_by_value("upload")
        driver.find_element(By.ID, "plan-upload").send_keys(good)
        self.plan_form(driver, rotate="90", **{"um-per-px": "0.5"})
        driver.find_element(By.ID, "plan-go").click()
        cost = wait(driver, lambda d: d.find_element(By.ID, "plan-summary").get_attribute("data-cost"))
        # The CLI's way: the contour of the image as an object file, then its plan.
        object_file = os.path.join(self.tmp.name, "triangle.json")
        self.cli("contour", good, "--um-per-px", "0.5", "--out", object_file)
        cli = self.cli("plan", "--server", self.server, "--token-file", self.tokens,
                       "--object", object_file, "--rotate", "90", "--no-files")
        self.assertIn("cost      %s um" % cost, cli.stdout)
        self.assertIn("triangle", driver.find_element(By.ID, "plan-summary").text)
        wait(driver, lambda d: d.find_element(By.CSS_SELECTOR, "#plan-storyboard svg"))
        self.shot(driver, "plan-image")

        cli = self.cli("contour", bad, "--um-per-px", "0.5", check=False)
        self.assertEqual(cli.returncode, 2, cli.stderr)
        driver.find_element(By.ID, "plan-upload").send_keys(bad)
        driver.find_element(By.ID, "plan-go").click()
        page_error = wait(driver, lambda d: d.find_element(By.ID, "plan-error").text)
        self.assertEqual(page_error, cli.stderr.strip().removeprefix("microdex: error: "))
        self.assertIn("uniform", page_error)
        self.assertEqual(driver.find_element(By.ID, "plan-summary").get_attribute("data-cost"), "")
        self.shot(driver, "plan-image-error")

    def test_6_maps_and_server_pages(self):
        driver = self.open("maps")
        Select(driver.find_element(By.ID, "maps-object")).select_by_value("builtin:polygon")
        driver.find_element(By.ID, "maps-go").click()
        wait(driver, lambda d: d.find_element(By.ID, "maps-m2").get_attribute("naturalWidth") not in (None, "0"))
        wait(driver, lambda d: d.find_element(By.ID, "maps-d3").get_attribute("naturalWidth") not in (None, "0"))
        self.assertIn("|M_k|", driver.find_element(By.ID, "maps-summary").text)
        self.shot(driver, "maps")
        driver.get(self.url + "#server")
        wait(driver, lambda d: "SERVING" in d.find_element(By.ID, "server-info").text)
        wait(driver, lambda d: "workers busy" in d.find_element(By.ID, "server-load").text)
        self.assertIn("bearer tokens required", driver.find_element(By.ID, "server-info").text)
        self.shot(driver, "server")

    def test_6b_maps_page_shows_the_maps_of_an_uploaded_image(self):
        image = os.path.join(self.tmp.name, "triangle.png")
        triangle_png(image)
        driver = self.open("maps")
        Select(driver.find_element(By.ID, "maps-object")).select_by_value("upload")
        driver.find_element(By.ID, "maps-upload").send_keys(image)
        driver.find_element(By.ID, "maps-um-per-px").send_keys("0.5")
        driver.find_element(By.ID, "maps-go").click()
        wait(driver, lambda d: d.find_element(By.ID, "maps-m2").get_attribute("naturalWidth") not in (None, "0"))
        # The CLI's maps of the image's contour: the same object, sampled alike.
        object_file = os.path.join(self.tmp.name, "triangle-maps.json")
        self.cli("contour", image, "--um-per-px", "0.5", "--out", object_file)
        cli = json.loads(self.cli("maps", "--server", self.server, "--token-file", self.tokens,
                                  "--object", object_file, "--json", "--no-images").stdout)
        summary = page_rows(driver, "maps-summary")
        self.assertEqual(summary[0], "objecttriangle")
        self.assertEqual(summary[1], squeeze("samples%s at step %s um" % (cli["samples"], fmt_g(cli["step_um"]))))
        self.shot(driver, "maps-upload")
        self.assert_upload_error_as_the_cli(driver, "maps", "maps")
        self.shot(driver, "maps-upload-error")

    def test_7_stage_shows_the_pose_and_its_emergency_stop_halts_the_stage(self):
        driver = self.open("stage")
        self.set_token(driver)
        wait(driver, lambda d: d.find_element(By.ID, "stage-state").get_attribute("data-theta"))
        # The daemon's simulated object is the built-in arbitrary one: execute its plan.
        Select(driver.find_element(By.ID, "exec-object")).select_by_value("builtin:arbitrary")
        driver.find_element(By.ID, "exec-speed").send_keys("5")  # slow: it is stopped long before its end
        driver.find_element(By.ID, "exec-go").click()
        # The pose turns (by far more than the tracker's noise) while it executes.
        def turned(d):
            rotation = d.find_element(By.ID, "stage-state").get_attribute("data-rotation")
            return rotation and abs(float(rotation)) > 2
        wait(driver, turned)
        self.assertEqual(driver.find_element(By.ID, "stage-state").get_attribute("data-result"), "")
        self.shot(driver, "stage")
        driver.find_element(By.ID, "estop").click()
        result = wait(driver, lambda d: d.find_element(By.ID, "stage-state").get_attribute("data-result"))
        self.assertIn("emergency stop", result)
        # Checked through the server: the stop is latched at the device, so a goal that
        # the CLI asks for (sending the fingers home) is refused until a viewer releases
        # it.
        latched = self.cli("device", "home", "--server", self.server, "--token-file", self.tokens,
                           check=False)
        self.assertNotEqual(latched.returncode, 0, latched.stdout)
        self.assertIn("emergency stop", latched.stdout + latched.stderr)
        self.shot(driver, "stage-stopped")
        driver.find_element(By.ID, "estop-release").click()
        wait(driver, lambda d: "released" in d.find_element(By.ID, "stage-state").text)


    def test_8_stage_figure_fills_in_during_a_cli_execution(self):
        # The execution figure follows any client's execution through the dashboard's
        # one device watch: here `microdex execute` runs it. The scene first goes back to
        # its start (fingers home, the object at its placement): test 5 stopped mid-roll.
        for command in ("home", "reset"):
            self.cli("device", command, "--server", self.server, "--token-file", self.tokens)
        viewers = [self.open("stage"), self.open("stage")]
        for driver in viewers:
            wait(driver, lambda d: d.find_element(By.ID, "stage-state").get_attribute("data-theta"))
        # The dashboard's figure of the execution before (test 5's), named in its title.
        try:
            direct = urllib.request.build_opener(urllib.request.ProxyHandler({}))  # loopback only
            with direct.open(self.url + "api/device/execution.svg", timeout=60) as reply:
                before = re.search(r"execution (\S+) ended", reply.read().decode()).group(1)
        except urllib.error.HTTPError:
            before = None  # no execution yet
        out = os.path.join(self.tmp.name, "execution")
        command = [CLI, "execute", "--server", self.server, "--token-file", self.tokens,
                   "--speed-um-s", "20", "--json", "--out", out]
        execute = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                   cwd=self.tmp.name)
        # While it runs, its figure shows (not yet final) and fills in.
        figure = lambda d: d.find_element(By.ID, "stage-execution")
        wait(viewers[0], lambda d: figure(d).get_attribute("data-execution-id") not in (None, "", before) and
             not figure(d).get_attribute("data-final"))
        first = float(figure(viewers[0]).get_attribute("data-tracked"))
        wait(viewers[0], lambda d: abs(float(figure(d).get_attribute("data-tracked")) - first) > 5 or
             figure(d).get_attribute("data-final"))
        viewers[0].execute_script("arguments[0].scrollIntoView()", figure(viewers[0]))
        self.shot(viewers[0], "stage-execution-live")
        stdout, stderr = execute.communicate(timeout=LONG)
        self.assertEqual(execute.returncode, 0, stdout + stderr)
        result = json.loads(stdout)
        type(self).executed = result  # its recording is test 9's
        # Every viewer ends at the numbers the CLI got from its own Execute stream.
        for driver in viewers:
            wait(driver, lambda d: figure(d).get_attribute("data-final") == "yes")
            self.assertEqual(figure(driver).get_attribute("data-tracked"), "%.2f" % result["tracked_final_deg"])
            self.assertEqual(figure(driver).get_attribute("data-planned"), "%.2f" % result["planned_reached_deg"])
            title = figure(driver).find_element(By.TAG_NAME, "svg").text
            self.assertIn("ended", title)
            self.assertIn("tracked %.2f deg" % result["tracked_final_deg"], title)
        viewers[1].execute_script("arguments[0].scrollIntoView()", figure(viewers[1]))
        self.shot(viewers[1], "stage-execution-final")
        # The CLI wrote its own figure of the same execution.
        for path in result["files"]:
            self.assertTrue(os.path.getsize(path) > 0, path)
        shutil.copy(result["files"][1], os.path.join(SHOTS, "cli-" + os.path.basename(result["files"][1])))

    def test_9_recording_viewer_shows_what_replay_gives(self):
        executed = getattr(type(self), "executed", None)
        if executed is None:
            self.skipTest("test 8's execution did not run")
        # The daemon's recording of test 8's execution: the one whose tracked end (as
        # `microdex replay` reads it) is what the CLI's execute reported. Its file is
        # renamed from .part once its last line is written.
        recordings = os.path.join(self.tmp.name, "lab", "recordings")

        def replay(name, cwd=recordings):
            run = subprocess.run([CLI, "replay", name, "--json"], capture_output=True, text=True,
                                 timeout=LONG, cwd=cwd)
            return run

        def recording_of_test_8(_):
            for name in sorted(os.listdir(recordings), reverse=True):
                if name.endswith(".jsonl"):
                    run = replay(name)
                    if run.returncode == 0 and "%.2f" % json.loads(run.stdout)["tracked_final_deg"] == \
                            "%.2f" % executed["tracked_final_deg"]:
                        return name
            return None

        name = wait(None, recording_of_test_8)
        expected = json.loads(replay(name).stdout)
        self.assertGreater(len(expected["steps"]), 0, expected)
        driver = self.open("recordings")
        driver.find_element(By.ID, "recording-file").send_keys(os.path.join(recordings, name))
        driver.find_element(By.ID, "recording-go").click()
        shown = wait(driver, lambda d: d.execute_script("return window.microdexRecording"))
        # The dashboard read it with replay's reader: the same summary, number for number.
        self.assertEqual(shown, expected)
        # And the page shows those numbers, as replay prints them.
        steps = page_rows(driver, "recording-steps")
        self.assertEqual(steps, [squeeze("%d%s%.2f%.2f%.2f%.2f" % (e["step"], e["goal_id"], e["t_s"], e["planned_deg"],
                                                                   e["tracked_deg"], e["error_deg"]))
                                 for e in expected["steps"]])
        summary = driver.find_element(By.ID, "recording-summary").text
        self.assertIn("%.2f deg (%.2f %% off the plan" % (expected["tracked_final_deg"],
                                                         expected["error_vs_planned_percent"]), summary)
        self.assertEqual(len(driver.find_elements(By.CSS_SELECTOR, "#recording-errors rect")), len(expected["steps"]))
        self.assertIn("tracked", driver.find_element(By.CSS_SELECTOR, "#recording-figure svg").text)
        self.shot(driver, "recordings")

        # A recording cut off in the middle of a line: the page shows replay's error,
        # which names the line.
        with open(os.path.join(recordings, name)) as f:
            lines = f.readlines()
        cut = os.path.join(self.tmp.name, "cut.jsonl")
        with open(cut, "w") as f:
            f.write("".join(lines[:len(lines) // 2]) + lines[len(lines) // 2][:10])
        run = replay("cut.jsonl", cwd=self.tmp.name)
        self.assertEqual(run.returncode, 2, run.stdout + run.stderr)
        cli_error = run.stderr.strip().removeprefix("microdex: error: ")
        self.assertIn("cut.jsonl:%d:" % (len(lines) // 2 + 1), cli_error)
        driver.find_element(By.ID, "recording-file").send_keys(cut)
        driver.find_element(By.ID, "recording-go").click()
        page_error = wait(driver, lambda d: d.find_element(By.ID, "recording-error").text)
        self.assertEqual(page_error, cli_error)
        self.assertEqual(driver.execute_script("return window.microdexRecording"), None)
        self.shot(driver, "recordings-error")


if __name__ == "__main__":
    # Further arguments go to unittest (`-k test_9` runs some tests only, by hand).
    unittest.main(argv=sys.argv[:1] + sys.argv[4:], verbosity=2)
