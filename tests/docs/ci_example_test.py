"""docs/ci-example.md, run as written: its shell blocks against a real `rollres serve`, and
what it says `rollres check` prints, writes and exits with, compared with what it does.

The document is the truth under test: a change that moves a printed figure must update the
document in the same commit. Elisions in the document ("(...)" and a trailing "...") match
any text. ROLLRES_BINARY names the binary; jq and curl must be installed (install-deps).
"""
import json
import os
import re
import shutil
import socket
import subprocess
import tempfile
import time
import unittest
import urllib.request
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DOC = os.path.join(ROOT, "docs", "ci-example.md")
BINARY = os.environ.get("ROLLRES_BINARY", "")


def code_blocks(text):
    """Every fenced block as (language, body, the prose line before it)."""
    out = []
    for m in re.finditer(r"^```([a-z]*)\n(.*?)^```$", text, re.M | re.S):
        before = text[: m.start()].rstrip("\n").split("\n")
        lead = ""
        for line in reversed(before):
            if line.strip():
                lead = line
                break
        out.append((m.group(1), m.group(2), lead))
    return out


def block_after(blocks, phrase, language="", whole_line=False):
    for lang, body, lead in blocks:
        if lang == language and (lead.strip() == phrase if whole_line else phrase in lead):
            return body
    raise AssertionError(f"docs/ci-example.md has no {language or 'plain'} block after a line with {phrase!r}")


