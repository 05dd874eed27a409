"""Browser checks of the replay page's export (viewer/export.js): the PNG of the current frame,
a WebM clip recorded with MediaRecorder, the page afterwards, and the buttons' downloads.
Standard library only; used by replay_browser_test.py, one run_check per check:

    check_png(page)                the PNG's size is the composed layout's, it shows the map
                                   (boundary red, coverage green) pixel for pixel, and the charts
    check_clip(page, charts)       45 frames at 30 fps: a WebM (EBML magic, DocType webm) whose
                                   blocks, parsed here, are the 45 frames and last 45 / 30 s
    check_after_clip(page)         the page plays again, its buttons are back, no console error
    check_downloads(page, scenario) the PNG button, and the record button stopped early, save
                                   firetrack-SCENARIO-step-K.png and ...-steps-A-B.webm
    check_no_recorder(browser, url) in a tab without MediaRecorder the record button is
                                   disabled and says why; PNG still works
    check_many_maps(browser)       export.js alone with three labelled maps (the comparison
                                   page's case): side by side, scaled to 1920 px, and a clip

Each takes a cdp.Page (tests/browser/cdp.py) of a loaded replay.html (check_no_recorder,
check_many_maps: the cdp.Browser; they open their own tab) and returns a one-line summary or
raises ExportCheckFailed. The WebM reader (webm_frames) is separate so it can be
used on its own: `python3 export_checks.py CLIP.webm` prints what it finds.
"""

import base64
import json
import os
import struct
import sys
import tempfile
import time
import zlib

CLIP_FRAMES = 45
CLIP_FPS = 30
# The clip's duration (first to last frame's timestamp, plus one frame) against frames / fps.
# MediaRecorder stamps frames with their capture times (less the time paused, which export.js
# uses to leave out the encoder's start-up), so the duration is the recording's wall time.
# Measured on the shared 2-core VM (Chromium 156, 45 frames at 30 fps, 1236x856 and 1598x856):
# when the page kept its schedule, 1517-1549 ms against 1500 ms (+1.1 to +3.3 %); under a
# load of 2-3 (other builds) composing and encoding could not keep 30 fps and the clips
# lasted 2.4-3.1 s, within 0.4-3.1 % of the page's own span of frame requests. So the
# duration is held to DURATION_TOLERANCE of frames / fps when the page kept its schedule (it
# reports how late its frames came: timing.maxLateMs under one frame, and no back-pressure
# wait), and otherwise to DURATION_TOLERANCE of that span (timing.framesMs + one frame).
# 20 % is six times the largest deviation measured.
DURATION_TOLERANCE = 0.20


class ExportCheckFailed(Exception):
    pass


def require(condition, message):
    if not condition:
        raise ExportCheckFailed(message)


def hook(page, expr, await_promise=False, timeout_s=15.0):
    return page.evaluate("window.firetrackReplay." + expr, await_promise=await_promise, timeout_s=timeout_s)


