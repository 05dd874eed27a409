#!/usr/bin/env python3
"""Browser tests of replay.html (docs/design.md section 18) in headless Chromium over the DevTools
protocol (tests/browser/cdp.py). Standard library only.

usage: replay_browser_test.py --kinematic DIR_OR_HTML --rigid DIR_OR_HTML [--screenshot-dir D]
                              [--chromium PATH]

Each argument is a replay.html or a directory holding one (a `firetrack simulate --out`
directory). Every check prints its name and PASS/FAIL with the reason; the exit status is
0 when all pass and 1 otherwise (2 on bad usage). No check can hang: protocol calls have
deadlines and every check runs under an alarm of CHECK_TIMEOUT_S seconds.
"""

import argparse
import array
import base64
import html.parser
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import urllib.parse
import zlib
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import cdp  # noqa: E402

CHECK_TIMEOUT_S = 60          # per check
FIRST_FRAME_LIMIT_MS = 2000   # first complete draw, from navigation start (--first-frame-limit-ms)
SIZE_LIMIT_BYTES = 25 * 1024 * 1024
VIEWPORT = (1600, 900)
NEVER = 4294967295
DATA_OPEN = '<script type="application/json" id="replay-data">'
PART_OPEN = '<script type="application/json" data-replay-part>'


class CheckFailed(Exception):
    pass


class CheckTimeout(Exception):
    pass


def require(condition, message):
    if not condition:
        raise CheckFailed(message)


# --------------------------------------------------------------------------- the file
class Replay:
    """A replay.html on disk: its text and the decoded parts of its data the checks need."""

    def __init__(self, arg):
        p = Path(arg)
        if p.is_dir():
            p = p / "replay.html"
        if not p.is_file():
            raise SystemExit("replay_browser_test: no replay.html at %s" % arg)
        self.path = p.resolve()
        self.url = self.path.as_uri()
        self.size = self.path.stat().st_size
        self.text = self.path.read_text(encoding="utf-8")
        start = self.text.find(DATA_OPEN)
        if start < 0:
            raise SystemExit("replay_browser_test: %s has no %s block" % (p, DATA_OPEN))
        start += len(DATA_OPEN)
        end = self.text.find("</script>", start)
        self.data_spans = [(start, end)]
        # Optional continuation blocks right after it (viewer/README.md), in order.
        at = end + len("</script>")
        while True:
            while at < len(self.text) and self.text[at] in " \t\r\n":
                at += 1
            if not self.text.startswith(PART_OPEN, at):
                break
            s = at + len(PART_OPEN)
            e = self.text.find("</script>", s)
            self.data_spans.append((s, e))
            at = e + len("</script>")
        self.data = json.loads("".join(self.text[a:b] for a, b in self.data_spans))
        self.scenario = self.data["scenario"]
        self.steps = int(self.data["steps"])
        g = self.data["grid"]
        self.nx, self.ny, self.cell_m = int(g["nx"]), int(g["ny"]), float(g["cell_m"])
        self.first_burn = self._typed("I", g["first_burn"])

    @staticmethod
    def _typed(code, text):
        a = array.array(code)
        a.frombytes(base64.b64decode(text))
        if sys.byteorder != "little":
            a.byteswap()
        return a

    def cells(self, predicate, limit=400):
        """Centres [m] of cells whose 3x3 neighbourhood all satisfies predicate(first_burn),
        spread over the grid (every so many), at most `limit`."""
        nx, ny, fb = self.nx, self.ny, self.first_burn
        out = []
        for iy in range(1, ny - 1, 3):
            for ix in range(1, nx - 1, 3):
                if all(predicate(fb[(iy + dy) * nx + ix + dx]) for dy in (-1, 0, 1) for dx in (-1, 0, 1)):
                    out.append(((ix + 0.5) * self.cell_m, (iy + 0.5) * self.cell_m))
        if len(out) > limit:
            step = len(out) / limit
            out = [out[int(i * step)] for i in range(limit)]
        return out


# --------------------------------------------------------------------------- page helpers
def hook(page, expr):
    return page.evaluate("window.firetrackReplay." + expr)


