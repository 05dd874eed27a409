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
import math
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
import export_checks  # noqa: E402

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
        self.runs = self.data["runs"]
        self.title = self.data["title"]
        self.scenario = self.runs[0]["scenario"]
        self.steps = max(int(r["steps"]) for r in self.runs)
        self.aoi = (float(self.data["fires"][0]["aoi"]["width_m"]), float(self.data["fires"][0]["aoi"]["height_m"]))
        g = self.data["fires"][0]["grid"]
        self.nx, self.ny, self.cell_m = int(g["nx"]), int(g["ny"]), float(g["cell_m"])
        self.first_burn = self._typed("I", g["first_burn"])

    def run_values(self, r, key):
        """Run r's quantised series uav.KEY dequantised (offset + scale x code; None: not finite)."""
        q = self.runs[r]["uav"][key]
        codes = self._typed("H", q["u16"])
        w, off, sc = int(q["width"]), q["offset"], q["scale"]
        return [None if c == 65535 else off[i % w] + sc[i % w] * c for i, c in enumerate(codes)]

    def fc(self, r):
        return self._typed("f", self.runs[r]["series"]["fc"])

    def boundary_frame(self, fire, K):
        """The cell set of fire's boundary frame shown at step K (the last with frame_steps <= K)."""
        b = self.data["fires"][fire]["boundary"]
        frames, counts = self._typed("I", b["frame_steps"]), self._typed("I", b["counts"])
        cells, every = self._typed("I", b["cells"]), int(b["keyframe_every"])
        f = max(i for i, k in enumerate(frames) if k <= K)
        at, cur = 0, set()
        for g in range(f + 1):
            removed, added = counts[2 * g], counts[2 * g + 1]
            if g % every == 0:
                cur = set()
            cur.difference_update(cells[at:at + removed])
            cur.update(cells[at + removed:at + removed + added])
            at += removed + added
        return cur

    def uncovered(self, r, K, positions=None):
        """Boundary cells at step K no live UAV of run r covers, computed here from the page's
        data: a point is covered within the horizontal radius = altitude (sim::MeasureCoverage)."""
        run = self.runs[r]
        n = int(run["uav_count"])
        p = positions if positions is not None else self.run_values(r, "p")
        live = []
        for u in range(n):
            c = run["uav"]["crashed_step"][u]
            if c >= 0 and K >= c:
                continue
            i = ((K - 1) * n + u) * 3
            live.append((p[i], p[i + 1], p[i + 2] * p[i + 2]))
        fire = self.data["fires"][run["fire"]]
        nx, cell = int(fire["grid"]["nx"]), float(fire["grid"]["cell_m"])
        out = set()
        cells = self.boundary_frame(run["fire"], K)
        for c in cells:
            x, y = (c % nx + 0.5) * cell, (c // nx + 0.5) * cell
            if not any((x - a) ** 2 + (y - b) ** 2 <= z2 for a, b, z2 in live):
                out.add(c)
        return out, len(cells)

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
        want = "firetrack replay - %s - step %d/%d" % (self.r.title, k, self.r.steps)
        title = opened = self.page.evaluate("document.title")
        require(title == want, "document.title is %r, want %r" % (title, want))
        # The title follows the step.
        set_step(self.page, k + 1)
        want = "firetrack replay - %s - step %d/%d" % (self.r.title, k + 1, self.r.steps)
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
        require(r.runs[0].get("dynamics") == want, "the file given as the %s run has dynamics %r"
                % (want, r.runs[0].get("dynamics")))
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
        if r.runs[0].get("series", {}).get("energy_idealised_j") is not None:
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
          return null; })()""" % int(r.runs[0]["uav_count"]))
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

    # ---- issue 26: charts that zoom, y axes that fit, hover, the map that explains coverage.
    def chart_box(self, key):
        r = self.page.evaluate("(() => { const c = document.querySelector('[data-series=%s] canvas'); "
                               "if (!c) return null; const b = c.getBoundingClientRect(); "
                               "return [b.left, b.top, b.width, b.height]; })()" % key)
        require(r is not None and r[2] > 100, "no [data-series=%s] canvas to use" % key)
        return r

    def check_chart_zoom(self):
        page, r = self.page, self.r
        hook(page, "resetView()")
        set_step(page, r.steps // 2)
        left, top, width, height = self.chart_box("fc")
        px0, px1 = left + 40, left + width - 6  # the plot's edges (charts.js kChartPad, CSS px at scale 1)
        x0, x1 = px0 + 0.3 * (px1 - px0), px0 + 0.6 * (px1 - px0)
        page.drag(x0, top + height / 2, x1, top + height / 2)
        page.next_frames(2)
        k0, k1 = hook(page, "view()")
        want0, want1 = 0.3 * r.steps, 0.6 * r.steps
        require(abs(k0 - want0) <= max(2, r.steps / (px1 - px0)) and abs(k1 - want1) <= max(2, r.steps / (px1 - px0)),
                "brushing 30-60 %% of the FC chart gave steps %s-%s, want about %.0f-%.0f" % (k0, k1, want0, want1))
        notes = ["brush -> steps %d-%d" % (k0, k1)]
        for key in ("fc", "energy", "altitude", "speed"):
            rng = hook(page, "chartRange(%s)" % json.dumps(key))
            require(rng and rng["k0"] == k0 and rng["k1"] == k1, "%s chart shows %s, not the brushed range" % (key, rng))
            ticks = rng["ticks"]
            for axis in ("x", "y"):
                step = ticks[axis + "Step"]
                mant = step / 10 ** math.floor(math.log10(step) + 1e-9)
                require(any(abs(mant - m) < 1e-6 for m in (1, 2, 2.5, 5)), "%s %s tick step %r is not 1, 2, 2.5 or 5 x 10^k" % (key, axis, step))
                for v in ticks[axis]:
                    require(abs(v / step - round(v / step)) < 1e-6, "%s %s tick %r is not a multiple of %r" % (key, axis, v, step))
            dt = float(r.runs[0]["dt_s"])
            require(all(k0 * dt - 1e-9 <= v <= k1 * dt + 1e-9 for v in ticks["x"]), "time ticks %s outside the range" % ticks["x"])
            require(len(ticks["x"]) >= 2, "%s chart has %d time ticks" % (key, len(ticks["x"])))
        notes.append("time ticks %s (step %g)" % (ticks["x"], ticks["xStep"]))
        page.double_click(px0 + 0.5 * (px1 - px0), top + height / 2)
        page.move(5, 5)  # off the chart: a hovered chart would move the map
        page.next_frames(2)
        back = hook(page, "view()")
        require(back == [0, r.steps], "a double-click left the view at %s, want [0, %d]" % (back, r.steps))
        notes.append("double-click -> %s" % back)
        return ", ".join(notes)

    def check_y_fit(self):
        page, r = self.page, self.r
        hook(page, "resetView()")
        hook(page, "setFullY(false)")
        set_step(page, r.steps // 2)
        fc = [v for v in r.fc(0) if v == v]
        rng = hook(page, "chartRange('fc')")
        require(rng["yMin"] <= min(fc) + 1e-6 and rng["yMax"] >= max(fc) - 1e-6,
                "the fitted FC axis %.4f-%.4f does not hold the data %.4f-%.4f" % (rng["yMin"], rng["yMax"], min(fc), max(fc)))
        require(rng["yMax"] - rng["yMin"] <= 2.5 * max(max(fc) - min(fc), 0.02),
                "the fitted FC axis %.4f-%.4f is much wider than the data %.4f-%.4f" % (rng["yMin"], rng["yMax"], min(fc), max(fc)))
        hook(page, "setFullY(true)")
        page.next_frames(2)
        full = hook(page, "chartRange('fc')")
        hook(page, "setFullY(false)")
        require(full["yMin"] == 0 and full["yMax"] == 1, "full y range of FC is %s-%s, want 0-1" % (full["yMin"], full["yMax"]))
        return "FC %.3f-%.3f drawn on %.3f-%.3f (full range: 0-1)" % (min(fc), max(fc), rng["yMin"], rng["yMax"])

    def check_hover(self):
        page, r = self.page, self.r
        hook(page, "resetView()")
        k = r.steps // 2
        set_step(page, k)
        left, top, width, height = self.chart_box("fc")
        px0, px1 = left + 40, left + width - 6
        page.move(px0 + 0.25 * (px1 - px0), top + height / 2)
        page.next_frames(2)
        shown = hook(page, "mapStep(0)")
        want = round(0.25 * r.steps)
        require(abs(shown - want) <= max(2, r.steps / (px1 - px0)), "hovering a quarter along the FC chart shows step %s on the map, want about %d" % (shown, want))
        text = hook(page, "chartRange('fc')")["value"]
        require(text.startswith("@"), "the FC chart's readout %r does not read the hovered time" % text)
        require(hook(page, "step()") == k, "hovering moved the cursor step itself")
        page.move(5, 5)
        page.next_frames(2)
        require(hook(page, "mapStep(0)") == k, "after the mouse left the chart the map shows step %s, not %d" % (hook(page, "mapStep(0)"), k))
        return "hover at 25 %% -> map step %d (readout %r); back to %d on leaving" % (shown, text[:40], k)

    def check_uncovered(self):
        page, r = self.page, self.r
        fc = r.fc(0)
        positions = r.run_values(0, "p")
        low = sorted(range(len(fc)), key=lambda i: fc[i])[:3]
        notes = []
        for i in low + [len(fc) - 1]:
            K = i + 1
            want, total = r.uncovered(0, K, positions)
            got = hook(page, "uncovered(0, %d)" % K)
            require(got["total"] == total, "step %d: the page counts %d boundary points, the data %d" % (K, got["total"], total))
            require(got["uncovered"] == len(want), "step %d: the page marks %d points uncovered, the data give %d" % (K, got["uncovered"], len(want)))
            require((len(want) > 0) == (fc[i] < 1.0), "step %d: FC %.6f but %d points uncovered" % (K, fc[i], len(want)))
            notes.append("K=%d FC %.3f: %d of %d uncovered" % (K, fc[i], len(want), total))
        # The last step against metrics.json's coverage_points_final (the run's own count).
        metrics = self.r.path.parent / "metrics.json"
        if metrics.is_file():
            m = json.loads(metrics.read_text())
            want, total = r.uncovered(0, r.steps, positions)
            frac = 1 - len(want) / total if total else 1.0
            require(abs(frac - m["coverage_points_final"]) <= 1.0 / max(1, total) + 1e-9,
                    "last step: %d of %d uncovered, metrics.json's coverage_points_final %r" % (len(want), total, m["coverage_points_final"]))
            notes.append("last step agrees with coverage_points_final %.4f" % m["coverage_points_final"])
        # Where FC < 1, the marked points show on the map: a dark ring 5 px around each.
        K = low[0] + 1
        if fc[low[0]] < 1.0:
            hook(page, "resetView()")
            set_step(page, K)
            pts = hook(page, "uncovered(0, %d)" % K)["points"][:20]
            canvas = [hook(page, "worldToCanvas(%r, %r)" % (x, y)) for x, y in pts]
            ring = read_pixels(page, [[c["x"] + 5, c["y"]] for c in canvas] + [[c["x"] - 5, c["y"]] for c in canvas])
            dark = sum(1 for px in ring if max(px[:3]) < 110)
            require(dark >= len(pts) // 2, "step %d: only %d of %d ring pixels around uncovered points are dark: %s" % (K, dark, len(ring), ring[:4]))
            notes.append("%d of %d ring pixels dark" % (dark, len(ring)))
        return "; ".join(notes)

    def check_vectors(self):
        page, r = self.page, self.r
        hook(page, "resetView()")
        k = r.steps // 2
        set_step(page, k)
        hook(page, "pick(0)")
        page.next_frames(2)
        p = hook(page, "uavPosition(0, %d)" % k)
        notes = []
        colours = {"v": (0, 85, 0), "sp": (232, 120, 20), "shaped": (150, 60, 200)}
        for key in ("v", "sp"):
            v = hook(page, "uavVector(%s, 0, %d)" % (json.dumps(key), k))
            speed = math.hypot(v[0], v[1])
            require(speed > 0.5, "UAV 0 flies %.2f m/s at step %d: no vector to see" % (speed, k))
            c = hook(page, "worldToCanvas(%r, %r)" % (p[0], p[1]))
            ux, uy = v[0] / speed, -v[1] / speed
            along = read_pixels(page, [[c["x"] + d * ux, c["y"] + d * uy] for d in (16, 20, 24, 28)])
            near = lambda px: any(sum(abs(px[i] - col[i]) for i in range(3)) < 90 for col in colours.values())
            hits = sum(1 for px in along if near(px))
            require(hits >= 2, "%s: pixels along UAV 0's vector are %s, not a vector colour" % (key, along))
            notes.append("%s %.2f m/s: %d of 4 pixels" % (key, speed, hits))
        return ", ".join(notes)

    def check_legend(self):
        page = self.page
        notes = []
        for w, h in ((VIEWPORT[0], VIEWPORT[1]), (800, 600)):
            page.send("Emulation.setDeviceMetricsOverride", {"width": w, "height": h, "deviceScaleFactor": 1, "mobile": False})
            page.next_frames(3)
            hook(page, "resetView()")
            page.evaluate("document.getElementById('reset-view').click()")
            page.next_frames(2)
            box = page.evaluate("""(() => {
              const h = window.firetrackReplay, l = document.getElementById('legend').getBoundingClientRect();
              const hint = document.getElementById('map-hint').getBoundingClientRect();
              const fire = JSON.parse(JSON.stringify(h.worldToClient(0, 0))), far = h.worldToClient(%r, %r);
              return {legend: [l.left, l.top, l.right, l.bottom], hint: [hint.left, hint.top, hint.right, hint.bottom],
                      aoi: [fire.x, far.y, far.x, fire.y]}; })()""" % (self.r.aoi[0], self.r.aoi[1]))
            overlap = lambda a, b: a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]
            require(not overlap(box["legend"], box["aoi"]), "%dx%d: the legend %s lies over the AOI %s" % (w, h, box["legend"], box["aoi"]))
            require(not overlap(box["legend"], box["hint"]), "%dx%d: the legend covers the map hint" % (w, h))
            notes.append("%dx%d clear" % (w, h))
        page.send("Emulation.setDeviceMetricsOverride", {"width": VIEWPORT[0], "height": VIEWPORT[1], "deviceScaleFactor": 1, "mobile": False})
        page.next_frames(3)
        opened = page.evaluate("document.getElementById('legend').getBoundingClientRect().width")
        x, y = element_centre(page, "#legend summary")
        page.click(x, y)
        page.next_frames(2)
        closed = page.evaluate("[document.getElementById('legend').open, document.getElementById('legend').getBoundingClientRect().width]")
        page.click(x, y)
        require(closed[0] is False and closed[1] < opened / 2, "clicking the legend's summary did not collapse it (%s, width %s of %s)" % (closed[0], closed[1], opened))
        notes.append("collapses to %.0f px" % closed[1])
        return ", ".join(notes)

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


# --------------------------------------------------------------------------- comparison
class CompareRun(Run):
    """A page of two or more runs (firetrack replay A B --out): one cursor, one map per run."""

    def check_both_in_step(self):
        page, r = self.page, self.r
        names = [x["name"] for x in r.runs]
        require(len(names) >= 2, "the comparison page holds %d run(s)" % len(names))
        notes = []
        for k in (r.steps // 3, r.steps - 1, 7):
            page.evaluate("location.hash = '#t=%d'" % k)
            page.wait_for("window.firetrackReplay.step() === %d" % k, 5)
            page.next_frames(2)
            shown = [hook(page, "mapStep(%d)" % i) for i in range(len(names))]
            require(all(x == k for x in shown), "#t=%d: the maps show steps %s" % (k, shown))
            title = page.evaluate("document.title")
            want = "firetrack replay - %s - step %d/%d" % (" vs ".join(names), k, r.steps)
            require(title == want, "#t=%d: title %r, want %r" % (k, title, want))
            notes.append("#t=%d: maps at %s" % (k, shown))
        listed = page.evaluate("Array.from(document.querySelectorAll('#runs li'), (li) => li.textContent)")
        for name, text in zip(names, listed):
            require(text.startswith(name + ":"), "the run list names %r, not %r" % (text[:40], name))
        # Each map draws its own run's UAVs: UAV u's dot on map i is where run i has it.
        k = r.steps // 2
        set_step(page, k)
        hook(page, "pick(0)")
        page.next_frames(2)
        for i in range(len(names)):
            u = 1 + i
            p = hook(page, "uavPosition(%d, %d, %d)" % (u, k, i))
            c = hook(page, "worldToCanvas(%r, %r, %d)" % (p[0], p[1], i))
            px = page.evaluate("""(() => { const m = window.firetrackReplay.mapCanvas(%d);
              const c = document.createElement('canvas'); c.width = 1; c.height = 1;
              const g = c.getContext('2d', {willReadFrequently: true});
              g.drawImage(m, Math.floor(%r), Math.floor(%r), 1, 1, 0, 0, 1, 1);
              return Array.from(g.getImageData(0, 0, 1, 1).data); })()""" % (i, c["x"], c["y"]))
            require(abs(px[0] - 0) < 40 and abs(px[1] - 85) < 40 and abs(px[2] - 0) < 40,
                    "map %d: UAV %d's dot at its own run's position is %s, not UAV green" % (i, u, px))
        notes.append("title %r; each map shows its own run's UAVs" % page.evaluate("document.title"))
        return "; ".join(notes)

    def check_overlay(self):
        page, r = self.page, self.r
        if len(r.data["fires"]) > 1:
            disabled = page.evaluate("document.getElementById('overlay').disabled")
            require(disabled, "runs of different fires can be overlaid")
            return "different fires: overlay disabled"
        k = r.steps // 2
        set_step(page, k)
        hook(page, "setOverlay(true)")
        page.next_frames(2)
        hidden = page.evaluate("Array.from(document.querySelectorAll('.map-cell'), (c) => c.hidden)")
        require(hidden[0] is False and all(hidden[1:]), "overlay: map cells hidden %s" % hidden)
        # Run 1's UAVs on map 0, in run 1's colour.
        colour = page.evaluate("getComputedStyle(document.querySelector('#runs li[data-run=\\'1\\'] .run-sw')).backgroundColor")
        want = [int(x) for x in re.findall(r"\d+", colour)[:3]]
        hits = 0
        for u in range(int(r.runs[1]["uav_count"])):
            p = hook(page, "uavPosition(%d, %d, 1)" % (u, k))
            c = hook(page, "worldToCanvas(%r, %r, 0)" % (p[0], p[1]))
            px = read_pixels(page, [[c["x"], c["y"]]])[0]
            hits += sum(abs(px[i] - want[i]) for i in range(3)) < 60
        hook(page, "setOverlay(false)")
        page.next_frames(2)
        require(hits >= int(r.runs[1]["uav_count"]) // 2, "overlay: only %d of run 1's UAV dots on map 0 have its colour %s" % (hits, want))
        shown = page.evaluate("Array.from(document.querySelectorAll('.map-cell'), (c) => c.hidden)")
        require(not any(shown), "after the overlay, map cells hidden %s" % shown)
        return "overlay hides the other maps; %d of run 1's dots in its colour %s on map 0; back to side by side" % (hits, want)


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
    ap.add_argument("--compare", help="a comparison page of two runs (firetrack replay A B --out FILE)")
    ap.add_argument("--large", help="replay.html of 120 UAVs x 6000 steps: its size and that it opens")
    ap.add_argument("--first-frame-only", action="store_true",
                    help="open each page and time its first frame, nothing else (bench/replay_first_frame.sh)")
    ap.add_argument("--screenshot-dir", help="save kinematic.png, rigid-body.png (and compare.png) here")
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
    warm_uri = warm.as_uri()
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
                if args.first_frame_only:
                    run_check(results, label, "7 first frame", run.check_first_frame)
                elif opened or hook_ready(run):
                    run_check(results, label, "2 #t=K and title", run.check_hash_and_title)
                    run_check(results, label, "3 play/pause", run.check_play_pause)
                    run_check(results, label, "4 canvas follows the fire", run.check_canvas_follows_fire)
                    run_check(results, label, "5 UAV panel", lambda: run.check_uav_panel(rigid))
                    run_check(results, label, "6 self-contained", run.check_self_contained)
                    run_check(results, label, "7 first frame", run.check_first_frame)
                    run_check(results, label, "9 chart brush and ticks", run.check_chart_zoom)
                    run_check(results, label, "10 y axis fits the data", run.check_y_fit)
                    run_check(results, label, "11 hover moves the map", run.check_hover)
                    run_check(results, label, "12 uncovered points", run.check_uncovered)
                    run_check(results, label, "13 picked UAV's vectors", run.check_vectors)
                    run_check(results, label, "14 legend off the AOI", run.check_legend)
                    run_check(results, label, "8 plain screenshot",
                              lambda: check_plain_screenshot(args.chromium, replay, replay.steps // 2))
                    run_check(results, label, "E1 export PNG", lambda: export_checks.check_png(run.page))
                    run_check(results, label, "E2 export clip", lambda: export_checks.check_clip(run.page, charts=rigid))
                    run_check(results, label, "E3 after the clip", lambda: export_checks.check_after_clip(run.page))
                    run_check(results, label, "E4 export buttons",
                              lambda: export_checks.check_downloads(run.page, replay.scenario))
                    run_check(results, label, "E5 export, no MediaRecorder",
                              lambda: export_checks.check_no_recorder(browser, replay.url))
                    if not rigid:  # independent of the file, so once
                        run_check(results, label, "E6 export, three maps", lambda: export_checks.check_many_maps(browser))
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
        if args.compare:
            run_compare(results, args, warm_uri)
        if args.large:
            run_large(results, args, warm_uri)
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


def run_page(results, label, replay, args, warm_uri, make, checks):
    print("== %s: %s (%s, %d steps, %.1f MiB)" % (label, replay.path, replay.title, replay.steps, replay.size / 2**20), flush=True)
    try:
        browser = cdp.Browser(args.chromium, *VIEWPORT)
    except Exception as e:
        results.append((label, "browser start", False, str(e)))
        print("FAIL %-10s browser start: %s" % (label, e), flush=True)
        return
    try:
        run = make(label, replay, browser, args.screenshot_dir, warm_uri)
        if run_check(results, label, "1 opens cleanly", run.check_opens_cleanly):
            for name, fn in ([("7 first frame", run.check_first_frame)] if args.first_frame_only else checks(run)):
                run_check(results, label, name, fn)
        else:
            results.append((label, "the rest", False, "skipped: the page did not open"))
    finally:
        browser.close()


def run_compare(results, args, warm_uri):
    replay = Replay(args.compare)

    def checks(run):
        out = [("C1 both maps in step", run.check_both_in_step), ("C2 overlay", run.check_overlay),
               ("C3 chart brush", run.check_chart_zoom), ("C4 uncovered points", run.check_uncovered),
               ("E1 export PNG", lambda: export_checks.check_png(run.page)),
               ("E2 export clip", lambda: export_checks.check_clip(run.page, charts=True)),
               ("6 self-contained", run.check_self_contained), ("7 first frame", run.check_first_frame)]
        if args.screenshot_dir:
            out.append(("screenshot", run.screenshot))
        return out + [("1b console stays clean", run.check_still_clean)]
    run_page(results, "compare", replay, args, warm_uri, CompareRun, checks)


def run_large(results, args, warm_uri):
    replay = Replay(args.large)
    n = int(replay.runs[0]["uav_count"])

    def size():
        require(replay.size < SIZE_LIMIT_BYTES, "%d bytes (%.2f MiB), limit 25 MiB" % (replay.size, replay.size / 2**20))
        return "%d UAVs x %d steps: %.2f MiB (UAV series every %d steps)" % (n, replay.steps, replay.size / 2**20,
                                                                            replay.runs[0]["uav"]["series_stride"])
    run_page(results, "large", replay, args, warm_uri, Run,
             lambda run: [("L1 size", size), ("7 first frame", run.check_first_frame),
                          ("12 uncovered points", run.check_uncovered), ("1b console stays clean", run.check_still_clean)])


def hook_ready(run):
    try:
        return run.page.evaluate("!!(window.firetrackReplay && window.firetrackReplay.ready)")
    except Exception:
        return False


if __name__ == "__main__":
    sys.exit(main())
