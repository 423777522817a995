#!/usr/bin/env python3
"""The operator's page in a real browser (headless Chromium over the DevTools protocol)
during two replays on one map: it must draw the map and both robots (checked on the
canvas' pixels), and raise no JavaScript error of its own. Saves a screenshot
(PSOLOC_SCREENSHOT=path; docs/operator-view.png is one)."""

import base64
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import operator_process as op  # noqa: E402

op.require_modules("websocket")
import websocket  # noqa: E402


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    print("SKIP: no chromium (scripts/install-deps.sh installs Debian's chromium)")
    sys.exit(op.SKIP)


class DevTools:
    """A page target of a headless Chromium, driven over the DevTools protocol."""

    def __init__(self, chromium, width=1400, height=860):
        self.profile = tempfile.mkdtemp(prefix="psoloc-chromium-")
        # The flags a closed network needs, so Chromium neither hangs nor phones home.
        self.process = subprocess.Popen(
            [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
             "--no-first-run", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", "--disable-extensions", "--hide-scrollbars",
             "--user-data-dir=" + self.profile, "--remote-debugging-port=0",
             "--remote-allow-origins=*", f"--window-size={width},{height}", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = os.path.join(self.profile, "DevToolsActivePort")
        port = op.wait_for(lambda: os.path.exists(port_file) and open(port_file).read().split("\n")[0],
                           "Chromium's DevTools port", 60)
        targets = json.loads(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=20).read())
        page = next(t for t in targets if t["type"] == "page")
        self.ws = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=30,
                                              suppress_origin=True)
        self.next_id = 0
        self.errors = []
        for method in ("Runtime.enable", "Page.enable"):
            self.call(method)

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.ws.recv())
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message.get("result", {})
            self.note_event(message)

    def note_event(self, message):
        # The page's own errors: uncaught exceptions and console.error.
        method = message.get("method")
        if method == "Runtime.exceptionThrown":
            details = message["params"]["exceptionDetails"]
            self.errors.append(details.get("exception", {}).get("description") or details.get("text"))
        elif method == "Runtime.consoleAPICalled" and message["params"]["type"] == "error":
            self.errors.append(" ".join(str(a.get("value", a.get("description")))
                                        for a in message["params"]["args"]))

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in result:
            raise RuntimeError("evaluate failed: " + json.dumps(result["exceptionDetails"]))
        return result["result"].get("value")

    def close(self):
        try:
            self.ws.close()
        finally:
            self.process.terminate()
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.process.kill()
            shutil.rmtree(self.profile, ignore_errors=True)


# Counts the map's wall pixels, and reads each solid robot's pixel halfway out of its
# centre, off its heading line, in device pixels.
PIXELS = """(() => {
  const c = document.getElementById('view'), g = c.getContext('2d');
  const data = g.getImageData(0, 0, c.width, c.height).data;
  let dark = 0;
  for (let i = 0; i < data.length; i += 4) {
    if (data[i] < 60 && data[i + 1] < 60 && data[i + 2] < 60) dark++;
  }
  const dpr = window.devicePixelRatio || 1;
  const robots = psolocView.drawnRobots.filter(r => r.solid).map(r => {
    const side = r.theta + Math.PI / 2, off = 0.1;  // m, inside the 0.25 m footprint
    const [x, y] = psolocView.worldToCanvas(r.x + off * Math.cos(side), r.y + off * Math.sin(side));
    const p = g.getImageData(Math.round(x * dpr), Math.round(y * dpr), 1, 1).data;
    return {id: r.id, color: r.color, pixel: [p[0], p[1], p[2]]};
  });
  return {dark, robots, width: c.width, height: c.height, errors: psolocView.errors};
})()"""