# --------------------------------------------------------------------------- PNG
def png_decode(data):
    """(width, height, rows): rows[y] a bytes object of R, G, B per pixel, for an 8-bit RGB or
    RGBA non-interlaced PNG, decoded with zlib only (all five filters)."""
    require(data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG (starts %r)" % data[:8])
    at, idat, width, height, channels = 8, [], 0, 0, 0
    while at + 8 <= len(data):
        length = int.from_bytes(data[at:at + 4], "big")
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big")
            require(body[8] == 8 and body[9] in (2, 6) and body[12] == 0,
                    "PNG: only 8-bit RGB/RGBA, not interlaced (bit depth %d, colour type %d)" % (body[8], body[9]))
            channels = 3 if body[9] == 2 else 4
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
        at += 12 + length
    require(width > 0 and height > 0, "PNG without IHDR")
    raw, stride, n = zlib.decompress(b"".join(idat)), width * channels, channels
    require(len(raw) == height * (stride + 1), "PNG: %d bytes of pixel data, want %d" % (len(raw), height * (stride + 1)))
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(n, stride):
                line[i] = (line[i] + line[i - n]) & 255
        elif f == 2:
            line = bytearray((a + b) & 255 for a, b in zip(line, prev))
        elif f == 3:
            for i in range(stride):
                line[i] = (line[i] + ((line[i - n] if i >= n else 0) + prev[i]) // 2) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - n] if i >= n else 0
                b = prev[i]
                c = prev[i - n] if i >= n else 0
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        else:
            require(f == 0, "PNG: filter type %d in row %d" % (f, y))
        rows.append(bytes(line) if n == 3 else bytes(v for i, v in enumerate(line) if i % 4 != 3))
        prev = line
    return width, height, rows


def count_colours(rows, x0, y0, x1, y1):
    """Boundary-red, coverage-green and burnt-orange pixels in [x0, x1) x [y0, y1), with
    replay_browser_test.check_plain_screenshot's thresholds."""
    red = green = burnt = 0
    for row in rows[y0:y1]:
        px = row[3 * x0:3 * x1]
        for i in range(0, len(px), 3):
            r, g, b = px[i], px[i + 1], px[i + 2]
            red += r > 200 and g < 60 and b < 60
            green += g > 100 and r < 60 and b < 60
            burnt += 150 < r < 230 and 60 < g < 140 and b < 90
    return red, green, burnt


def coloured(rows, x0, y0, x1, y1):
    """Saturated pixels (max - min channel > 60), as replay_browser_test's chart check counts."""
    n = 0
    for row in rows[y0:y1]:
        px = row[3 * x0:3 * x1]
        for i in range(0, len(px), 3):
            n += max(px[i:i + 3]) - min(px[i:i + 3]) > 60
    return n


# The page's canvases as export.js takes them: the map(s) and the charts in the panel.
CANVASES_JS = """(() => {
  const vis = (c) => c.getBoundingClientRect().width > 0;
  return {maps: Array.from(document.querySelectorAll('canvas.map')).filter(vis).map((c) => [c.width, c.height]),
          charts: Array.from(document.querySelectorAll('#panel .chart canvas')).filter(vis).map((c) => [c.width, c.height])};
})()"""

# RGB of #map at backing-store points, through a fresh 1x1 canvas each (the page's canvas is
# never read back itself).
MAP_PIXELS_JS = """((points) => {
  const map = document.getElementById('map');
  return points.map(([x, y]) => {
    const c = document.createElement('canvas'); c.width = 1; c.height = 1;
    const g = c.getContext('2d', {willReadFrequently: true});
    g.drawImage(map, x, y, 1, 1, 0, 0, 1, 1);
    return Array.from(g.getImageData(0, 0, 1, 1).data).slice(0, 3);
  });
})(%s)"""


def check_png(page):
    """exportPng without and with the charts: the PNG's size is exportLayout's (even, the
    canvases' backing-store sizes times its scale), the map slot shows boundary red and
    coverage green and, at scale 1, is the #map canvas pixel for pixel; each chart slot is
    drawn; the caption strip holds text."""
    notes = []
    canvases = page.evaluate(CANVASES_JS)
    require(canvases["maps"], "no visible #map canvas")
    for charts in (False, True):
        arg = "{charts: %s}" % ("true" if charts else "false")
        layout = hook(page, "exportLayout(%s)" % arg)
        t = time.monotonic()
        r = hook(page, "exportPng(%s)" % arg, await_promise=True, timeout_s=30)
        png_ms = (time.monotonic() - t) * 1000
        require(r["dataUrl"].startswith("data:image/png;base64,"), "exportPng's dataUrl is not a PNG: %r" % r["dataUrl"][:40])
        data = base64.b64decode(r["dataUrl"].split(",", 1)[1])
        width, height, rows = png_decode(data)
        require((width, height) == (r["width"], r["height"]) == (layout["width"], layout["height"]),
                "PNG %dx%d, exportPng says %dx%d, layout %dx%d" % (width, height, r["width"], r["height"],
                                                                layout["width"], layout["height"]))
        require(width % 2 == 0 and height % 2 == 0, "odd size %dx%d" % (width, height))
        s = layout["scale"]
        maps = [q for q in layout["slots"] if q["kind"] == "map"]
        chart_slots = [q for q in layout["slots"] if q["kind"] == "chart"]
        require([[q["srcW"], q["srcH"]] for q in maps] == canvases["maps"],
                "map slots %s, the page's maps %s" % ([[q["srcW"], q["srcH"]] for q in maps], canvases["maps"]))
        want_charts = canvases["charts"] if charts else []
        require([[q["srcW"], q["srcH"]] for q in chart_slots] == want_charts,
                "chart slots %s, the page's charts %s" % ([[q["srcW"], q["srcH"]] for q in chart_slots], want_charts))
        for q in layout["slots"]:
            require(abs(q["w"] - q["srcW"] * s) < 1e-6 and abs(q["h"] - q["srcH"] * s) < 1e-6,
                    "a %s slot of %gx%g for a %dx%d canvas at scale %g" % (q["kind"], q["w"], q["h"], q["srcW"], q["srcH"], s))
            require(q["x"] >= 0 and q["y"] >= 0 and q["x"] + q["w"] <= width + 1e-6 and q["y"] + q["h"] <= height + 1e-6,
                    "a %s slot %s outside the %dx%d image" % (q["kind"], q, width, height))
        for a in range(len(layout["slots"])):
            for b in range(a):
                p, q = layout["slots"][a], layout["slots"][b]
                require(p["x"] >= q["x"] + q["w"] or q["x"] >= p["x"] + p["w"] or
                        p["y"] >= q["y"] + q["h"] or q["y"] >= p["y"] + p["h"], "slots overlap: %s and %s" % (p, q))
        m = maps[0]
        x0, y0 = int(round(m["x"])), int(round(m["y"]))
        x1, y1 = int(m["x"] + m["w"]), int(m["y"] + m["h"])
        red, green, burnt = count_colours(rows, x0, y0, x1, y1)
        require(red > 200 and green > 200, "the map in the PNG looks blank: %d boundary-red, %d coverage-green pixels"
                % (red, green))
        exact = ""
        if s == 1:
            w, h = m["srcW"], m["srcH"]
            pts = [[(37 * i) % w, (91 * i + 13) % h] for i in range(300)]
            live = page.evaluate(MAP_PIXELS_JS % json.dumps(pts))
            off = [(p, list(rows[y0 + p[1]][3 * (x0 + p[0]):3 * (x0 + p[0]) + 3]), v)
                   for p, v in zip(pts, live) if max(abs(a - b) for a, b in zip(rows[y0 + p[1]][3 * (x0 + p[0]):3 * (x0 + p[0]) + 3], v)) > 2]
            if off:
                raise ExportCheckFailed("%d of %d map pixels differ from #map's, e.g. at %s: PNG %s, canvas %s"
                                        % (len(off), len(pts), off[0][0], off[0][1], off[0][2]))
            exact = ", 300 map pixels as on #map"
        cap_h = min(y0, int(round(min(q["y"] for q in layout["slots"]))))
        dark = sum(1 for row in rows[:cap_h] for i in range(0, 3 * width, 3) if row[i] < 110 and row[i + 1] < 110)
        require(dark > 50, "the caption strip (%d rows) holds no text (%d dark pixels)" % (cap_h, dark))
        for q in chart_slots:
            cx0, cy0 = int(round(q["x"])), int(round(q["y"]))
            n = coloured(rows, cx0, cy0, int(q["x"] + q["w"]), int(q["y"] + q["h"]))
            require(n > 2 * q["h"], "chart slot %d looks blank (%d coloured pixels)" % (q["index"], n))
        notes.append("%s: %dx%d (scale %g) in %.0f ms, %d red, %d green, %d burnt%s%s" % (
            "with charts" if charts else "map", width, height, s, png_ms, red, green, burnt, exact,
            ", %d charts drawn" % len(chart_slots) if charts else ""))
    return "; ".join(notes)


# --------------------------------------------------------------------------- WebM
# EBML IDs (Matroska / WebM).
EBML, DOCTYPE = 0x1A45DFA3, 0x4282
SEGMENT, CLUSTER, TIMECODE, SIMPLEBLOCK, BLOCKGROUP, BLOCK, REFERENCEBLOCK = (
    0x18538067, 0x1F43B675, 0xE7, 0xA3, 0xA0, 0xA1, 0xFB)
INFO, TIMECODESCALE, DURATION = 0x1549A966, 0x2AD7B1, 0x4489
TRACKS, TRACKENTRY, TRACKNUMBER, TRACKTYPE, CODECID, VIDEO, PIXELWIDTH, PIXELHEIGHT = (
    0x1654AE6B, 0xAE, 0xD7, 0x83, 0x86, 0xE0, 0xB0, 0xBA)
# Masters whose children are read within their size; Segment and Cluster are instead entered
# and their children read as a flat sequence, because a live MediaRecorder stream may write
# their sizes as unknown (all ones): a Cluster then simply ends where the next one begins.
BOUNDED_MASTERS = {EBML, INFO, TRACKS, TRACKENTRY, VIDEO, BLOCKGROUP}


def _vint(data, at, keep_marker):
    """(value, length, unknown) of the EBML variable-length integer at `at`."""
    require(at < len(data), "WebM: truncated at byte %d" % at)
    first = data[at]
    n = 1
    while n <= 8 and not first & (0x80 >> (n - 1)):
        n += 1
    require(n <= 8, "WebM: bad variable-length integer at byte %d" % at)
    require(at + n <= len(data), "WebM: truncated at byte %d" % at)
    low = first & ((0x80 >> (n - 1)) - 1)
    value, unknown = (first if keep_marker else low), low == (0x80 >> (n - 1)) - 1
    for b in data[at + 1:at + n]:
        value = (value << 8) | b
        unknown = unknown and b == 0xFF
    return value, n, unknown


def webm_frames(data):
    """Reads a WebM file: {doctype, timecode_scale_ns, duration_ms (Info's Duration or None),
    tracks: {number: {type, codec, width, height}}, frames: [(track, time_ms, keyframe)]},
    a frame being a SimpleBlock or a BlockGroup's Block, its time the Cluster's Timecode plus
    the block's relative timecode, in TimecodeScale units (default 1e6 ns)."""
    require(data[:4] == b"\x1a\x45\xdf\xa3", "no EBML magic 1A 45 DF A3 (starts %s)" % data[:4].hex())
    out = {"doctype": None, "timecode_scale_ns": 1000000, "duration_ms": None, "tracks": {}, "frames": []}
    raw_duration = [None]
    cluster_time = [None]
    blocks = []  # (track, cluster timecode, relative, keyframe) until the scale is known

    def uint(a, b):
        return int.from_bytes(data[a:b], "big")

    def block(body, simple, group_has_reference=False):
        track, n, _ = _vint(data, body, False)
        rel = int.from_bytes(data[body + n:body + n + 2], "big", signed=True)
        flags = data[body + n + 2]
        key = bool(flags & 0x80) if simple else not group_has_reference
        require(cluster_time[0] is not None, "WebM: a block before any Cluster Timecode")
        blocks.append((track, cluster_time[0], rel, key))

    def walk(at, end, parent, track=None):
        while at < end:
            eid, n1, _ = _vint(data, at, True)
            size, n2, unknown = _vint(data, at + n1, False)
            body = at + n1 + n2
            stop = end if unknown else body + size
            require(stop <= len(data), "WebM: element %X at byte %d runs past the end" % (eid, at))
            if eid in (SEGMENT, CLUSTER):
                at = body  # entered: its children follow as siblings (see BOUNDED_MASTERS)
                continue
            require(not unknown, "WebM: element %X of unknown size at byte %d" % (eid, at))
            if eid == DOCTYPE and parent == EBML:
                out["doctype"] = data[body:stop].decode("ascii", "replace").rstrip("\0")
            elif eid == TIMECODESCALE:
                out["timecode_scale_ns"] = uint(body, stop)
            elif eid == DURATION:
                raw_duration[0] = struct.unpack(">f" if size == 4 else ">d", data[body:stop])[0]
            elif eid == TIMECODE and parent is None:
                cluster_time[0] = uint(body, stop)
            elif eid == SIMPLEBLOCK:
                block(body, True)
            elif eid == BLOCKGROUP:
                has_ref, blk = False, None
                p = body
                while p < stop:
                    cid, m1, _ = _vint(data, p, True)
                    csize, m2, _ = _vint(data, p + m1, False)
                    if cid == REFERENCEBLOCK:
                        has_ref = True
                    elif cid == BLOCK:
                        blk = (p + m1 + m2, p + m1 + m2 + csize)
                    p += m1 + m2 + csize
                require(blk is not None, "WebM: a BlockGroup without a Block at byte %d" % at)
                block(blk[0], False, has_ref)
            elif eid == TRACKENTRY:
                entry = {}
                walk(body, stop, TRACKENTRY, entry)
                out["tracks"][entry.get("number")] = entry
            elif eid in BOUNDED_MASTERS:
                walk(body, stop, eid, track)
            elif parent in (TRACKENTRY, VIDEO) and track is not None:
                if eid == TRACKNUMBER:
                    track["number"] = uint(body, stop)
                elif eid == TRACKTYPE:
                    track["type"] = uint(body, stop)
                elif eid == CODECID:
                    track["codec"] = data[body:stop].decode("ascii", "replace")
                elif eid == PIXELWIDTH:
                    track["width"] = uint(body, stop)
                elif eid == PIXELHEIGHT:
                    track["height"] = uint(body, stop)
            at = stop

    walk(0, len(data), None)
    ms = out["timecode_scale_ns"] / 1e6
    out["frames"] = [(t, (c + r) * ms, k) for t, c, r, k in blocks]
    if raw_duration[0] is not None:
        out["duration_ms"] = raw_duration[0] * ms
    return out


CLIP_JS = """(() => {
  const h = window.firetrackReplay;
  window.__exportClip = {done: false, steps: []};
  h.exportClip(%s).then((r) => { window.__exportClip.result = r; window.__exportClip.done = true; },
                        (e) => { window.__exportClip.error = String(e && e.message || e); window.__exportClip.done = true; });
  return h.exportRecording();
})()"""

DURING_JS = """(() => ({step: window.firetrackReplay.step(), recording: window.firetrackReplay.exportRecording(),
  playing: window.firetrackReplay.playing(), button: document.getElementById('export-record').textContent,
  png: document.getElementById('export-png').disabled, done: window.__exportClip.done}))()"""


def check_clip(page, charts=False, frames=CLIP_FRAMES, fps=CLIP_FPS):
    """Records `frames` frames at `fps`, one step a frame, from the middle of the run, with the
    page playing when it starts: the page pauses, its step advances while recording and the
    record button reads stop; the bytes are a WebM whose video blocks are the frames recorded,
    the first a keyframe, timestamps increasing, lasting frames / fps (DURATION_TOLERANCE)."""
    steps = hook(page, "steps")
    k0 = max(0, min(steps - (frames - 1), steps // 2))
    require(k0 + frames - 1 <= steps, "the run has %d steps, too few for a %d-frame clip" % (steps, frames))
    hook(page, "setStep(%d)" % k0)
    hook(page, "play()")
    opts = {"from": k0, "to": k0 + frames - 1, "fps": fps, "stepsPerFrame": 1, "charts": bool(charts)}
    t0 = time.monotonic()
    require(page.evaluate(CLIP_JS % json.dumps(opts)) is True, "exportClip did not start a recording")
    seen, during = [], None
    deadline = t0 + 50
    while True:
        d = page.evaluate(DURING_JS)
        if d["done"]:
            break
        seen.append(d["step"])
        if during is None and d["step"] > k0:
            during = d
        require(time.monotonic() < deadline, "the recording did not end within 50 s (at step %d)" % d["step"])
        page.browser.drain(0.05)
    wall = time.monotonic() - t0
    state = page.evaluate("window.__exportClip")
    require(not state.get("error"), "exportClip failed: %s" % state.get("error"))
    r = state["result"]
    require(during is not None, "the page's step never advanced while recording (steps seen %s)" % seen[:10])
    require(during["recording"] and not during["playing"], "while recording: exportRecording %s, playing %s"
            % (during["recording"], during["playing"]))
    require("stop" in during["button"] and during["png"], "while recording the record button reads %r, PNG disabled %s"
            % (during["button"], during["png"]))
    require(seen == sorted(seen), "the step went back while recording: %s" % seen)
    require(hook(page, "step()") == k0 + frames - 1, "after the clip the page is at step %d, want %d"
            % (hook(page, "step()"), k0 + frames - 1))
    require(r["frames"] == frames and r["from"] == k0 and r["to"] == k0 + frames - 1 and not r["stopped"],
            "exportClip recorded %s frames, steps %s-%s (stopped %s), want %d, %d-%d"
            % (r["frames"], r["from"], r["to"], r["stopped"], frames, k0, k0 + frames - 1))
    data = base64.b64decode(r["base64"])
    require(len(data) == r["bytes"], "%d bytes decoded, exportClip says %d" % (len(data), r["bytes"]))
    require(data[:4] == b"\x1a\x45\xdf\xa3", "the clip does not start with the EBML magic: %s" % data[:4].hex())
    w = webm_frames(data)
    require(w["doctype"] == "webm", "DocType %r, want 'webm'" % w["doctype"])
    video = [n for n, t in w["tracks"].items() if t.get("type") == 1]
    require(len(video) == 1, "%d video tracks (tracks %s)" % (len(video), w["tracks"]))
    tr = w["tracks"][video[0]]
    require(tr.get("codec") in ("V_VP9", "V_VP8"), "codec %r" % tr.get("codec"))
    require((tr.get("width"), tr.get("height")) == (r["width"], r["height"]),
            "the track is %sx%s, the composed canvas %dx%d" % (tr.get("width"), tr.get("height"), r["width"], r["height"]))
    fr = [f for f in w["frames"] if f[0] == video[0]]
    # No frame may be lost: export.js waits for the encoder (back-pressure) and drains it
    # before it stops, because Chromium's MediaRecorder does drop frames otherwise.
    require(len(fr) == frames, "%d video frames in the file, %d recorded (muxed by the page's count: %s)"
            % (len(fr), frames, r["muxed"]))
    require(fr[0][2], "the first frame is not a keyframe")
    times = [f[1] for f in fr]
    require(all(b > a for a, b in zip(times, times[1:])), "timestamps not increasing: %s" % times)
    duration = times[-1] - times[0] + 1000.0 / fps
    want = 1000.0 * frames / fps
    tm = r.get("timing") or {}
    kept_up = tm.get("maxLateMs", 1e9) < 1000.0 / fps and not tm.get("waits")
    span = tm.get("framesMs", 0) + 1000.0 / fps  # the page's own span of requests, plus one frame
    ref, ref_name = (want, "frames / fps") if kept_up else (span, "the page's span of frame requests")
    require(abs(duration - ref) <= DURATION_TOLERANCE * ref,
            "the clip lasts %.0f ms, %s is %.0f ms (frames / fps %.0f ms; page late by up to %.0f ms, %s waits)"
            % (duration, ref_name, ref, want, tm.get("maxLateMs", -1), tm.get("waits")))
    info = "" if w["duration_ms"] is None else ", Chromium's Info Duration %.0f ms" % w["duration_ms"]
    return ("%s %dx%d%s: %d bytes, %d frames (page counted %s), %.0f ms against %.0f ms = frames / fps (%+.1f %%)%s; "
            "recorded in %.0f ms (page: encoder start-up %.0f ms paused, frames %.0f ms, late <= %.0f ms, %d waits, "
            "draw %.1f + compose %.1f ms a frame)%s"
            % (tr["codec"], r["width"], r["height"], " with charts" if charts else "", len(data), len(fr), r["muxed"],
               duration, want, 100.0 * (duration - want) / want, info, r["wallMs"], tm.get("startupMs", -1), tm.get("framesMs", -1),
               tm.get("maxLateMs", -1), tm.get("waits", -1), tm.get("drawMs", -1), tm.get("composeMs", -1),
               "" if kept_up else "; the machine did not keep %g fps: %.0f ms against the page's span %.0f ms (%+.1f %%)"
               % (fps, duration, span, 100.0 * (duration - span) / span)))


def _console_problems(page, since):
    out = []
    for e in page.events()[since:]:
        m, p = e["method"], e.get("params", {})
        if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "warning", "assert"):
            out.append("console.%s: %s" % (p["type"], " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))))
        elif m == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            out.append("uncaught exception: %s" % (d.get("exception", {}).get("description") or d.get("text")))
        elif m == "Log.entryAdded" and p.get("entry", {}).get("level") in ("error", "warning"):
            out.append("log %s: %s" % (p["entry"]["level"], p["entry"].get("text")))
    return out


def check_after_clip(page):
    """After a recording the page is usable: the record and PNG buttons are back, play
    advances the step and pause stops it, and nothing was logged as an error or warning."""
    problems = _console_problems(page, 0)
    require(not problems, "; ".join(problems))
    state = page.evaluate("(() => ({rec: window.firetrackReplay.exportRecording(), "
                          "button: document.getElementById('export-record').textContent, "
                          "disabled: document.getElementById('export-record').disabled, "
                          "png: document.getElementById('export-png').disabled, "
                          "charts: document.getElementById('export-charts').disabled}))()")
    require(not state["rec"] and "record" in state["button"] and not state["disabled"] and not state["png"]
            and not state["charts"], "after recording: %s" % state)
    steps = hook(page, "steps")
    k0 = steps // 4
    hook(page, "setStep(%d)" % k0)
    page.next_frames(2)
    page.evaluate("document.getElementById('play').click()")
    deadline, advanced = time.monotonic() + 3.0, None
    while time.monotonic() < deadline:
        k = hook(page, "step()")
        if k > k0:
            advanced = k
            break
        page.browser.drain(0.05)
    page.evaluate("document.getElementById('play').click()")
    page.next_frames(2)
    require(advanced is not None, "play did not advance from step %d within 3 s after recording" % k0)
    a = hook(page, "step()")
    page.browser.drain(0.3)
    b = hook(page, "step()")
    require(not hook(page, "playing()") and a == b, "pause did not stop (steps %d then %d)" % (a, b))
    return "buttons back (%r), play advanced %d -> %d, pause held at %d, no console error" % (
        state["button"].strip(), k0, advanced, b)


def _wait_download(page, mark, timeout_s):
    """The name and state of the first download that begins after event index `mark`, once done."""
    br = page.browser
    begin = br.wait_event(lambda e: e["method"] == "Browser.downloadWillBegin", timeout_s, since=mark)
    guid = begin["params"]["guid"]
    done = br.wait_event(lambda e: e["method"] == "Browser.downloadProgress" and e["params"].get("guid") == guid
                         and e["params"].get("state") in ("completed", "canceled"), timeout_s, since=mark)
    return begin["params"]["suggestedFilename"], done["params"]["state"]


def check_downloads(page, scenario):
    """The buttons as a user clicks them: PNG saves firetrack-SCENARIO-step-K.png (a PNG); record
    clip, clicked again while recording (it reads stop), saves the clip so far as
    firetrack-SCENARIO-steps-A-B.webm with A < B < the last step."""
    with tempfile.TemporaryDirectory(prefix="firetrack-export-") as tmp:
        page.browser.send("Browser.setDownloadBehavior", {"behavior": "allow", "downloadPath": tmp, "eventsEnabled": True})
        try:
            steps = hook(page, "steps")
            k = steps // 3
            hook(page, "setStep(%d)" % k)
            page.next_frames(2)
            mark = len(page.browser.events)
            page.evaluate("document.getElementById('export-png').click()")
            name, state = _wait_download(page, mark, 20)
            stem = "firetrack-" + scenario
            require(name == "%s-step-%d.png" % (stem, k) and state == "completed", "PNG download %r (%s), want %r"
                    % (name, state, "%s-step-%d.png" % (stem, k)))
            with open(os.path.join(tmp, name), "rb") as f:
                head = f.read(8)
            require(head == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % name)
            # Record from step 0 and stop after a few steps.
            hook(page, "setStep(0)")
            page.next_frames(2)
            mark = len(page.browser.events)
            page.evaluate("document.getElementById('export-record').click()")
            deadline = time.monotonic() + 20
            while hook(page, "step()") < 10:
                require(time.monotonic() < deadline, "recording from the button did not advance past step 10")
                page.browser.drain(0.05)
            label = page.evaluate("document.getElementById('export-record').textContent")
            require("stop" in label, "while recording the record button reads %r" % label)
            page.evaluate("document.getElementById('export-record').click()")
            name, state = _wait_download(page, mark, 30)
            last = hook(page, "step()")
            require(name == "%s-steps-0-%d.webm" % (stem, last) and state == "completed",
                    "clip download %r (%s), want %r" % (name, state, "%s-steps-0-%d.webm" % (stem, last)))
            require(10 <= last < steps, "stopped at step %d" % last)
            with open(os.path.join(tmp, name), "rb") as f:
                clip = f.read()
            w = webm_frames(clip)
            require(w["doctype"] == "webm" and w["frames"], "%s: DocType %r, %d frames" % (name, w["doctype"], len(w["frames"])))
            label = page.evaluate("document.getElementById('export-record').textContent")
            require("record" in label, "after stopping the record button reads %r" % label)
        finally:
            page.browser.send("Browser.setDownloadBehavior", {"behavior": "default"})
    return "saved %s-step-%d.png and %s (%d bytes, %d frames, stopped by a click at step %d)" % (
        stem, k, name, len(clip), len(w["frames"]), last)


def check_no_recorder(browser, url):
    """In a tab whose window has no MediaRecorder (deleted before the page's script runs):
    the record button is disabled and its title says why, exportClip refuses, PNG still
    works, and the page logs no error."""
    page = browser.new_page(1600, 900)
    try:
        page.send("Page.addScriptToEvaluateOnNewDocument", {"source": "delete window.MediaRecorder;"})
        page.navigate(url, timeout_s=40)
        page.wait_for("window.firetrackReplay && window.firetrackReplay.ready === true", 30, 0.02)
        st = page.evaluate("(() => { const b = document.getElementById('export-record'); "
                           "return {mr: typeof MediaRecorder, disabled: b.disabled, title: b.title}; })()")
        require(st["mr"] == "undefined", "MediaRecorder is still there (%s)" % st["mr"])
        require(st["disabled"] and "MediaRecorder" in st["title"],
                "without MediaRecorder the record button is %s with title %r" % (
                    "disabled" if st["disabled"] else "enabled", st["title"]))
        refused = page.evaluate("window.firetrackReplay.exportClip({}).then(() => 'recorded', (e) => e.message)",
                                await_promise=True)
        require(refused != "recorded" and "MediaRecorder" in refused, "exportClip without MediaRecorder: %r" % refused)
        png = hook(page, "exportPng({})", await_promise=True)
        require(png["width"] > 0 and png["dataUrl"].startswith("data:image/png"), "exportPng without MediaRecorder: %s" % png)
        page.browser.drain(0.2)
        problems = _console_problems(page, 0)
        require(not problems, "; ".join(problems))
    finally:
        browser.send("Target.closeTarget", {"targetId": page.target_id})
    return "record button disabled, title %r; exportClip refused; PNG %dx%d" % (st["title"], png["width"], png["height"])


VIEWER_EXPORT_JS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viewer", "export.js")

# A page of its own for export.js: three "maps" (flat colours, 1220 x 800, labelled), four
# "charts", and an env as a comparison page would give it; installExport is reached the way
# the replay page reaches it, from inside the same function scope.
MANY_MAPS_HTML = """<!DOCTYPE html><html><body><div id="controls"></div><script>
(function () {
'use strict';
%s
const colours = ['#e61414', '#14871a', '#1f66c8'];
const maps = colours.map((c) => { const e = document.createElement('canvas'); e.width = 1220; e.height = 800; return e; });
const charts = [0, 1, 2, 3].map(() => { const e = document.createElement('canvas'); e.width = 355; e.height = 84; return e; });
let step = 0;
const hooks = {};
function drawStep(K) {
  step = K;
  maps.forEach((m, i) => { const g = m.getContext('2d'); g.fillStyle = colours[i]; g.fillRect(0, 0, m.width, m.height);
    g.fillStyle = '#ffffff'; g.fillRect(10 + 5 * K, 10, 40, 40); });
  charts.forEach((c) => { const g = c.getContext('2d'); g.fillStyle = '#7a4bb0'; g.fillRect(0, 0, c.width, c.height); });
}
drawStep(0);
installExport({
  mapCanvases: () => maps.map((canvas, i) => ({canvas: canvas, label: 'run ' + i})),
  chartCanvases: () => charts,
  drawStep: drawStep, step: () => step, steps: () => 100, stepsPerFrame: () => 1,
  caption: (K) => 'comparison - step ' + K + '/100', fileStem: () => 'firetrack-comparison',
  pausePlayback: () => {}, hooks: hooks,
});
window.firetrackReplay = hooks;
})();
</script></body></html>"""


def check_many_maps(browser):
    """export.js on a page of its own with three labelled 1220 x 800 maps and four charts, as
    the comparison page would give them: side by side, scaled to the 1920 px limit with even
    sizes, each map's colour in its slot, and a 10-frame clip of the three."""
    with open(VIEWER_EXPORT_JS, encoding="utf-8") as f:
        code = f.read()
    with tempfile.TemporaryDirectory(prefix="firetrack-export-maps-") as tmp:
        path = os.path.join(tmp, "maps.html")
        with open(path, "w", encoding="utf-8") as f:
            f.write(MANY_MAPS_HTML % code)
        page = browser.new_page(1600, 900)
        try:
            page.navigate("file://" + path)
            notes = []
            for charts in (False, True):
                arg = "{charts: %s}" % ("true" if charts else "false")
                layout = hook(page, "exportLayout(%s)" % arg)
                r = hook(page, "exportPng(%s)" % arg, await_promise=True)
                width, height, rows = png_decode(base64.b64decode(r["dataUrl"].split(",", 1)[1]))
                require((width, height) == (layout["width"], layout["height"]), "PNG %dx%d, layout %dx%d"
                        % (width, height, layout["width"], layout["height"]))
                require(width <= 1920 and width % 2 == 0 and height % 2 == 0, "size %dx%d" % (width, height))
                require(layout["scale"] < 1, "three 1220 px maps at scale %g" % layout["scale"])
                maps = [q for q in layout["slots"] if q["kind"] == "map"]
                require(len(maps) == 3 and all(b["x"] >= a["x"] + a["w"] for a, b in zip(maps, maps[1:])),
                        "the maps are not side by side: %s" % maps)
                require(len([q for q in layout["slots"] if q["kind"] == "chart"]) == (4 if charts else 0),
                        "chart slots: %s" % layout["slots"])
                for q, want in zip(maps, ((230, 20, 20), (20, 135, 26), (31, 102, 200))):
                    x, y = int(q["x"] + q["w"] / 2), int(q["y"] + q["h"] * 0.75)
                    got = tuple(rows[y][3 * x:3 * x + 3])
                    require(max(abs(a - b) for a, b in zip(got, want)) <= 3, "map %d at (%d, %d): %s, want %s"
                            % (q["index"], x, y, got, want))
                notes.append("%dx%d at scale %.3f" % (width, height, layout["scale"]))
            r = hook(page, "exportClip({from: 0, to: 9, fps: 30, charts: true})", await_promise=True, timeout_s=40)
            w = webm_frames(base64.b64decode(r["base64"]))
            tr = [t for t in w["tracks"].values() if t.get("type") == 1]
            require(len(w["frames"]) == 10 and tr and (tr[0].get("width"), tr[0].get("height")) == (r["width"], r["height"]),
                    "the 3-map clip: %d frames, track %s, canvas %dx%d" % (len(w["frames"]), tr, r["width"], r["height"]))
            notes.append("10-frame clip %dx%d, %d bytes" % (r["width"], r["height"], r["bytes"]))
        finally:
            browser.send("Target.closeTarget", {"targetId": page.target_id})
    return "3 maps side by side: " + ", ".join(notes)


if __name__ == "__main__":
    for path in sys.argv[1:]:
        with open(path, "rb") as f:
            info = webm_frames(f.read())
        fr = info["frames"]
        print("%s: DocType %s, TimecodeScale %d ns, Duration %s ms, tracks %s, %d frames, %.1f-%.1f ms"
              % (path, info["doctype"], info["timecode_scale_ns"], info["duration_ms"], info["tracks"], len(fr),
                 fr[0][1] if fr else 0, fr[-1][1] if fr else 0))
