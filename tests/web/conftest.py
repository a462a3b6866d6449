"""pytest set-up of the browser tests (tests/web/README.md): the site served over HTTP on a free
localhost port, one headless Chromium for the whole session, a fresh page per test, the native
crawlerlab executable, and the session's report (measurements written to $CRAWLERLAB_WEB_REPORT
or printed at the end).

Environment:
  CRAWLERLAB_WEB_SITE      the site folder (build-web/site, or tests/web/mock for the harness's
                           mock page); relative paths are taken from the current folder, then
                           from the repository's root
  CRAWLERLAB_BUILD_DIR     the native build (default: build), for the crawlerlab executable
  CRAWLERLAB_WEB_REPORT    where to write the session's measurements as JSON (else printed)
  CRAWLERLAB_UPDATE_GOLDEN =1: the screenshot test writes its golden image instead of comparing
  CRAWLERLAB_CHROMIUM      the browser (default /usr/bin/chromium)
"""
import functools
import http.server
import json
import os
import tempfile
import threading

import pytest

import browser as browser_mod

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
MOCK_SITE = os.path.join(HERE, "mock")
MOCK_MARKER = 'name="crawlerlab-mock"'
# What bash scripts/build-web.sh writes into build-web/site.
SITE_FILES = ("index.html", "crawlerlab-lab.js", "crawlerlab-lab.wasm")

_report = {}
_artifacts = []


def resolve(path):
    """An environment path: absolute, or relative to the current folder, else to the repo root."""
    if os.path.isabs(path) or os.path.exists(path):
        return os.path.abspath(path)
    return os.path.join(ROOT, path)


class Site:
    def __init__(self, path):
        self.path = path
        index = os.path.join(path, "index.html")
        with open(index, encoding="utf-8", errors="replace") as f:
            self.is_mock = MOCK_MARKER in f.read()


class _Handler(http.server.SimpleHTTPRequestHandler):
    extensions_map = dict(http.server.SimpleHTTPRequestHandler.extensions_map,
                          **{".wasm": "application/wasm", ".js": "text/javascript",
                             ".mjs": "text/javascript", ".json": "application/json",
                             ".data": "application/octet-stream"})

    def log_message(self, *args):
        pass

    def do_GET(self):
        # The browser asks for /favicon.ico on its own; a site without one gets "204 No Content"
        # rather than a 404 that Chromium would log as a console error of the page.
        if self.path.split("?")[0] == "/favicon.ico" and not os.path.exists(
                os.path.join(self.directory, "favicon.ico")):
            self.send_response(204)
            self.end_headers()
            return
        super().do_GET()

    def end_headers(self):
        self.send_header("Cache-Control", "no-store")
        super().end_headers()


class Server:
    """Serves a folder on 127.0.0.1 (a free port) in a thread until closed."""

    def __init__(self, directory):
        self.directory = directory
        self.httpd = http.server.ThreadingHTTPServer(
            ("127.0.0.1", 0), functools.partial(_Handler, directory=directory))
        self.httpd.daemon_threads = True
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/"
        self.thread = threading.Thread(target=self.httpd.serve_forever, name="site-server", daemon=True)
        self.thread.start()

    def page_url(self, query=""):
        """The page's URL with query (without its '?'; '' for no parameters)."""
        return self.url + (("?" + query) if query else "")

    def close(self):
        self.httpd.shutdown()
        self.httpd.server_close()
        self.thread.join(timeout=5)


@pytest.fixture(scope="session")
def site():
    """The site under test (CRAWLERLAB_WEB_SITE); a missing or incomplete site fails the test."""
    value = os.environ.get("CRAWLERLAB_WEB_SITE")
    if not value:
        pytest.skip("CRAWLERLAB_WEB_SITE is not set")
    path = resolve(value)
    if not os.path.isfile(os.path.join(path, "index.html")):
        pytest.fail(f"CRAWLERLAB_WEB_SITE={value}: no index.html in {path} "
                    "(build the site with: bash scripts/build-web.sh)")
    s = Site(path)
    if not s.is_mock:
        missing = [f for f in SITE_FILES if not os.path.isfile(os.path.join(path, f))]
        if missing:
            pytest.fail(f"CRAWLERLAB_WEB_SITE={value}: {', '.join(missing)} missing in {path}")
    return s


@pytest.fixture(scope="session")
def server(site):
    srv = Server(site.path)
    yield srv
    srv.close()


@pytest.fixture(scope="session")
def mock_server():
    srv = Server(MOCK_SITE)
    yield srv
    srv.close()


@pytest.fixture(scope="session")
def browser():
    exe = os.environ.get("CRAWLERLAB_CHROMIUM", browser_mod.CHROMIUM)
    if not os.access(exe, os.X_OK):
        pytest.fail(f"no browser at {exe}: apt-get install -y --no-install-recommends chromium")
    with browser_mod.Browser(executable=exe) as b:
        yield b


@pytest.fixture
def page(browser):
    """A fresh 1280x800 tab; closed after the test."""
    p = browser.new_page()
    yield p
    p.close()


@pytest.fixture(scope="session")
def native():
    """The native crawlerlab executable of CRAWLERLAB_BUILD_DIR (default build)."""
    build = resolve(os.environ.get("CRAWLERLAB_BUILD_DIR", "build"))
    exe = os.path.join(build, "ui", "crawlerlab")
    if not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
        exe = None
        for dirpath, _dirs, files in os.walk(build):
            if "crawlerlab" in files:
                cand = os.path.join(dirpath, "crawlerlab")
                if os.path.isfile(cand) and os.access(cand, os.X_OK):
                    exe = cand
                    break
    if exe is None:
        pytest.fail(f"no crawlerlab executable under {build} (set CRAWLERLAB_BUILD_DIR to the native build)")
    return exe


@pytest.fixture(scope="session")
def web_report():
    """A dict for the session's measurements: written as JSON to $CRAWLERLAB_WEB_REPORT at the
    end of the session, else printed in pytest's summary."""
    return _report


@pytest.fixture(scope="session")
def artifacts():
    """A temporary folder (made on first use, kept) for screenshots and diffs of failed checks."""
    if not _artifacts:
        _artifacts.append(tempfile.mkdtemp(prefix="crawlerlab-web-"))
    return _artifacts[0]


def pytest_sessionfinish(session, exitstatus):
    if _artifacts and not os.listdir(_artifacts[0]):
        os.rmdir(_artifacts[0])
        _artifacts.clear()
    path = os.environ.get("CRAWLERLAB_WEB_REPORT")
    if path and _report:
        with open(path, "w", encoding="utf-8") as f:
            json.dump(_report, f, indent=2, sort_keys=True)
            f.write("\n")


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    if _artifacts:
        terminalreporter.write_line(f"screenshots and diffs of failed checks: {_artifacts[0]}")
    if not _report:
        return
    path = os.environ.get("CRAWLERLAB_WEB_REPORT")
    terminalreporter.section("crawlerlab web report")
    if path:
        terminalreporter.write_line(f"written to {path}")
    else:
        terminalreporter.write_line(json.dumps(_report, indent=2, sort_keys=True))
