#!/usr/bin/python3
"""Drives headless Chromium over the DevTools protocol (--remote-debugging-pipe, standard
library only) for tests/server/ui_page_test:

    ui_browser.py URL SCREENSHOT.png [TIMEOUT_S] [--width PX] [--step 'COND_JS;;ACTION_JS']...
                  [--final COND_JS]

loads URL in a window PX wide (default 1200), for each --step waits until COND_JS is true and
runs ACTION_JS, then waits until --final holds (default: <body data-state> is "done", "error"
or "cancelled"), takes a full-page screenshot, and prints a JSON summary of what the page
shows (the state, the status line, the form and its field errors, the charts, the plots and
their series, the progress bar, the downloads, uncaught exceptions). Exits non-zero, loudly, when Chromium cannot
be started or does not answer: the test must fail then, never skip."""
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

SUMMARY_JS = r"""
(() => {
  const q = (s, e) => Array.from((e || document).querySelectorAll(s));
  const plots = q('#plots g.plot').map(g => ({
    title: (g.querySelector('text.title') || {}).textContent || null,
    x_label: (g.querySelector('g.axis.x text.axis-label') || {}).textContent || null,
    y_label: (g.querySelector('g.axis.y text.axis-label') || {}).textContent || null,
    x_ticks: q('g.axis.x text.tick-label', g).length,
    y_ticks: q('g.axis.y text.tick-label', g).length,
    legend: q('g.legend-item', g).map(l => l.textContent),
    markers: q('g.marker', g).map(m => m.textContent),
    series: q('g.series', g).map(s => ({
      name: s.getAttribute('data-name'),
      points: q('polyline', s).reduce((n, p) => n + p.points.numberOfItems, 0) + q('circle', s).length,
    })),
    width: g.getBoundingClientRect().width,
    height: g.getBoundingClientRect().height,
  }));
  return JSON.stringify({
    state: document.body.dataset.state,
    status: document.getElementById('status').textContent,
    summary: document.getElementById('summary').textContent,
    svg_count: q('#plots svg').length,
    plots: plots,
    example: document.getElementById('example').value,
    analysis: document.getElementById('analysis').value,
    case_length: document.getElementById('case').value.length,
    result_keys: window.rollresUi && window.rollresUi.result ? Object.keys(window.rollresUi.result) : [],
    job_url: window.rollresUi ? window.rollresUi.jobUrl : null,
    downloads_enabled: ['dl-json', 'dl-csv', 'dl-svg', 'dl-png', 'dl-pdf'].filter(id => !document.getElementById(id).disabled),
    form_visible: !document.getElementById('form').hidden,
    form_groups: q('#form > fieldset').map(f => f.querySelector('legend').textContent),
    form_fields: q('#form .field').length,
    form_pointers: q('#form .field').map(f => f.dataset.pointer),
    form_labels: q('#form .field > label').map(l => l.textContent.trim()),
    form_hints: q('#form .hint').map(h => h.textContent).filter(t => t),
    form_system: window.rollresUi ? window.rollresUi.formSystem : null,
    form_units: q('#form .field .unit, #form .table th .unit').map(u => u.textContent.trim()).filter((v, i, a) => a.indexOf(v) === i),
    field_errors: q('#form .invalid').map(e => ({pointer: e.dataset.pointer,
                                                 text: (e.querySelector('.field-error') ||
                                                        (e.closest('.table') || e).querySelector(':scope > .field-error') || {}).textContent})),
    tables: q('#form .table').map(t => ({
      pointer: t.dataset.pointer.replace('#table', ''), rows: Number(t.dataset.rows), shown: q('tbody tr', t).length,
      columns: q('thead th', t).slice(1).map(th => Array.from(th.childNodes).filter(n => n.nodeName !== 'BUTTON')
                                                   .map(n => n.textContent).join('')),
      pager: (t.querySelector('.pager') || {}).textContent || null,
      add_columns: q('.table-controls button', t).map(b => b.textContent).filter(x => x.startsWith('+ ') && x !== '+ row'),
      note: (t.querySelector('.table-controls .table-note') || {}).textContent || null})),
    alternatives: q('#form .alternatives > select').map(s => ({label: s.getAttribute('aria-label'),
                                                               chosen: s.options[s.selectedIndex].text})),
    probe: window.__probe === undefined ? null : window.__probe,
    charts: q('#charts .chart').map(c => ({title: c.querySelector('h3').textContent, series: Number(c.dataset.series),
                                           canvas: !!c.querySelector('canvas')})),
    values: q('#summary td.value').map(td => td.textContent),
    progress: {value: document.getElementById('progress').value, max: document.getElementById('progress').max,
               indeterminate: !document.getElementById('progress').hasAttribute('value')},
    scroll_width: document.documentElement.scrollWidth, inner_width: window.innerWidth,
    licence: (document.querySelector('.licence') || {}).textContent || '',
    window_name: window.name,
    token_needed: document.getElementById('token-row').classList.contains('needed'),
    extra: {png: window.__png === undefined ? null : window.__png, pdf: window.__pdf === undefined ? null : window.__pdf},
  });
})()
"""