# Draws one frame with the first stream's estimate made AMBIGUOUS with two hypotheses
# and covariances; returns "" or the error it raised.
AMBIGUOUS_FRAME = """(() => {
  try {
    const stream = [...state.streams.values()][0];
    const m = JSON.parse(JSON.stringify(stream.last));
    const cov = [0.04, 0.01, 0, 0.01, 0.02, 0, 0, 0, 0.01];
    m.status = 'AMBIGUOUS';
    m.covariance = cov;
    m.hypotheses = [{pose: m.pose, covariance: cov, evidence: 3, share: 0.6},
                    {pose: {x: m.pose.x + 1, y: m.pose.y, theta: -m.pose.theta},
                     covariance: [0.01, 0, 0, 0, 0.09, 0, 0, 0, 0.02], evidence: 2, share: 0.4}];
    stream.last = m;
    draw();
    renderCards();
    const drawn = psolocView.drawnRobots.filter(r => !r.solid).length;
    return drawn >= 1 ? '' : 'the AMBIGUOUS estimate was not drawn';
  } catch (e) {
    return 'drawing an AMBIGUOUS estimate: ' + e.message;
  }
})()"""


def hex_rgb(color):
    return [int(color[i:i + 2], 16) for i in (1, 3, 5)]


def main():
    build = op.binary_dir()
    chromium = find_chromium()
    with op.Server(build) as server:
        log, room, scans = server.simulate(steps_between=20)
        server.psoloc("map", "put", "room", room, "--server", server.grpc)
        # Two robots on one map: the same route, the second 4 s behind, paced at 8x.
        replays = [server.replay("room", log, 8)]
        op.wait_for(lambda: len(json.loads(server.get("/api/v1/sessions"))["sessions"]) == 1,
                    "the first replay's session")
        time.sleep(4)
        replays.append(server.replay("room", log, 8))
        sessions = op.wait_for(
            lambda: [s for s in json.loads(server.get("/api/v1/sessions"))["sessions"]
                     if s["last"] is not None and s["last"]["status"] == "LOCALIZED"]
            if len(json.loads(server.get("/api/v1/sessions"))["sessions"]) == 2 else None,
            "two sessions with a verified pose")
        browser = DevTools(chromium)
        try:
            browser.call("Page.navigate", url=server.url("/?session=" + sessions[0]["id"]))
            ready = "psolocView.mapDrawn && psolocView.drawnRobots.filter(r => r.solid).length >= 2"
            op.wait_for(lambda: browser.evaluate(f"!!(window.psolocView && {ready})"),
                        "the map and two verified robots drawn")
            time.sleep(1.0)  # a few more stream messages: trails and scans
            pixels = browser.evaluate(PIXELS)
            shot = base64.b64decode(browser.call("Page.captureScreenshot", format="png")["data"])
            # The localizer may not fill covariances and hypotheses yet: draw one frame
            # with an AMBIGUOUS estimate that has both (after the screenshot), so their
            # drawing code runs in the browser too.
            ambiguous = browser.evaluate(AMBIGUOUS_FRAME)
            browser.evaluate("1")  # collect the errors reported meanwhile
            errors = browser.errors + pixels["errors"] + ([ambiguous] if ambiguous else [])
        finally:
            browser.close()
        for replay in replays:
            output, _ = replay.communicate(timeout=120)
            assert replay.returncode == 0, output

    out = os.environ.get("PSOLOC_SCREENSHOT") or os.path.join(build, "operator-view.png")
    with open(out, "wb") as f:
        f.write(shot)
    print("screenshot:", out)
    assert not errors, "JavaScript errors on the page: " + "; ".join(errors)
    # The room's walls are drawn dark: thousands of pixels at this size.
    assert pixels["dark"] > 2000, f"the map was not drawn: {pixels['dark']} dark pixels"
    assert len(pixels["robots"]) >= 2, pixels["robots"]
    for robot in pixels["robots"]:
        expected = hex_rgb(robot["color"])
        assert all(abs(a - b) <= 40 for a, b in zip(robot["pixel"], expected)), \
            f"robot {robot['id'][:8]}: pixel {robot['pixel']} is not its colour {expected}"
    print(f"ok: map drawn ({pixels['dark']} wall pixels), {len(pixels['robots'])} robots drawn, "
          f"no JavaScript errors; {pixels['width']}x{pixels['height']} canvas")


if __name__ == "__main__":
    main()
