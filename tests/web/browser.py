"""A tiny Chrome DevTools Protocol client for Debian's headless Chromium, over
--remote-debugging-pipe (the browser reads commands on fd 3 and writes replies and events on fd 4,
each message one JSON text followed by a NUL byte). Python's standard library only.

    with Browser() as browser:
        page = browser.new_page()             # a 1280x800 viewport, device scale factor 1
        page.navigate("http://127.0.0.1:8000/?policy=reference-hive")
        status = page.wait_for_status(lambda s: "velocity" in s, timeout=120)
        png = page.screenshot()
        assert not page.errors, page.errors   # console errors and uncaught exceptions

The browser is always killed when the `with` block ends (on failure too), with every process it
started (it runs in its own process group), and its fresh profile folder is removed.
"""
import base64
import collections
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

CHROMIUM = "/usr/bin/chromium"

# The flags every launch gets. WebGL2 under SwiftShader (no GPU on CI) needs
# --use-angle=swiftshader and --enable-unsafe-swiftshader (without the latter Chromium refuses
# the software fallback for WebGL: no context); --enable-webgl and --ignore-gpu-blocklist make sure
# a blocklisted "GPU" does not switch WebGL off. The others keep the browser from talking to the
# network or doing anything the tests did not ask for.
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--remote-debugging-pipe",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--ignore-gpu-blocklist",
    "--enable-webgl",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--no-default-browser-check",
    "--disable-quic",
    "--disable-features=Translate,MediaRouter",
    # Every page of a test runs at full speed even when another page is open (a page created by
    # Target.createTarget is not throttled, but a test may open several).
    "--disable-background-timer-throttling",
    "--disable-renderer-backgrounding",
    "--disable-backgrounding-occluded-windows",
    "--mute-audio",
    # Composite in software: compositing every frame through SwiftShader costs a whole core at
    # 60 fps for an empty page on CI's 2 cores; WebGL itself still renders through SwiftShader.
    "--disable-gpu-compositing",
]

WIDTH, HEIGHT = 1280, 800

# Re-exec'ed by Python in the child: puts the pipe ends at fds 3 and 4 and execs the browser (the
# browser's launcher is a /bin/sh script, and dash cannot move fds above 9).
_TRAMPOLINE = (
    "import os, sys\n"
    "r, w = int(sys.argv[1]), int(sys.argv[2])\n"
    "os.dup2(r, 3); os.dup2(w, 4)\n"
    "[os.close(fd) for fd in (r, w) if fd not in (3, 4)]\n"
    "os.execv(sys.argv[3], sys.argv[3:])\n"
)


class BrowserError(RuntimeError):
    """The browser failed: it exited, a command failed or timed out."""


class JavaScriptError(BrowserError):
    """An expression evaluated in the page threw."""


class StatusTimeout(BrowserError):
    """The page's status did not satisfy the predicate in time."""


class PageError(BrowserError):
    """The page reported {"error": ...} in its status."""