def set_step(page, k):
    hook(page, "setStep(%d)" % k)
    page.next_frames(2)


def set_layer(page, name, on):
    # A real click on the checkbox when it must change (a DOM click toggles and fires change).
    page.evaluate("(() => { const b = document.getElementById('layer-%s'); if (b.checked !== %s) b.click(); })()"
                  % (name, "true" if on else "false"))


def element_centre(page, selector):
    r = page.evaluate("(() => { const e = document.querySelector(%s); if (!e) return null; "
                      "const r = e.getBoundingClientRect(); return [r.left + r.width / 2, r.top + r.height / 2, r.width, r.height]; })()"
                      % json.dumps(selector))
    require(r is not None and r[2] > 0 and r[3] > 0, "%s is missing or has no size" % selector)
    return r[0], r[1]


READ_PIXEL_JS = """
((points) => {
  // Pixels of #map at backing-store coordinates, read through a fresh 1x1 canvas per point
  // (willReadFrequently) so that the page's own canvas is never read back.
  const map = document.getElementById('map');
  return points.map(([x, y]) => {
    const c = document.createElement('canvas'); c.width = 1; c.height = 1;
    const g = c.getContext('2d', {willReadFrequently: true});
    g.drawImage(map, Math.floor(x), Math.floor(y), 1, 1, 0, 0, 1, 1);
    return Array.from(g.getImageData(0, 0, 1, 1).data);
  });
})(%s)
"""

ON_MAP_JS = """
((cells) => {
  // For each world point: its #map backing-store pixel, or null when it is off the canvas
  // or something else (legend, panel, hint) lies over it.
  const h = window.firetrackReplay, map = document.getElementById('map');
  return cells.map(([x, y]) => {
    const c = h.worldToCanvas(x, y), s = h.worldToClient(x, y);
    if (!(c.x >= 2 && c.y >= 2 && c.x < map.width - 2 && c.y < map.height - 2)) return null;
    for (const [dx, dy] of [[0, 0], [-6, -6], [6, 6], [-6, 6], [6, -6]]) {
      if (document.elementFromPoint(s.x + dx, s.y + dy) !== map) return null;
    }
    return [c.x, c.y];
  });
})(%s)
"""


def read_pixels(page, points):
    return page.evaluate(READ_PIXEL_JS % json.dumps(points))


def on_map(page, cells):
    return page.evaluate(ON_MAP_JS % json.dumps(cells))


CHART_JS = """
((key) => {
  // Whether [data-series=key] is present and visible, and how many of its canvas pixels
  // carry colour (a saturated pixel: max - min channel > 60), against the canvas height.
  const e = document.querySelector('[data-series="' + key + '"]');
  if (!e) return {present: false};
  const r = e.getBoundingClientRect(), st = getComputedStyle(e);
  const visible = r.width > 0 && r.height > 0 && st.display !== 'none' && st.visibility !== 'hidden' && !e.hidden;
  const cv = e.querySelector('canvas');
  let coloured = 0;
  if (cv && cv.width && cv.height) {
    const c = document.createElement('canvas'); c.width = cv.width; c.height = cv.height;
    const g = c.getContext('2d', {willReadFrequently: true});
    g.drawImage(cv, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    for (let i = 0; i < d.length; i += 4) {
      const mx = Math.max(d[i], d[i + 1], d[i + 2]), mn = Math.min(d[i], d[i + 1], d[i + 2]);
      if (d[i + 3] > 0 && mx - mn > 60) ++coloured;
    }
  }
  return {present: true, visible: visible, coloured: coloured, height: cv ? cv.height : 0, text: e.textContent};
})(%s)
"""