def pattern_of(expected):
    """The document's text as a regular expression: '(...)' and '...' match anything."""
    parts = re.split(r"(\(\.\.\.\)|\.\.\.)", expected)
    return "".join(".*?" if p in ("(...)", "...") else re.escape(p) for p in parts)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class CiExample(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        for tool in ("jq", "curl"):
            if not shutil.which(tool):
                raise AssertionError(f"{tool} is not installed: scripts/install-deps.sh installs it")
        if not BINARY or not os.access(BINARY, os.X_OK):
            raise AssertionError(f"ROLLRES_BINARY={BINARY!r} is not an executable")
        with open(DOC, encoding="utf-8") as f:
            cls.doc = f.read()
        cls.blocks = code_blocks(cls.doc)
        cls.dir = tempfile.mkdtemp(prefix="rollres-ci-example-")
        cls.port = free_port()
        cls.env = dict(os.environ, PATH=os.path.dirname(BINARY) + os.pathsep + os.environ["PATH"])
        cls.server = subprocess.Popen(
            [BINARY, "serve", "--port", str(cls.port), "--data-dir", os.path.join(cls.dir, "data")],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 30
        while True:
            try:
                urllib.request.urlopen(f"http://127.0.0.1:{cls.port}/readyz", timeout=2)
                break
            except OSError:
                if time.monotonic() > deadline or cls.server.poll() is not None:
                    raise AssertionError("rollres serve did not become ready")
                time.sleep(0.1)

    @classmethod
    def tearDownClass(cls):
        cls.server.terminate()
        cls.server.wait(timeout=30)
        shutil.rmtree(cls.dir, ignore_errors=True)

    def shell(self, script):
        """Runs a block of the document in the shared directory, on this test's server."""
        script = script.replace("localhost:8080", f"127.0.0.1:{self.port}")
        script = "\n".join(line for line in script.split("\n") if not line.startswith("rollres serve"))
        return subprocess.run(["bash", "-c", script], cwd=self.dir, env=self.env, capture_output=True,
                              text=True, timeout=600)

    def assertPrints(self, actual, expected):
        self.assertRegex(actual.strip(), "^" + pattern_of(expected.strip()) + "$",
                         "rollres check printed something else than docs/ci-example.md says")

    def test_1_the_worked_example_passes_as_printed(self):
        run = self.shell(block_after(self.blocks, "with `jq`:", "sh"))
        self.assertIn("exit status 0", run.stdout, run.stderr)
        self.assertPrints(run.stderr, block_after(self.blocks, "On standard error it prints"))
        with open(os.path.join(self.dir, "check-result.json"), encoding="utf-8") as f:
            result = json.load(f)
        self.assertIs(result["passed"], True)
        for key in ("passed", "status", "message", "criteria", "provenance"):
            self.assertIn(key, result)

    def test_2_a_larger_offset_fails_naming_the_criterion(self):
        self.test_1_the_worked_example_passes_as_printed()
        run = self.shell(block_after(self.blocks, "Expect a larger offset", "sh"))
        doc_line = [l for l in block_after(self.blocks, "Expect a larger offset", "sh").split("\n") if "# exit" in l]
        self.assertTrue(doc_line and "exit status 1" in doc_line[0])
        self.assertEqual(run.returncode, 1, run.stderr)
        self.assertPrints(run.stderr, self.fail_block())
        case = [c for c in ET.parse(os.path.join(self.dir, "rollres-junit.xml")).getroot().iter("testcase")
                if c.get("name") == "c.g. tolerance 2x the expected 0.8 mm"]
        self.assertEqual(len(case), 1)
        doc_case = ET.fromstring(block_after(self.blocks, "and the JUnit file holds", "xml"))
        self.assertEqual(case[0].get("classname"), doc_case.get("classname"))
        failure, doc_failure = case[0].find("failure"), doc_case.find("failure")
        self.assertEqual(failure.get("type"), doc_failure.get("type"))
        self.assertRegex(failure.get("message"), "^" + pattern_of(doc_failure.get("message")) + "$")
        self.assertRegex(case[0].find("system-out").text,
                         "^" + pattern_of(doc_case.find("system-out").text) + "$")

    def fail_block(self):
        for lang, body, lead in self.blocks:
            if lang == "" and "\nFAIL " in "\n" + body:
                return body
        raise AssertionError("docs/ci-example.md has no FAIL block")

    def test_3_a_window_the_run_never_reached_is_unavailable(self):
        design = json.loads(self.shell(f"curl -s 127.0.0.1:{self.port}/v1/examples/aerobee150").stdout)
        design["criteria"] = [{"kind": "max_alpha_t", "name": "under 10 deg", "max_alpha_t_deg": 10}]
        design["analyses"] = {"motion": {"options": {"alpha_t_limit_deg": 1}}}
        self.assertIn("`analyses: {motion: {options: {alpha_t_limit_deg: 1}}}` and a 10 deg criterion", self.doc)
        path = os.path.join(self.dir, "unavailable.json")
        with open(path, "w") as f:
            json.dump(design, f)
        run = self.shell("rollres check unavailable.json > /dev/null")
        self.assertEqual(run.returncode, 1, run.stderr)
        self.assertPrints(run.stderr, block_after(self.blocks, "and a 10 deg criterion:"))

    def test_4_an_invalid_design_exits_2_with_its_pointer(self):
        self.assertIn("`/criteria/0/max_alpha_t_deg: is required`", self.doc)
        path = os.path.join(self.dir, "invalid.json")
        design = json.loads(self.shell(f"curl -s 127.0.0.1:{self.port}/v1/examples/aerobee150").stdout)
        design["criteria"] = [{"kind": "max_alpha_t"}]
        with open(path, "w") as f:
            json.dump(design, f)
        run = self.shell("rollres check invalid.json")
        self.assertEqual(run.returncode, 2, run.stderr)
        self.assertIn("/criteria/0/max_alpha_t_deg: is required", run.stderr)

    def test_5_the_same_check_on_the_server(self):
        self.test_1_the_worked_example_passes_as_printed()
        run = self.shell(block_after(self.blocks, "for a pipeline that already has one:", "sh"))
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertPrints(run.stdout, block_after(self.blocks, "prints", whole_line=True))


if __name__ == "__main__":
    unittest.main(verbosity=2)
