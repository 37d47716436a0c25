#!/usr/bin/env python3
"""Drives the HTML plan viewer (cdr_plan --html, cdr_viewer) in headless Chromium over the DevTools protocol
(--remote-debugging-pipe: no sockets, no packages beyond Python's standard library).

  viewer_headless.py check --bin build/bin --scenario scenarios/inlet.yaml [--robots N] --work DIR
        plans the scenario (cdr_plan --out --html), sets the page to t = 0 and t = makespan/2 and checks that
        every robot is drawn where the plan file puts it at those times (positions interpolated here from the
        plan file, independently of the page) and in its colour, and that the two screenshots differ.
        With --max-bytes B the page must be smaller than B. Exit 0 pass, 1 fail, 77 no Chromium (skipped).
  viewer_headless.py screenshot --html FILE --out PNG [--time T | --fraction F] [--size WxH]
  viewer_headless.py fps --html FILE [--seconds S] [--speed X] [--option ID=VALUE ...]
        plays the page (looping) for S seconds and prints the frames drawn per second and the mean draw time.
"""
import argparse
import base64
import json
import math
import os
import re
import select
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = 77
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-extensions", "--mute-audio", "--hide-scrollbars"]


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


class Browser:
    """One headless Chromium with one page, spoken to over the DevTools pipe (fd 3 in, fd 4 out)."""

    def __init__(self, executable, width, height, timeout=60.0):
        self.timeout = timeout
        self.profile = tempfile.mkdtemp(prefix="cdr_viewer_chromium_")
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()

        def child_fds():  # the protocol's fixed descriptors, via fresh copies so no dup2 is a no-op
            a, b = os.dup(to_browser_r), os.dup(from_browser_w)
            os.dup2(a, 3)
            os.dup2(b, 4)

        self.process = subprocess.Popen(
            [executable] + FLAGS + ["--remote-debugging-pipe", "--user-data-dir=" + self.profile,
                                    "--window-size=%d,%d" % (width, height), "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            preexec_fn=child_fds, close_fds=False)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self.session = None
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})

    def call(self, method, params=None, use_session=True):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if use_session and self.session:
            message["sessionId"] = self.session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + self.timeout
        while True:
            while b"\0" in self._buffer:
                raw, self._buffer = self._buffer.split(b"\0", 1)
                reply = json.loads(raw)
                if reply.get("id") == self._next_id:
                    if "error" in reply:
                        raise RuntimeError("%s: %s" % (method, reply["error"]))
                    return reply.get("result", {})
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self._from_browser], [], [], left)[0]:
                raise RuntimeError("Chromium did not answer %s within %.0f s" % (method, self.timeout))
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise RuntimeError("Chromium closed the DevTools pipe")
            self._buffer += chunk

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                "awaitPromise": True})
        if "exceptionDetails" in result:
            raise RuntimeError("page error in %s: %s" % (expression, result["exceptionDetails"]))
        return result["result"].get("value")

    def open(self, path):
        self.call("Page.navigate", {"url": "file://" + os.path.abspath(path)})
        deadline = time.monotonic() + self.timeout
        while not self.evaluate("!!(window.viewer && window.viewer.ready)"):
            if time.monotonic() > deadline:
                raise RuntimeError("%s: the viewer did not start" % path)
            time.sleep(0.05)

    def screenshot(self, path):
        data = self.call("Page.captureScreenshot", {"format": "png"})["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))
        return path

    def close(self):
        try:
            self.call("Browser.close", use_session=False)
        except RuntimeError:
            pass
        try:
            self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        for fd in (self._to_browser, self._from_browser):
            os.close(fd)
        shutil.rmtree(self.profile, ignore_errors=True)


# ---- the plan file, read here without the library: format in docs/foundation.md ---------------------------
def read_plan(path):
    robots, makespan, current, in_waypoints = [], None, None, False
    with open(path) as f:
        for line in f:
            m = re.match(r"\s*-\s*name:\s*(.+?)\s*$", line)
            if m:
                current = {"name": m.group(1).strip("'\""), "waypoints": []}
                robots.append(current)
                continue
            key = re.match(r"\s*(\w+):", line)
            if key:
                in_waypoints = key.group(1) == "waypoints"  # 'after' lists precedences, not poses
            m = re.match(r"\s*-\s*\[(.*)\]\s*$", line)
            if m and current is not None and in_waypoints:
                current["waypoints"].append([float(v) for v in m.group(1).split(",")])
                continue
            m = re.match(r"makespan:\s*(\S+)", line)
            if m:
                makespan = float(m.group(1))
    return robots, makespan


def check_viewer_tool(args, plan_file, html):
    """cdr_viewer on the plan file must write the page cdr_plan wrote (same title given)."""
    scenario = next(re.match(r"scenario:\s*(.+?)\s*$", l).group(1).strip("'\"") for l in open(plan_file)
                    if l.startswith("scenario:"))
    planner = args.plan_args[args.plan_args.index("--planner") + 1] if "--planner" in args.plan_args else "CDRRRT"
    again = html[:-len(".html")] + ".cdr_viewer.html"
    command = [os.path.join(args.bin, "cdr_viewer"), "--scenario", args.scenario, "--plan", plan_file,
               "--html", again, "--title", scenario + ", " + planner]
    print(run(command).strip())
    if open(again, "rb").read() != open(html, "rb").read():
        return ["cdr_viewer --plan %s wrote another page than cdr_plan --html (%s, %s)" % (plan_file, again, html)]
    return []


def position_at(waypoints, t, dimension):
    """The plan's motion: linear between waypoints, at rest after the last one."""
    if t <= waypoints[0][0]:
        return waypoints[0][1:1 + dimension]
    for a, b in zip(waypoints, waypoints[1:]):
        if a[0] <= t <= b[0]:
            s = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 1.0
            return [a[1 + d] + s * (b[1 + d] - a[1 + d]) for d in range(dimension)]
    return waypoints[-1][1:1 + dimension]


def check_time(browser, robots, dimension, t, tolerance_px, min_colour_share):
    """Sets the page to time t; returns a list of failures (empty: every robot is where the plan says)."""
    browser.evaluate("viewer.setTime(%r)" % t)
    drawn = browser.evaluate("viewer.robotScreenPositions()")
    colours = browser.evaluate("viewer.robotColours()")
    failures, coloured = [], 0
    for robot, screen, colour in zip(robots, drawn, colours):
        expected = browser.evaluate("viewer.worldToScreen(%s)" %
                                    json.dumps(position_at(robot["waypoints"], t, dimension)))
        error = math.hypot(screen["x"] - expected[0], screen["y"] - expected[1])
        if screen["name"] != robot["name"] or error > tolerance_px:
            failures.append("t=%.3f %s: drawn at (%.1f, %.1f), the plan says (%.1f, %.1f)" %
                            (t, robot["name"], screen["x"], screen["y"], expected[0], expected[1]))
        # The pixel there has the robot's colour, or that of a robot drawn over it (overlapping on screen).
        # Robots drawn as anti-aliased dots a few pixels wide blend at one pixel where they pass close to
        # each other: a pixel within one of the plan position counts.
        pixels = [browser.evaluate("viewer.pixel(%r, %r)" % (expected[0] + dx, expected[1] + dy))
                  for dx in (0, -1, 1) for dy in (0, -1, 1)]
        over = [c for d, c in zip(drawn, colours)
                if math.hypot(d["x"] - expected[0], d["y"] - expected[1]) <= d["r"]]
        if any(max(abs(p[k] - c[k]) for k in range(3)) <= 40 for c in [colour] + over for p in pixels):
            coloured += 1
    if robots and coloured < min_colour_share * len(robots):
        failures.append("t=%.3f: only %d of %d robots show their colour at their plan position" %
                        (t, coloured, len(robots)))
    return failures


def click(browser, element_id):
    x, y = browser.evaluate("(() => { const b = document.getElementById(%s).getBoundingClientRect(); "
                            "return [b.left + b.width / 2, b.top + b.height / 2]; })()" % json.dumps(element_id))
    for kind in ("mousePressed", "mouseReleased"):
        browser.call("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left", "clickCount": 1})