class Browser:
    """One headless Chromium, driven over the DevTools pipe."""

    def __init__(self, executable=None, extra_flags=(), window=(WIDTH, HEIGHT), timeout=60):
        self.executable = executable or os.environ.get("CRAWLERLAB_CHROMIUM", CHROMIUM)
        self.timeout = timeout
        self._lock = threading.Lock()        # guards _next_id, _replies, _sessions, _closed
        self._cond = threading.Condition(self._lock)
        self._write_lock = threading.Lock()
        self._next_id = 0
        self._replies = {}
        self._sessions = {}                  # sessionId -> Page
        self._closed = False
        self._proc = None
        self._reader = None
        self._to_browser = self._from_browser = None
        self.profile = tempfile.mkdtemp(prefix="crawlerlab-chromium-")
        self.log_path = os.path.join(self.profile, "chromium.log")
        self.flags = list(FLAGS) + [f"--user-data-dir={os.path.join(self.profile, 'profile')}",
                                    f"--window-size={window[0]},{window[1]}"] + list(extra_flags)
        try:
            self._launch()
        except BaseException:
            self.close()
            raise

    # --- process -------------------------------------------------------------------------------

    def _launch(self):
        if not os.access(self.executable, os.X_OK):
            raise BrowserError(f"no browser at {self.executable} (apt-get install chromium)")
        child_in, to_browser = os.pipe()      # the browser reads commands on its fd 3
        from_browser, child_out = os.pipe()   # and writes replies and events on its fd 4
        self._to_browser, self._from_browser = to_browser, from_browser
        log = open(self.log_path, "wb")
        # Chromium's own files outside the profile (its crash database under
        # $XDG_CONFIG_HOME/chromium, its cache) go into the temporary folder too.
        env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(self.profile, "config"),
                   XDG_CACHE_HOME=os.path.join(self.profile, "cache"))
        try:
            self._proc = subprocess.Popen(
                [sys.executable, "-c", _TRAMPOLINE, str(child_in), str(child_out),
                 self.executable, *self.flags, "about:blank"],
                stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT,
                pass_fds=(child_in, child_out), start_new_session=True, env=env)
        finally:
            log.close()
            os.close(child_in)
            os.close(child_out)
        self._reader = threading.Thread(target=self._read_loop, name="cdp-reader", daemon=True)
        self._reader.start()
        self.version = self.send("Browser.getVersion", timeout=self.timeout)

    def log_tail(self, lines=30):
        """The last lines the browser printed (stdout and stderr)."""
        try:
            with open(self.log_path, "rb") as f:
                text = f.read().decode("utf-8", "replace")
        except OSError:
            return ""
        return "\n".join(text.splitlines()[-lines:])

    def close(self):
        """Closes the browser (Browser.close, then SIGKILL to its whole process group) and
        removes its profile. Safe to call twice."""
        proc = self._proc
        if proc is not None and proc.poll() is None:
            try:
                self.send("Browser.close", timeout=5)
            except BrowserError:
                pass
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                pass
        if proc is not None:
            # Whatever of the group is left (renderers, GPU process, crashpad handler).
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                pass
        with self._cond:
            self._closed = True
            self._cond.notify_all()
        for fd in (self._to_browser,):
            if fd is not None:
                try:
                    os.close(fd)
                except OSError:
                    pass
        self._to_browser = None
        if self._reader is not None:
            self._reader.join(timeout=5)
        if self._from_browser is not None and (self._reader is None or not self._reader.is_alive()):
            try:
                os.close(self._from_browser)
            except OSError:
                pass
            self._from_browser = None
        if self.profile:
            shutil.rmtree(self.profile, ignore_errors=True)
            self.profile = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    # --- protocol --------------------------------------------------------------------------------

    def _read_loop(self):
        buf = b""
        fd = self._from_browser
        while True:
            try:
                chunk = os.read(fd, 1 << 20)
            except OSError:
                chunk = b""
            if not chunk:
                break
            buf += chunk
            while True:
                end = buf.find(b"\0")
                if end < 0:
                    break
                raw, buf = buf[:end], buf[end + 1:]
                try:
                    msg = json.loads(raw)
                except ValueError:
                    continue
                self._dispatch(msg)
        with self._cond:
            self._closed = True
            self._cond.notify_all()

    def _dispatch(self, msg):
        if "id" in msg:
            with self._cond:
                self._replies[msg["id"]] = msg
                self._cond.notify_all()
            return
        session = msg.get("sessionId")
        with self._lock:
            page = self._sessions.get(session)
        if page is not None:
            page._on_event(msg.get("method", ""), msg.get("params", {}))
        elif msg.get("method") == "Target.detachedFromTarget":
            with self._lock:
                page = self._sessions.get(msg.get("params", {}).get("sessionId"))
            if page is not None:
                page._on_event("Inspector.detached", {"reason": "detached from target"})

    def send(self, method, params=None, session_id=None, timeout=None):
        """Sends one command and waits for its reply; returns its result (a dict)."""
        timeout = self.timeout if timeout is None else timeout
        with self._cond:
            if self._closed:
                raise BrowserError(f"{method}: the browser is gone\n{self.log_tail()}")
            self._next_id += 1
            cid = self._next_id
        msg = {"id": cid, "method": method, "params": params or {}}
        if session_id:
            msg["sessionId"] = session_id
        data = json.dumps(msg).encode() + b"\0"
        with self._write_lock:
            try:
                view = memoryview(data)
                while view:
                    n = os.write(self._to_browser, view)
                    view = view[n:]
            except (OSError, TypeError) as e:
                raise BrowserError(f"{method}: cannot write to the browser ({e})\n{self.log_tail()}")
        deadline = time.monotonic() + timeout
        with self._cond:
            while cid not in self._replies:
                if self._closed:
                    raise BrowserError(f"{method}: the browser exited\n{self.log_tail()}")
                left = deadline - time.monotonic()
                if left <= 0:
                    raise BrowserError(f"{method}: no reply in {timeout} s")
                self._cond.wait(left)
            reply = self._replies.pop(cid)
        if "error" in reply:
            raise BrowserError(f"{method}: {reply['error'].get('message')} {reply['error'].get('data', '')}".rstrip())
        return reply.get("result", {})

    # --- pages -----------------------------------------------------------------------------------

    def new_page(self, width=WIDTH, height=HEIGHT):
        """Opens a tab on about:blank with a width x height viewport at device scale factor 1,
        attached with a flat session; console errors are collected from then on."""
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        page = Page(self, target, session)
        with self._lock:
            self._sessions[session] = page
        for domain in ("Page", "Runtime", "Log"):
            page.send(f"{domain}.enable")
        page.send("Page.setLifecycleEventsEnabled", {"enabled": True})
        page.set_viewport(width, height)
        return page


