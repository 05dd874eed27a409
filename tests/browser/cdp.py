"""A small Chrome DevTools Protocol client over --remote-debugging-pipe (standard library).

Chromium started with --remote-debugging-pipe reads protocol messages from file descriptor
3 and writes its replies and events to file descriptor 4; every message is one JSON object
followed by a NUL byte. The client talks to the browser target and attaches to pages in
"flat" mode (Target.attachToTarget with flatten), so page commands and events carry a
sessionId. Every wait has a deadline: a call that does not answer raises CdpTimeout
instead of hanging, and Browser.close() (also on exit of a `with` block) ends the whole
process group it started.
"""

import fcntl
import json
import os
import select
import shutil
import signal
import subprocess
import tempfile
import time

DEFAULT_CHROMIUM = "/usr/bin/chromium"


class CdpError(Exception):
    """A protocol error reply, or the browser went away."""


class CdpTimeout(CdpError):
    """No answer before the deadline."""


class Browser:
    """One headless Chromium process and its pipe connection."""

    def __init__(self, chromium=None, width=1600, height=900, extra_args=(), start_timeout_s=20.0):
        self.chromium = chromium or os.environ.get("CHROMIUM", DEFAULT_CHROMIUM)
        self.profile = tempfile.mkdtemp(prefix="firetrack-cdp-")
        self.log_path = os.path.join(self.profile, "chromium-stderr.log")
        self.events = []          # every event received, in order (dicts with method/params/sessionId)
        self._next_id = 0
        self._buffer = b""
        self._replies = {}
        self.proc = None
        args = [
            self.chromium,
            "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
            "--no-default-browser-check", "--user-data-dir=" + self.profile,
            "--remote-debugging-pipe", "--window-size=%d,%d" % (width, height),
            "--hide-scrollbars", "--mute-audio", "--disable-extensions",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            "--disable-default-apps", "--metrics-recording-only", "--no-pings",
            "--disable-renderer-backgrounding", "--disable-background-timer-throttling",
            "--disable-backgrounding-occluded-windows",
            *extra_args, "about:blank",
        ]
        # Our ends: we write commands into cmd_w and read replies from out_r. The child's
        # ends must sit at exactly fds 3 and 4; pass_fds would keep fds at their numbers in
        # the parent, which are not 3 and 4 in general, so the child moves them there
        # itself (dup2 clears close-on-exec on the targets; every other fd Python opened is
        # close-on-exec, PEP 446, and so does not reach Chromium).
        cmd_r, self._cmd_w = os.pipe()
        self._out_r, out_w = os.pipe()

        def place_pipe_fds():
            a = fcntl.fcntl(cmd_r, fcntl.F_DUPFD_CLOEXEC, 10)
            b = fcntl.fcntl(out_w, fcntl.F_DUPFD_CLOEXEC, 10)
            os.dup2(a, 3)
            os.dup2(b, 4)

        with open(self.log_path, "wb") as log:
            self.proc = subprocess.Popen(
                args, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=log,
                close_fds=False, preexec_fn=place_pipe_fds, start_new_session=True)
        os.close(cmd_r)
        os.close(out_w)
        os.set_blocking(self._out_r, False)
        try:
            self.send("Browser.getVersion", timeout_s=start_timeout_s)
        except Exception:
            self.close()
            raise

    # ------------------------------------------------------------------ transport
    def _write(self, data):
        view = memoryview(data)
        deadline = time.monotonic() + 10.0
        while view:
            _, ready, _ = select.select([], [self._cmd_w], [], max(0.0, deadline - time.monotonic()))
            if not ready:
                raise CdpTimeout("browser does not read its command pipe")
            n = os.write(self._cmd_w, view)
            view = view[n:]

    def _pump(self, timeout_s):
        """Reads what is available (waiting up to timeout_s) and files replies and events."""
        ready, _, _ = select.select([self._out_r], [], [], max(0.0, timeout_s))
        if not ready:
            return
        try:
            chunk = os.read(self._out_r, 1 << 20)
        except BlockingIOError:
            return
        if not chunk:
            raise CdpError("browser closed its pipe (exit code %s); log: %s" % (self.proc.poll(), self.log_tail()))
        self._buffer += chunk
        while b"\0" in self._buffer:
            raw, self._buffer = self._buffer.split(b"\0", 1)
            msg = json.loads(raw.decode("utf-8"))
            if "id" in msg:
                self._replies[msg["id"]] = msg
            else:
                self.events.append(msg)

    def send(self, method, params=None, session_id=None, timeout_s=15.0):
        """Sends one command and returns its result; raises CdpError on an error reply."""
        self._next_id += 1
        mid = self._next_id
        msg = {"id": mid, "method": method, "params": params or {}}
        if session_id:
            msg["sessionId"] = session_id
        self._write(json.dumps(msg).encode("utf-8") + b"\0")
        deadline = time.monotonic() + timeout_s
        while mid not in self._replies:
            left = deadline - time.monotonic()
            if left <= 0:
                raise CdpTimeout("%s: no reply within %.1f s" % (method, timeout_s))
            self._pump(min(left, 0.5))
        reply = self._replies.pop(mid)
        if "error" in reply:
            raise CdpError("%s: %s" % (method, reply["error"].get("message", reply["error"])))
        return reply.get("result", {})

    def wait_event(self, predicate, timeout_s, since=0):
        """The first event from index `since` on that satisfies predicate(event)."""
        deadline = time.monotonic() + timeout_s
        i = since
        while True:
            while i < len(self.events):
                if predicate(self.events[i]):
                    return self.events[i]
                i += 1
            left = deadline - time.monotonic()
            if left <= 0:
                raise CdpTimeout("no matching event within %.1f s" % timeout_s)
            self._pump(min(left, 0.2))

    def drain(self, duration_s=0.0):
        """Collects events for duration_s seconds (at least one non-blocking read)."""
        deadline = time.monotonic() + duration_s
        while True:
            self._pump(max(0.0, min(0.05, deadline - time.monotonic())))
            if time.monotonic() >= deadline:
                return

    def log_tail(self, chars=2000):
        try:
            with open(self.log_path, "rb") as f:
                return f.read()[-chars:].decode("utf-8", "replace")
        except OSError:
            return ""

    # ------------------------------------------------------------------ lifetime
    def new_page(self, width=1600, height=900):
        return Page(self, width, height)

    def close(self):
        """Asks the browser to quit, then kills its process group; removes the profile."""
        if self.proc is not None and self.proc.poll() is None:
            try:
                self.send("Browser.close", timeout_s=3.0)
            except Exception:
                pass
            try:
                self.proc.wait(timeout=5.0)
            except subprocess.TimeoutExpired:
                pass
        if self.proc is not None:
            try:
                os.killpg(self.proc.pid, signal.SIGKILL)  # the group we started (start_new_session)
            except (ProcessLookupError, PermissionError):
                pass
            try:
                self.proc.wait(timeout=5.0)
            except subprocess.TimeoutExpired:
                pass
        for fd in ("_cmd_w", "_out_r"):
            if getattr(self, fd, None) is not None:
                try:
                    os.close(getattr(self, fd))
                except OSError:
                    pass
                setattr(self, fd, None)
        shutil.rmtree(self.profile, ignore_errors=True)
        self.proc = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class Page:
    """One tab, attached in flat mode; commands and events go through its sessionId."""

    def __init__(self, browser, width, height):
        self.browser = browser
        self.target_id = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session_id = browser.send(
            "Target.attachToTarget", {"targetId": self.target_id, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.send(domain + ".enable")
        self.send("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})

    def send(self, method, params=None, timeout_s=15.0):
        return self.browser.send(method, params, self.session_id, timeout_s)

    def events(self, method=None):
        return [e for e in self.browser.events
                if e.get("sessionId") == self.session_id and (method is None or e["method"] == method)]

    def navigate(self, url, timeout_s=30.0):
        """Navigates and waits for the load event."""
        mark = len(self.browser.events)
        result = self.send("Page.navigate", {"url": url}, timeout_s)
        if result.get("errorText"):
            raise CdpError("navigate %s: %s" % (url, result["errorText"]))
        self.browser.wait_event(
            lambda e: e.get("sessionId") == self.session_id and e["method"] == "Page.loadEventFired",
            timeout_s, since=mark)

    def evaluate(self, expression, await_promise=False, timeout_s=15.0):
        """The value of a JavaScript expression (returned by value); raises on a JS exception."""
        result = self.send("Runtime.evaluate", {
            "expression": expression, "returnByValue": True, "awaitPromise": await_promise,
            "userGesture": True}, timeout_s)
        if "exceptionDetails" in result:
            d = result["exceptionDetails"]
            text = d.get("exception", {}).get("description") or d.get("text")
            raise CdpError("JavaScript exception: %s\n  in: %s" % (text, expression[:200]))
        return result.get("result", {}).get("value")

    def wait_for(self, expression, timeout_s=10.0, interval_s=0.02):
        """Polls until `expression` is truthy; returns its value; raises CdpTimeout."""
        deadline = time.monotonic() + timeout_s
        while True:
            value = self.evaluate(expression)
            if value:
                return value
            if time.monotonic() >= deadline:
                raise CdpTimeout("not true within %.1f s: %s" % (timeout_s, expression))
            self.browser.drain(interval_s)

    def next_frames(self, count=2):
        """Waits until the page has rendered `count` animation frames."""
        self.evaluate("new Promise((r) => { let n = %d; const f = () => (--n > 0 ? "
                      "requestAnimationFrame(f) : r(true)); requestAnimationFrame(f); })" % count,
                      await_promise=True)

    def click(self, x, y):
        """A left click at CSS pixel (x, y) of the viewport, as real mouse input."""
        base = {"x": x, "y": y, "button": "left", "clickCount": 1}
        self.send("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x, "y": y})
        self.send("Input.dispatchMouseEvent", dict(base, type="mousePressed", buttons=1))
        self.send("Input.dispatchMouseEvent", dict(base, type="mouseReleased", buttons=0))

    def drag(self, x0, y0, x1, y1, moves=8):
        """A left-button drag from (x0, y0) to (x1, y1) [CSS px] in `moves` moves, as real mouse input."""
        self.send("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x0, "y": y0})
        self.send("Input.dispatchMouseEvent", {"type": "mousePressed", "x": x0, "y": y0, "button": "left",
                                               "buttons": 1, "clickCount": 1})
        for i in range(1, moves + 1):
            x, y = x0 + (x1 - x0) * i / moves, y0 + (y1 - y0) * i / moves
            self.send("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x, "y": y, "button": "left", "buttons": 1})
        self.send("Input.dispatchMouseEvent", {"type": "mouseReleased", "x": x1, "y": y1, "button": "left",
                                               "buttons": 0, "clickCount": 1})

    def double_click(self, x, y):
        """Two left clicks at (x, y) that the page sees as a dblclick."""
        for count in (1, 2):
            base = {"x": x, "y": y, "button": "left", "clickCount": count}
            self.send("Input.dispatchMouseEvent", dict(base, type="mousePressed", buttons=1))
            self.send("Input.dispatchMouseEvent", dict(base, type="mouseReleased", buttons=0))

    def move(self, x, y):
        """The mouse to (x, y) [CSS px], no button."""
        self.send("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x, "y": y})

    KEYS = {  # key -> (code, Windows virtual key code, text)
        " ": ("Space", 32, " "), "ArrowLeft": ("ArrowLeft", 37, None),
        "ArrowRight": ("ArrowRight", 39, None), "Home": ("Home", 36, None), "End": ("End", 35, None),
    }

    def press(self, key, shift=False):
        """Presses and releases one key of KEYS (with shift if asked) as real keyboard input."""
        code, vk, text = self.KEYS[key]
        p = {"key": key, "code": code, "windowsVirtualKeyCode": vk, "nativeVirtualKeyCode": vk,
             "modifiers": 8 if shift else 0}
        down = dict(p, type="keyDown")
        if text:
            down["text"] = text
        self.send("Input.dispatchKeyEvent", down)
        self.send("Input.dispatchKeyEvent", dict(p, type="keyUp"))

    def screenshot(self, path):
        """A PNG of the whole page (its content size) at scale 1."""
        import base64
        metrics = self.send("Page.getLayoutMetrics")
        size = metrics.get("cssContentSize") or metrics["contentSize"]
        clip = {"x": 0, "y": 0, "width": size["width"], "height": size["height"], "scale": 1}
        data = self.send("Page.captureScreenshot",
                         {"format": "png", "clip": clip, "captureBeyondViewport": True}, 30.0)["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))