def check_playing(browser):
    """A click on Play makes time run, a second click stops it (real input events, not the test hook).
    No fixed sleeps: on a loaded machine frames and clicks may be late by seconds, so it waits (up to the
    browser timeout) for the page's clock to move, and bounds the time played by the wall time between the
    clicks, at the default 1x speed."""
    browser.evaluate("viewer.setTime(0)")
    start = time.monotonic()
    click(browser, "play")
    while browser.evaluate("viewer.time()") < 0.2:
        if time.monotonic() - start > browser.timeout:
            return ["Play did not make the time run within %.0f s" % browser.timeout]
        time.sleep(0.05)
    click(browser, "play")
    elapsed = time.monotonic() - start
    t1 = browser.evaluate("viewer.time()")
    time.sleep(0.3)
    t2 = browser.evaluate("viewer.time()")
    if not 0.2 <= t1 <= elapsed + 0.1 or t2 != t1:
        return ["Play did not play for at most the %.3f s between the clicks and stop (time %.3f s, then %.3f s)"
                % (elapsed, t1, t2)]
    return []


def run(command):
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        raise RuntimeError("%s exited %d:\n%s" % (" ".join(command), result.returncode, result.stdout))
    return result.stdout


def check(args, chromium):
    os.makedirs(args.work, exist_ok=True)
    base = os.path.join(args.work, os.path.splitext(os.path.basename(args.scenario))[0] +
                        ("_%d" % args.robots if args.robots else ""))
    plan_file, html = base + ".plan.yaml", base + ".html"
    command = [os.path.join(args.bin, "cdr_plan"), "--scenario", args.scenario, "--out", plan_file,
               "--html", html, "--time", str(args.time), "--seed", "1"] + args.plan_args
    if args.robots:
        command += ["--robots", str(args.robots)]
    print(run(command).strip())
    size = os.path.getsize(html)
    robots, makespan = read_plan(plan_file)
    dimension = 3 if len(robots[0]["waypoints"][0]) == 8 else 2
    print("%s: %d bytes, %d robots, %dD, makespan %.3f s" % (html, size, len(robots), dimension, makespan))
    failures = check_viewer_tool(args, plan_file, html)
    if args.max_bytes and size >= args.max_bytes:
        failures.append("%s is %d bytes, the limit is %d" % (html, size, args.max_bytes))
    browser = Browser(chromium, 1000, 700)
    try:
        browser.open(html)
        shots = []
        for t in (0.0, 0.5 * makespan):
            # 3D: a sphere's highlight may cover another robot's centre.
            failures += check_time(browser, robots, dimension, t, 1.0, 1.0 if dimension == 2 else 0.9)
            shots.append(browser.screenshot("%s_t%.2f.png" % (base, t)))
        failures += check_playing(browser)
        if open(shots[0], "rb").read() == open(shots[1], "rb").read():
            failures.append("the screenshots at t = 0 and t = makespan/2 are the same")
    finally:
        browser.close()
    for f in failures:
        print("FAIL: " + f)
    print("%s: %s (screenshots %s)" % (args.scenario, "FAILED" if failures else "passed", ", ".join(shots)))
    return 1 if failures else 0