class Browser:
    def __init__(self, exe):
        self.profile = tempfile.mkdtemp(prefix="rollres_chromium_")
        r_cmd, w_cmd = os.pipe()  # we write commands, Chromium reads fd 3
        r_out, w_out = os.pipe()  # Chromium writes fd 4, we read
        args = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-extensions",
                "--user-data-dir=" + self.profile, "--remote-debugging-pipe", "--window-size=1200,900",
                "about:blank"]

        def child_fds():
            os.dup2(r_cmd, 3)
            os.dup2(w_out, 4)

        self.proc = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=child_fds, stdin=subprocess.DEVNULL,
                                     stdout=subprocess.DEVNULL, stderr=open(os.path.join(self.profile, "stderr.log"), "wb"))
        os.close(r_cmd)
        os.close(w_out)
        self.wfd, self.rfd = w_cmd, r_out
        os.set_blocking(self.rfd, False)
        self.buf = b""
        self.next_id = 0
        self.events = []

    def send(self, method, params=None, session=None, timeout=30):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.wfd, json.dumps(msg).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            for m in self._drain():
                if m.get("id") == self.next_id:
                    if "error" in m:
                        raise RuntimeError(method + ": " + json.dumps(m["error"]))
                    return m.get("result", {})
                self.events.append(m)
            if time.time() > deadline:
                raise RuntimeError("Chromium did not answer " + method + " within " + str(timeout) + " s")
            if self.proc.poll() is not None:
                raise RuntimeError("Chromium exited with status " + str(self.proc.returncode) + ": " + self.stderr())
            time.sleep(0.01)

    def _drain(self):
        out = []
        try:
            while True:
                chunk = os.read(self.rfd, 1 << 20)
                if not chunk:
                    break
                self.buf += chunk
        except BlockingIOError:
            pass
        while b"\0" in self.buf:
            raw, self.buf = self.buf.split(b"\0", 1)
            out.append(json.loads(raw))
        return out

    def stderr(self):
        try:
            with open(os.path.join(self.profile, "stderr.log"), "rb") as f:
                return f.read().decode(errors="replace")[-2000:]
        except OSError:
            return ""

    def close(self):
        try:
            self.send("Browser.close", timeout=5)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)


FINAL = "['done', 'error', 'cancelled'].includes(document.body ? document.body.dataset.state : '')"


def wait_for(b, session, cond, deadline):
    while time.time() < deadline:
        try:
            r = b.send("Runtime.evaluate", {"expression": "!!(" + cond + ")", "returnByValue": True}, session=session)
        except RuntimeError as e:  # the page is navigating (a step reloaded it): ask the new one
            if "context" not in str(e).lower():
                raise
            r = {}
        if r.get("result", {}).get("value"):
            return True
        time.sleep(0.1)
    return False