def png_pixels(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA PNG, read with zlib only."""
    data = Path(path).read_bytes()
    require(data[:8] == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % path)
    at, idat, width, height, channels = 8, b"", 0, 0, 0
    while at < len(data):
        length = int.from_bytes(data[at:at + 4], "big")
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big")
            require(body[8] == 8 and body[9] in (2, 6) and body[12] == 0, "PNG: only 8-bit RGB/RGBA, not interlaced")
            channels = 3 if body[9] == 2 else 4
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), width * channels, [], bytearray(width * channels)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], (prev[i - channels] if i >= channels else 0)
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        prev = line
    return width, height, rows


def check_plain_screenshot(chromium, replay, k):
    """Chromium's own --screenshot of URL#t=K, as a user or a checker would take it: the map
    shows the fire (boundary red and burnt orange pixels) and coverage circles (green)."""
    with tempfile.TemporaryDirectory(prefix="firetrack-shot-") as tmp:
        shot = Path(tmp) / "shot.png"
        cmd = [chromium or os.environ.get("CHROMIUM", cdp.DEFAULT_CHROMIUM), "--headless=new", "--no-sandbox",
               "--no-first-run", "--user-data-dir=" + str(Path(tmp) / "profile"), "--window-size=%d,%d" % VIEWPORT,
               "--screenshot=" + str(shot), replay.url + "#t=%d" % k]
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60, check=False)
        require(shot.is_file(), "chromium --screenshot wrote nothing")
        width, height, rows = png_pixels(shot)
    red = burnt = green = 0
    for row in rows[:int(height * 0.9)]:                # above the controls
        for r, g, b in row[:int(width * 0.7)]:          # the map, left of the panel
            red += r > 200 and g < 60 and b < 60
            burnt += 150 < r < 230 and 60 < g < 140 and b < 90
            green += g > 100 and r < 60 and b < 60
    require(red > 200 and burnt > 200 and green > 200,
            "screenshot of #t=%d looks blank: %d red, %d burnt, %d green pixels" % (k, red, burnt, green))
    return "#t=%d: %d boundary-red, %d burnt, %d green pixels on the map" % (k, red, burnt, green)


def chart(page, key):
    return page.evaluate(CHART_JS % json.dumps(key))


# --------------------------------------------------------------------------- the checks
class Run:
    """All checks for one replay file in one browser tab."""

    def __init__(self, label, replay, browser, screenshot_dir, warm_url):
        self.label = label
        self.r = replay
        self.browser = browser
        self.page = browser.new_page(*VIEWPORT)
        self.screenshot_dir = screenshot_dir
        self.warm_url = warm_url
        self.load = {}

    def console_problems(self):
        problems = []
        for e in self.page.events():
            m, p = e["method"], e.get("params", {})
            if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "warning", "assert"):
                text = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
                problems.append("console.%s: %s" % (p["type"], text))
            elif m == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                problems.append("uncaught exception: %s" % (d.get("exception", {}).get("description") or d.get("text")))
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") in ("error", "warning"):
                en = p["entry"]
                problems.append("log %s (%s): %s %s" % (en["level"], en.get("source"), en.get("text"), en.get("url", "")))
        return problems

    # 1 + 2 + 7 share the first load: at #t=steps/2.
    def check_opens_cleanly(self):
        k = self.r.steps // 2
        # Warm the browser's file:// renderer with a tiny page, so that the timing below is
        # the replay's and not Chromium's process start-up.
        self.page.navigate(self.warm_url)
        t0 = time.monotonic()
        self.page.navigate("%s#t=%d" % (self.r.url, k), timeout_s=40)
        ready = self.page.wait_for("window.firetrackReplay && window.firetrackReplay.ready === true", 30, 0.01)
        self.load["wall_ms"] = (time.monotonic() - t0) * 1000
        self.load["first_frame_ms"] = hook(self.page, "firstFrameMs")
        self.load["timings"] = hook(self.page, "timings")
        self.browser.drain(1.0)  # let anything late (timers, resize redraws) report
        require(ready, "the page never became ready")
        err = self.page.evaluate("(() => { const e = document.getElementById('error'); return e && !e.hidden ? e.textContent : ''; })()")
        require(not err, "the page shows an error: %s" % err)
        problems = self.console_problems()
        require(not problems, "; ".join(problems))
        return "no console error/warning, no exception"

    def check_hash_and_title(self):
        k = self.r.steps // 2
        step = hook(self.page, "step()")
        require(step == k, "#t=%d opened at step %s" % (k, step))
        require(hook(self.page, "steps") == self.r.steps, "firetrackReplay.steps != %d" % self.r.steps)
        want = "firetrack replay - %s - step %d/%d" % (self.r.scenario, k, self.r.steps)
        title = opened = self.page.evaluate("document.title")
        require(title == want, "document.title is %r, want %r" % (title, want))
        # The title follows the step.
        set_step(self.page, k + 1)
        want = "firetrack replay - %s - step %d/%d" % (self.r.scenario, k + 1, self.r.steps)
        title = self.page.evaluate("document.title")
        require(title == want, "after setStep(%d) document.title is %r, want %r" % (k + 1, title, want))
        set_step(self.page, k)
        return "step %d, title %r, follows setStep" % (k, opened)

    def check_play_pause(self):
        page = self.page
        k0 = self.r.steps // 4
        set_step(page, k0)
        x, y = element_centre(page, "#play")
        page.click(x, y)
        deadline = time.monotonic() + 2.0
        advanced = False
        while time.monotonic() < deadline:
            if hook(page, "step()") > k0:
                advanced = True
                break
            self.browser.drain(0.05)
        require(advanced, "the step did not advance within 2 s of clicking #play")
        require(hook(page, "playing()") is True, "playing() is not true while playing")
        page.click(x, y)
        require(hook(page, "playing()") is False, "playing() still true after clicking #play again")
        a = hook(page, "step()")
        self.browser.drain(0.4)
        b = hook(page, "step()")
        require(a == b, "the step moved from %d to %d after pause" % (a, b))
        # Keyboard: space plays and pauses, arrows step (shift: 10), Home/End.
        page.evaluate("document.activeElement && document.activeElement.blur()")
        set_step(page, k0)
        page.press(" ")
        self.browser.drain(0.5)
        page.press(" ")
        c = hook(page, "step()")
        require(c > k0 and hook(page, "playing()") is False,
                "space bar: step %d -> %d, playing %s (want it to advance, then stop)" % (k0, c, hook(page, "playing()")))
        set_step(page, k0)
        for key, shift, want in (("ArrowRight", False, k0 + 1), ("ArrowRight", True, k0 + 11),
                                 ("ArrowLeft", False, k0 + 10), ("ArrowLeft", True, k0),
                                 ("End", False, self.r.steps), ("Home", False, 0)):
            page.press(key, shift)
            got = hook(page, "step()")
            require(got == want, "%s%s: step %d, want %d" % ("shift+" if shift else "", key, got, want))
        return "advanced to %d within 2 s, paused at %d; space, arrows, Home/End work" % (a, b)

    def check_canvas_follows_fire(self):
        page, r = self.page, self.r
        k1, k2 = r.steps // 4, (3 * r.steps) // 4
        page.evaluate("document.getElementById('reset-view').click()")
        # Only the burnt area: UAV layers and boundary off, so that only the fire can differ.
        for name in ("boundary", "circles", "tracks", "uavs"):
            set_layer(page, name, False)
        set_layer(page, "burnt", True)
        try:
            grows = r.cells(lambda fb: k1 < fb <= k2)
            still = r.cells(lambda fb: fb == NEVER or fb <= k1)
            require(grows, "no cell burns between steps %d and %d in the data" % (k1, k2))
            require(still, "no cell keeps its state between steps %d and %d in the data" % (k1, k2))
            set_step(page, k1)
            g_px = [p for p in on_map(page, grows) if p]
            s_px = [p for p in on_map(page, still) if p]
            require(g_px, "no cell that burns between %d and %d is visible on #map" % (k1, k2))
            require(s_px, "no cell that keeps its state is visible on #map")
            g_px, s_px = g_px[:: max(1, len(g_px) // 20)][:20], s_px[:: max(1, len(s_px) // 20)][:20]
            before = read_pixels(page, g_px + s_px)
            set_step(page, k2)
            after = read_pixels(page, g_px + s_px)
        finally:
            for name in ("boundary", "circles", "tracks", "uavs"):
                set_layer(page, name, True)
        n = len(g_px)
        changed = [i for i in range(n) if before[i][:3] != after[i][:3]]
        require(len(changed) == n, "%d of %d cells that burn between steps %d and %d look the same "
                "(e.g. pixel %s: %s at both)" % (n - len(changed), n, k1, k2,
                                                 [round(v) for v in g_px[0]], before[0]))
        same = [i for i in range(n, len(before)) if before[i][:3] == after[i][:3]]
        require(len(same) == len(before) - n, "%d of %d cells that keep their state changed colour "
                "between steps %d and %d" % (len(before) - n - len(same), len(before) - n, k1, k2))
        return "%d growing cells changed (e.g. %s -> %s), %d others unchanged" % (
            n, before[0][:3], after[0][:3], len(same))

    def check_uav_panel(self, rigid):
        page, r = self.page, self.r
        want = "rigid-body" if rigid else "kinematic"
        require(r.data.get("dynamics") == want, "the file given as the %s run has dynamics %r"
                % (want, r.data.get("dynamics")))
        k = r.steps // 2
        set_step(page, k)
        page.evaluate("(() => { const s = document.getElementById('uav-picker'); s.value = '0'; "
                      "s.dispatchEvent(new Event('change')); })()")
        page.next_frames(2)
        require(hook(page, "picked()") == 0, "the picker did not pick UAV 0")
        notes = []
        for key in ("fc", "energy", "altitude", "speed", "power", "soc"):
            c = chart(page, key)
            if key in ("power", "soc") and not rigid and not c["present"]:
                notes.append("%s: none" % key)
                continue
            require(c["present"], "no [data-series=%s] chart" % key)
            require(c["visible"], "[data-series=%s] is not visible" % key)
            require(c["coloured"] > 2 * c["height"], "[data-series=%s] looks blank (%d coloured pixels)" % (key, c["coloured"]))
            notes.append("%s: %d px" % (key, c["coloured"]))
        speed = chart(page, "speed")
        require("setpoint" in speed["text"], "the speed chart does not show the setpoint")
        if r.data.get("series", {}).get("energy_idealised_j") is not None:
            e = chart(page, "energy")
            require("idealised" in e["text"] and "physical" in e["text"],
                    "the energy chart does not name both idealised and physical: %r" % e["text"])
        tilt = chart(page, "tilt")
        note = page.evaluate("(() => { const n = document.querySelector('[data-note=tilt]'); "
                             "return n && n.getBoundingClientRect().height > 0 ? n.textContent : null; })()")
        if rigid:
            require(tilt["present"] and tilt["visible"], "the rigid-body run shows no tilt chart")
            require(tilt["coloured"] > 2 * tilt["height"], "the tilt chart looks blank")
            notes.append("tilt: %d px" % tilt["coloured"])
        else:
            require(not (tilt["present"] and tilt["visible"]), "the kinematic run shows a tilt chart")
            notes.append("tilt: none" + (", note %r" % note if note else ""))
        # Picking by clicking a UAV on the map: one that is alone on screen.
        target = page.evaluate("""(() => {
          const h = window.firetrackReplay, map = document.getElementById('map'), K = h.step();
          const pts = [];
          for (let u = 0; u < %d; ++u) { const p = h.uavPosition(u, K); pts.push(h.worldToClient(p[0], p[1])); }
          for (let u = 1; u < pts.length; ++u) {
            const alone = pts.every((q, v) => v === u || Math.hypot(q.x - pts[u].x, q.y - pts[u].y) > 30);
            if (alone && document.elementFromPoint(pts[u].x, pts[u].y) === map) return [u, pts[u].x, pts[u].y];
          }
          return null; })()""" % int(r.data["uav_count"]))
        if target is None:
            notes.append("map click: no lone UAV on screen to click")
        else:
            u, x, y = target
            page.click(x, y)
            page.next_frames(1)
            got = hook(page, "picked()")
            sel = page.evaluate("document.getElementById('uav-picker').value")
            require(got == u and sel == str(u), "clicking UAV %d on the map picked %s (picker %s)" % (u, got, sel))
            notes.append("map click picked UAV %d" % u)
            page.evaluate("(() => { const s = document.getElementById('uav-picker'); s.value = '0'; "
                          "s.dispatchEvent(new Event('change')); })()")
        return ", ".join(notes)

    def check_self_contained(self):
        r = self.r
        require(r.size < SIZE_LIMIT_BYTES, "%d bytes, limit %d (25 MiB)" % (r.size, SIZE_LIMIT_BYTES))
        outside, at = [], 0
        for a, b in r.data_spans:
            outside.append(r.text[at:a])
            at = b
        outside = "".join(outside) + r.text[at:]
        for bad in ("http://", "https://", "@import", "url("):
            where = r.text.find(bad)  # base64 cannot contain any of these
            require(where < 0, "the file contains %r at offset %d: %r" % (bad, where, r.text[max(0, where - 40): where + 40]))

        class Tags(html.parser.HTMLParser):
            def __init__(self):
                super().__init__()
                self.refs = []

            def handle_starttag(self, tag, attrs):
                for name, value in attrs:
                    if name in ("src", "href", "action", "srcset", "poster", "data") and value is not None:
                        self.refs.append((tag, name, value))

        tags = Tags()
        tags.feed(outside)
        external = [t for t in tags.refs if not (t[2].startswith("data:") or t[2].startswith("#"))]
        require(not external, "references outside the file: %s" % external)
        require(re.search(r"<script[^>]*\bsrc\s*=", outside) is None, "a <script src=...>")
        require(re.search(r"<link\b", outside, re.I) is None, "a <link> element")
        own = urllib.parse.urldefrag(r.url)[0]
        requests = [e["params"]["request"]["url"] for e in self.page.events("Network.requestWillBeSent")]
        others = [u for u in requests if urllib.parse.urldefrag(u)[0] not in (own, urllib.parse.urldefrag(self.warm_url)[0])
                  and not u.startswith("data:")]
        require(not others, "requests besides the file itself: %s" % others[:5])
        return "%.1f MiB, no external reference, %d request(s), all the file itself" % (r.size / 2**20, len(requests))

    def check_first_frame(self):
        ms = self.load.get("first_frame_ms")
        require(isinstance(ms, (int, float)), "firstFrameMs is %r" % ms)
        t = self.load.get("timings") or {}
        detail = ", ".join("%s %.0f" % (k, v) for k, v in t.items() if isinstance(v, (int, float)))
        msg = "firstFrameMs %.0f ms, navigation -> ready %.0f ms wall (%s)" % (ms, self.load["wall_ms"], detail)
        require(ms <= FIRST_FRAME_LIMIT_MS, msg + ": over %d ms" % FIRST_FRAME_LIMIT_MS)
        return msg

    def check_still_clean(self):
        self.browser.drain(0.3)
        problems = self.console_problems()
        require(not problems, "; ".join(problems))
        return "none after all interactions"

    def screenshot(self):
        page, r = self.page, self.r
        page.evaluate("document.getElementById('reset-view').click()")
        set_step(page, r.steps // 2)
        page.evaluate("(() => { const s = document.getElementById('uav-picker'); s.value = '0'; "
                      "s.dispatchEvent(new Event('change')); })()")
        page.next_frames(2)
        out = Path(self.screenshot_dir) / ("%s.png" % self.label)
        page.screenshot(str(out))
        return str(out)


# --------------------------------------------------------------------------- runner
def _alarm(signum, frame):
    raise CheckTimeout("timed out after %d s" % CHECK_TIMEOUT_S)


def run_check(results, label, name, fn):
    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(CHECK_TIMEOUT_S)
    t = time.monotonic()
    try:
        detail = fn()
        ok = True
    except CheckFailed as e:
        ok, detail = False, str(e)
    except Exception as e:  # a protocol error, a timeout, a crash: the check fails, clearly
        ok, detail = False, "%s: %s" % (type(e).__name__, e)
    finally:
        signal.alarm(0)
    results.append((label, name, ok, detail))
    print("%s %-10s %-28s %s  (%.1f s)" % ("PASS" if ok else "FAIL", label, name, detail, time.monotonic() - t),
          flush=True)
    return ok


def main(argv=None):
    global FIRST_FRAME_LIMIT_MS
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--kinematic", required=True, help="replay.html of a kinematic run, or its directory")
    ap.add_argument("--rigid", required=True, help="replay.html of a rigid-body run, or its directory")
    ap.add_argument("--screenshot-dir", help="save kinematic.png and rigid-body.png here")
    ap.add_argument("--chromium", default=None, help="browser binary (default: $CHROMIUM or /usr/bin/chromium)")
    ap.add_argument("--first-frame-limit-ms", type=float, default=FIRST_FRAME_LIMIT_MS,
                    help="check 7's limit (default 2000, the issue's target; CTest passes a looser guard, "
                         "bench/replay_first_frame.sh measures the target)")
    args = ap.parse_args(argv)
    FIRST_FRAME_LIMIT_MS = args.first_frame_limit_ms
    files = [("kinematic", Replay(args.kinematic), False), ("rigid-body", Replay(args.rigid), True)]
    if args.screenshot_dir:
        os.makedirs(args.screenshot_dir, exist_ok=True)
    results = []
    warm_dir = tempfile.mkdtemp(prefix="firetrack-warm-")
    warm = Path(warm_dir) / "warm.html"
    warm.write_text("<!DOCTYPE html><title>warm-up</title><p>warm-up</p>\n")
    try:
        for label, replay, rigid in files:
            print("== %s: %s (%s, %d steps, %.1f MiB)" % (label, replay.path, replay.scenario, replay.steps,
                                                           replay.size / 2**20), flush=True)
            browser = None
            try:
                browser = cdp.Browser(args.chromium, *VIEWPORT)
                run = Run(label, replay, browser, args.screenshot_dir, warm.as_uri())
            except Exception as e:
                results.append((label, "browser start", False, str(e)))
                print("FAIL %-10s browser start: %s" % (label, e), flush=True)
                if browser:
                    browser.close()
                continue
            try:
                opened = run_check(results, label, "1 opens cleanly", run.check_opens_cleanly)
                if opened or hook_ready(run):
                    run_check(results, label, "2 #t=K and title", run.check_hash_and_title)
                    run_check(results, label, "3 play/pause", run.check_play_pause)
                    run_check(results, label, "4 canvas follows the fire", run.check_canvas_follows_fire)
                    run_check(results, label, "5 UAV panel", lambda: run.check_uav_panel(rigid))
                    run_check(results, label, "6 self-contained", run.check_self_contained)
                    run_check(results, label, "7 first frame", run.check_first_frame)
                    run_check(results, label, "8 plain screenshot",
                              lambda: check_plain_screenshot(args.chromium, replay, replay.steps // 2))
                    if args.screenshot_dir:
                        run_check(results, label, "screenshot", run.screenshot)
                    run_check(results, label, "1b console stays clean", run.check_still_clean)
                else:
                    results.append((label, "2-7", False, "skipped: the page did not open"))
                    print("FAIL %-10s 2-7 skipped: the page did not open" % label, flush=True)
            finally:
                if any(not ok for lab, _, ok, _ in results if lab == label):
                    # Chromium's stderr without its D-Bus complaints (no bus in a container).
                    tail = "\n".join(l for l in browser.log_tail(6000).splitlines()
                                     if "dbus" not in l and l.strip() not in ("", "error type:"))[-1500:]
                    if tail:
                        print("   chromium stderr (tail):\n   " + tail.replace("\n", "\n   "), flush=True)
                browser.close()
    finally:
        try:
            warm.unlink()
            os.rmdir(warm_dir)
        except OSError:
            pass
    failed = [x for x in results if not x[2]]
    print("== %d checks, %d failed" % (len(results), len(failed)))
    for label, name, _, detail in failed:
        print("FAILED %s %s: %s" % (label, name, detail))
    return 1 if failed else 0


def hook_ready(run):
    try:
        return run.page.evaluate("!!(window.firetrackReplay && window.firetrackReplay.ready)")
    except Exception:
        return False


if __name__ == "__main__":
    sys.exit(main())