def set_options(browser, options):
    for option in options:  # ID=VALUE: a control of the page (names=true, trail="Infinity", speed="4")
        key, value = option.split("=", 1)
        browser.evaluate("viewer.setOption(%s, %s)" % (json.dumps(key), value))


def screenshot(args, chromium):
    width, height = (int(v) for v in args.size.split("x"))
    browser = Browser(chromium, width, height)
    try:
        browser.open(args.html)
        makespan = browser.evaluate("viewer.makespan")
        t = args.time if args.time is not None else args.fraction * makespan
        set_options(browser, args.option)
        browser.evaluate("viewer.setTime(%r)" % t)
        browser.screenshot(args.out)
    finally:
        browser.close()
    print("%s at t = %.2f s -> %s" % (args.html, t, args.out))
    return 0


def fps(args, chromium):
    browser = Browser(chromium, 1000, 700)
    try:
        browser.open(args.html)
        set_options(browser, args.option)
        browser.evaluate("viewer.setOption('loop', true); viewer.setOption('speed', %s); viewer.play()" %
                         json.dumps(str(args.speed)))
        time.sleep(0.5)  # the first frames after load are not representative
        f0, r0, t0 = browser.evaluate("viewer.frames()"), browser.evaluate("viewer.renderMilliseconds()"), \
            time.monotonic()
        time.sleep(args.seconds)
        f1, r1, t1 = browser.evaluate("viewer.frames()"), browser.evaluate("viewer.renderMilliseconds()"), \
            time.monotonic()
        robots = len(browser.evaluate("viewer.robotNames()"))
    finally:
        browser.close()
    frames = f1 - f0
    print("%s: %d robots, %.1f frames/s over %.1f s while playing, %.2f ms mean draw time per frame, "
          "%d bytes" % (args.html, robots, frames / (t1 - t0), t1 - t0, (r1 - r0) / max(1, frames),
                        os.path.getsize(args.html)))
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("check")
    c.add_argument("--bin", default="build/bin")
    c.add_argument("--scenario", required=True)
    c.add_argument("--robots", type=int)
    c.add_argument("--work", required=True)
    c.add_argument("--time", type=float, default=30)
    c.add_argument("--max-bytes", type=int)
    c.add_argument("plan_args", nargs="*", help="more cdr_plan arguments (after --)")
    s = sub.add_parser("screenshot")
    s.add_argument("--html", required=True)
    s.add_argument("--out", required=True)
    s.add_argument("--time", type=float)
    s.add_argument("--fraction", type=float, default=0.5)
    s.add_argument("--size", default="1000x700")
    s.add_argument("--option", action="append", default=[], help="ID=JSONVALUE, e.g. names=true")
    f = sub.add_parser("fps")
    f.add_argument("--html", required=True)
    f.add_argument("--seconds", type=float, default=3.0)
    f.add_argument("--speed", type=float, default=1.0)
    f.add_argument("--option", action="append", default=[], help="ID=JSONVALUE, e.g. trail='\"Infinity\"'")
    args = parser.parse_args()
    chromium = os.environ.get("CDR_CHROMIUM") or find_chromium()
    if not chromium:
        print("SKIP: no chromium on PATH (scripts/install-deps.sh installs Debian's chromium)")
        return SKIP
    return {"check": check, "screenshot": screenshot, "fps": fps}[args.command](args, chromium)


if __name__ == "__main__":
    sys.exit(main())