class Page:
    """One tab: navigation, evaluation, the lab's status, screenshots, and its console errors."""

    def __init__(self, browser, target_id, session_id):
        self.browser = browser
        self.target_id = target_id
        self.session_id = session_id
        self.errors = []                 # console errors and uncaught exceptions, as text
        self.other_events = []           # (method, params) of every other event, e.g. Page.fileChooserOpened
        self.console = collections.deque(maxlen=200)  # every console message (for failure reports)
        self._events = []                # (method, params) of the page's load events
        self._cond = threading.Condition()
        self._gone = None
        self.last_status_text = None

    def send(self, method, params=None, timeout=None):
        return self.browser.send(method, params, session_id=self.session_id, timeout=timeout)

    def _on_event(self, method, params):
        text = None
        if method == "Runtime.consoleAPICalled":
            parts = []
            for arg in params.get("args", []):
                if "value" in arg:
                    parts.append(str(arg["value"]))
                else:
                    parts.append(arg.get("description") or arg.get("unserializableValue") or arg.get("type", ""))
            line = " ".join(parts)
            self.console.append(f"console.{params.get('type')}: {line}")
            if params.get("type") in ("error", "assert"):
                text = f"console.{params.get('type')}: {line}"
        elif method == "Runtime.exceptionThrown":
            d = params.get("exceptionDetails", {})
            exc = d.get("exception", {})
            desc = exc.get("description") or d.get("text", "exception")
            text = f"uncaught exception: {desc} ({d.get('url', '')}:{d.get('lineNumber', '?')})"
            self.console.append(text)
        elif method == "Log.entryAdded":
            e = params.get("entry", {})
            line = f"log {e.get('source')} {e.get('level')}: {e.get('text')} {e.get('url', '')}".rstrip()
            self.console.append(line)
            if e.get("level") == "error":
                text = line
        elif method in ("Inspector.targetCrashed", "Inspector.detached"):
            with self._cond:
                self._gone = params.get("reason", method)
                self._cond.notify_all()
            text = f"page gone: {self._gone}"
        if text is not None:
            with self._cond:
                self.errors.append(text)
        if method in ("Page.loadEventFired", "Page.lifecycleEvent", "Page.frameNavigated"):
            with self._cond:
                self._events.append((method, params))
                self._cond.notify_all()
        elif text is None:
            with self._cond:
                self.other_events.append((method, params))
                self._cond.notify_all()

    def set_viewport(self, width, height):
        self.send("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})

    def navigate(self, url, timeout=60):
        """Loads url and waits for its load event."""
        with self._cond:
            mark = len(self._events)
        result = self.send("Page.navigate", {"url": url}, timeout=timeout)
        if result.get("errorText"):
            raise BrowserError(f"navigate {url}: {result['errorText']}")
        deadline = time.monotonic() + timeout
        with self._cond:
            while not any(m == "Page.loadEventFired" for m, _ in self._events[mark:]):
                if self._gone:
                    raise BrowserError(f"navigate {url}: page gone ({self._gone})")
                left = deadline - time.monotonic()
                if left <= 0:
                    raise BrowserError(f"navigate {url}: no load event in {timeout} s")
                self._cond.wait(left)
            del self._events[:]

    def evaluate(self, expression, await_promise=False, timeout=None):
        """Evaluates a JS expression in the page; returns its value (returnByValue)."""
        result = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                "awaitPromise": await_promise}, timeout=timeout)
        if "exceptionDetails" in result:
            d = result["exceptionDetails"]
            desc = d.get("exception", {}).get("description") or d.get("text")
            raise JavaScriptError(f"{expression[:80]}: {desc}")
        return result.get("result", {}).get("value")

    def status_text(self):
        """The text of <pre id="status">, or None while there is none."""
        text = self.evaluate("(function(){var e=document.getElementById('status');"
                             "return e ? e.textContent : null;})()")
        self.last_status_text = text
        return text

    def status(self):
        """The page's status as a dict, or None while it is missing or not (yet) JSON."""
        text = self.status_text()
        if not text:
            return None
        try:
            value = json.loads(text)
        except ValueError:
            return None
        return value if isinstance(value, dict) else None

    def wait_for_status(self, predicate, timeout, poll=0.1, fail_on_error=True):
        """Polls the status until predicate(status) is true; returns that status. Raises
        PageError at once if the status has an "error" field, StatusTimeout after timeout s."""
        deadline = time.monotonic() + timeout
        while True:
            if self._gone:
                raise BrowserError(f"page gone ({self._gone})\n{self.report()}")
            status = self.status()
            if status is not None:
                if fail_on_error and status.get("error"):
                    raise PageError(f"the page reports an error: {status['error']}\n{self.report()}")
                if predicate(status):
                    return status
            if time.monotonic() >= deadline:
                raise StatusTimeout(f"status not reached in {timeout} s\n{self.report()}")
            time.sleep(poll)

    def wait_for_frames(self, frames, timeout):
        """Waits, inside the page (a check every animation frame), until status.frames >= frames;
        returns the status then. Reacts within a frame, unlike polling from here."""
        script = """new Promise(function(resolve, reject) {
          var limit = performance.now() + %d;
          function check() {
            var e = document.getElementById('status'), s = null;
            try { s = e ? JSON.parse(e.textContent) : null; } catch (err) {}
            if (s && s.error) { resolve(s); return; }
            if (s && s.frames >= %d) { resolve(s); return; }
            if (performance.now() > limit) { resolve(s); return; }
            requestAnimationFrame(check);
          }
          check();
        })""" % (int(timeout * 1000), int(frames))
        status = self.evaluate(script, await_promise=True, timeout=timeout + 30)
        if isinstance(status, dict) and status.get("error"):
            raise PageError(f"the page reports an error: {status['error']}\n{self.report()}")
        if not isinstance(status, dict) or status.get("frames", -1) < frames:
            raise StatusTimeout(f"fewer than {frames} frames in {timeout} s\n{self.report()}")
        return status

    def screenshot(self):
        """A PNG of the viewport (bytes)."""
        data = self.send("Page.captureScreenshot", {"format": "png", "fromSurface": True})["data"]
        return base64.b64decode(data)

    def report(self):
        """What to print when something went wrong: the last status, errors, console."""
        lines = [f"last status: {self.last_status_text!r}"]
        if self.errors:
            lines.append("errors:")
            lines += [f"  {e}" for e in self.errors]
        if self.console:
            lines.append("console (last %d):" % min(len(self.console), 20))
            lines += [f"  {c}" for c in list(self.console)[-20:]]
        return "\n".join(lines)

    def close(self):
        with self.browser._lock:
            self.browser._sessions.pop(self.session_id, None)
        try:
            self.browser.send("Target.closeTarget", {"targetId": self.target_id}, timeout=10)
        except BrowserError:
            pass