def main():
    args = sys.argv[1:]
    width, steps, final = 1200, [], FINAL
    while "--width" in args:
        i = args.index("--width"); width = int(args[i + 1]); del args[i:i + 2]
    while "--step" in args:
        i = args.index("--step"); steps.append(args[i + 1].split(";;", 1)); del args[i:i + 2]
    while "--final" in args:
        i = args.index("--final"); final = args[i + 1]; del args[i:i + 2]
    if len(args) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    url, shot = args[0], args[1]
    timeout = float(args[2]) if len(args) > 2 else 180.0
    exe = shutil.which("chromium") or shutil.which("chromium-browser") or shutil.which("google-chrome")
    if not exe:
        print("ui_browser: Chromium is not installed (scripts/install-deps.sh installs it)", file=sys.stderr)
        return 3
    b = Browser(exe)
    try:
        target = b.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = b.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        b.send("Runtime.enable", session=session)
        b.send("Page.enable", session=session)
        b.send("Emulation.setDeviceMetricsOverride",
               {"width": width, "height": 900, "deviceScaleFactor": 1, "mobile": width < 700}, session=session)
        b.send("Page.navigate", {"url": url}, session=session)
        deadline = time.time() + timeout
        steps_done = 0
        for cond, action in steps:
            if not wait_for(b, session, cond, deadline):
                break
            r = b.send("Runtime.evaluate", {"expression": action, "awaitPromise": True, "returnByValue": True},
                       session=session)
            if "exceptionDetails" in r:
                raise RuntimeError("step '" + action + "' failed: " + json.dumps(r["exceptionDetails"])[:600])
            steps_done += 1
        reached = steps_done == len(steps) and wait_for(b, session, final, deadline)
        r = b.send("Runtime.evaluate", {"expression": "document.body ? document.body.dataset.state : ''",
                                        "returnByValue": True}, session=session)
        state = r.get("result", {}).get("value", "")
        r = b.send("Runtime.evaluate", {"expression": SUMMARY_JS, "returnByValue": True}, session=session)
        if "exceptionDetails" in r:
            raise RuntimeError("the summary script failed: " + json.dumps(r["exceptionDetails"])[:800])
        summary = json.loads(r["result"]["value"])
        summary["timed_out"] = not reached
        summary["steps_done"] = steps_done
        # What "Download CSV" would save: the first line of the CSV rendering of the result.
        if state == "done":
            r = b.send("Runtime.evaluate", {"expression": "window.rollresUi.fetchRendering('text/csv').then(r => "
                                            "r.text !== undefined ? r.text.split('\\n')[0] : 'ERROR ' + r.error)",
                                            "awaitPromise": True, "returnByValue": True}, session=session)
            summary["csv_header"] = r.get("result", {}).get("value")
        metrics = b.send("Page.getLayoutMetrics", session=session)
        size = metrics.get("cssContentSize") or metrics.get("contentSize")
        width, height = min(int(size["width"]), 1600), min(int(size["height"]), 16000)
        shotr = b.send("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": True,
                                                   "clip": {"x": 0, "y": 0, "width": width, "height": height, "scale": 1}},
                       session=session, timeout=60)
        os.makedirs(os.path.dirname(os.path.abspath(shot)), exist_ok=True)
        with open(shot, "wb") as f:
            f.write(base64.b64decode(shotr["data"]))
        summary["screenshot"] = {"path": shot, "width": width, "height": height}
        summary["exceptions"] = [e["params"]["exceptionDetails"].get("exception", {}).get("description")
                                 or e["params"]["exceptionDetails"].get("text")
                                 for e in b.events if e.get("method") == "Runtime.exceptionThrown"]
        print(json.dumps(summary))
        return 0
    except Exception as e:  # loud: the C++ test prints this and fails
        print("ui_browser: " + str(e) + "\nChromium stderr:\n" + b.stderr(), file=sys.stderr)
        return 1
    finally:
        b.close()


if __name__ == "__main__":
    sys.exit(main())
