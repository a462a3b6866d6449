"""The browser harness's own tests, on its mock page (tests/web/mock): the DevTools client, the
collection of console errors, the status waits, the PNG reader and writer, the browser's
clean-up, and how test_site.py treats a missing site. Needs only Chromium, no site."""
import os
import subprocess
import sys
import time

import pytest

import browser as browser_mod
import pngio

if not os.access(os.environ.get("CRAWLERLAB_CHROMIUM", browser_mod.CHROMIUM), os.X_OK):
    pytest.skip("no Chromium (apt-get install -y --no-install-recommends chromium)", allow_module_level=True)

HERE = os.path.dirname(os.path.abspath(__file__))


def test_viewport_status_and_webgl2(page, mock_server):
    page.navigate(mock_server.page_url("policy=reference-hive&suckers=12"))
    status = page.wait_for_frames(5, timeout=30)
    assert page.evaluate("[innerWidth, innerHeight, devicePixelRatio]") == [1280, 800, 1]
    assert (status["width"], status["height"]) == (1280, 800)
    assert status["mock"] is True and status["policy"] == "reference-hive" and status["suckers"] == 12
    renderer = page.evaluate("""(function(){var g=document.createElement('canvas').getContext('webgl2');
        if(!g) return null; var d=g.getExtension('WEBGL_debug_renderer_info');
        return d ? g.getParameter(d.UNMASKED_RENDERER_WEBGL) : g.getParameter(g.RENDERER);})()""")
    assert renderer, "no WebGL2 context"
    assert "SwiftShader" in renderer, renderer
    assert not page.errors, page.errors


def test_console_error_is_collected(page, mock_server):
    page.navigate(mock_server.page_url("console=error"))
    page.wait_for_frames(2, timeout=30)
    assert any("console.error: mock: a console error" in e for e in page.errors), page.errors


def test_uncaught_exception_is_collected(page, mock_server):
    page.navigate(mock_server.page_url("throw=1"))
    page.wait_for_frames(3, timeout=30)
    assert any(e.startswith("uncaught exception:") and "as asked" in e for e in page.errors), page.errors


def test_status_error_fails_the_wait(page, mock_server):
    page.navigate(mock_server.page_url("error=no+wasm"))
    with pytest.raises(browser_mod.PageError, match="no wasm"):
        page.wait_for_status(lambda s: "velocity" in s, timeout=10)
    with pytest.raises(browser_mod.PageError, match="no wasm"):
        page.wait_for_frames(10, timeout=10)


def test_status_timeout_reports_the_last_status(page, mock_server):
    page.navigate(mock_server.page_url())
    start = time.monotonic()
    with pytest.raises(browser_mod.StatusTimeout, match="last status: .*frames"):
        page.wait_for_status(lambda s: s.get("frames", 0) < 0, timeout=1)
    assert time.monotonic() - start < 5


def test_evaluate_raises_on_a_throw(page):
    with pytest.raises(browser_mod.JavaScriptError, match="boom"):
        page.evaluate("(function(){ throw new Error('boom'); })()")
    assert page.evaluate("1 + 2") == 3
    assert page.evaluate("Promise.resolve({a: [1, 2]})", await_promise=True) == {"a": [1, 2]}


def test_screenshot_decodes_to_the_page(page, mock_server):
    """Chromium's PNG (any filters) through pngio: the panel's and the canvas's colours where
    the mock draws them."""
    page.navigate(mock_server.page_url())
    page.wait_for_frames(3, timeout=30)
    w, h, rgb = pngio.read_png(page.screenshot())
    assert (w, h) == (1280, 800)

    def pixel(x, y):
        i = (y * w + x) * 3
        return tuple(rgb[i:i + 3])

    assert pixel(200, 400) == (0xE6, 0xE9, 0xEE)          # the panel's background (CSS)
    assert all(abs(a - b) <= 2 for a, b in zip(pixel(1200, 120), (247, 248, 250)))  # WebGL clear colour
    assert all(abs(a - b) <= 2 for a, b in zip(pixel(700, 320), (217, 212, 199)))   # a WebGL rectangle


def test_png_round_trip_and_compare(tmp_path):
    w, h = 7, 5
    rgb = bytes((x * 30 + c * 7 + y * 11) % 256 for y in range(h) for x in range(w) for c in range(3))
    path = str(tmp_path / "a.png")
    pngio.write_png(path, w, h, rgb)
    assert pngio.read_png_file(path) == (w, h, rgb)
    img = (w, h, rgb)
    assert pngio.compare(img, img, 0)[0] == 0
    changed = bytearray(rgb)
    changed[0] = (changed[0] + 100) % 256
    fraction, diff = pngio.compare((w, h, bytes(changed)), img, 48)
    assert fraction == pytest.approx(1 / (w * h))
    assert diff[2][0:3] == b"\xff\x00\x00"
    assert pngio.crop(img, 1, 1, 3, 2) == (2, 1, rgb[(1 * w + 1) * 3:(1 * w + 3) * 3])
    with pytest.raises(pngio.PngError):
        pngio.read_png(b"not a png")


def _group_alive(pgid):
    """Live (not zombie) processes of a process group."""
    alive = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        fields = stat[stat.rfind(")") + 2:].split()
        if fields[0] != "Z" and int(fields[2]) == pgid:
            alive.append(int(pid))
    return alive


def test_browser_is_killed_even_on_failure():
    with pytest.raises(RuntimeError, match="a failing test"):
        with browser_mod.Browser() as b:
            b.new_page()
            pgid = b._proc.pid
            profile = b.profile
            assert _group_alive(pgid)
            raise RuntimeError("a failing test")
    deadline = time.monotonic() + 10
    while _group_alive(pgid) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not _group_alive(pgid), f"browser processes left: {_group_alive(pgid)}"
    assert not os.path.exists(profile)
    with pytest.raises(browser_mod.BrowserError):
        b.send("Browser.getVersion", timeout=1)


def _run_site_tests(site, *args):
    env = dict(os.environ)
    env.pop("CRAWLERLAB_WEB_SITE", None)
    env.pop("CRAWLERLAB_WEB_REPORT", None)
    if site is not None:
        env["CRAWLERLAB_WEB_SITE"] = site
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                           os.path.join(HERE, "test_site.py"), *args],
                          capture_output=True, text=True, env=env, timeout=120)


def test_site_tests_skip_without_a_site():
    r = _run_site_tests(None, "-rs")
    # pytest's exit code for "no tests collected": the module skips as a whole. (Run with the
    # rest of tests/web, the harness's own tests make it 0.)
    assert r.returncode == 5, r.stdout + r.stderr
    assert "CRAWLERLAB_WEB_SITE is not set" in r.stdout and "1 skipped" in r.stdout, r.stdout


def test_site_tests_fail_on_a_missing_site(tmp_path):
    r = _run_site_tests(str(tmp_path / "no-site"), "-k", "default_page")
    assert r.returncode == 1, r.stdout + r.stderr
    assert "no index.html" in r.stdout and "1 error" in r.stdout, r.stdout
    (tmp_path / "half").mkdir()
    (tmp_path / "half" / "index.html").write_text("<!doctype html>")
    r = _run_site_tests(str(tmp_path / "half"), "-k", "default_page")
    assert r.returncode == 1, r.stdout + r.stderr
    assert "crawlerlab-lab.js, crawlerlab-lab.wasm missing" in r.stdout, r.stdout


def _mock_golden():
    return pngio.read_png_file(os.path.join(HERE, "golden", "mock-1280x800.png"))


def _paint(img, x0, y0, x1, y1, colour):
    w, h, rgb = img
    out = bytearray(rgb)
    for y in range(y0, y1):
        out[(y * w + x0) * 3:(y * w + x1) * 3] = bytes(colour) * (x1 - x0)
    return w, h, bytes(out)


def test_screenshot_checks_pass_the_mock_after_60_frames(page, mock_server):
    page.navigate(mock_server.page_url("policy=reference-hive&suckers=12"))
    page.wait_for_frames(60, timeout=60)
    img = pngio.read_png(page.screenshot())
    assert pngio.screenshot_problems(img) == []
    fraction, panel_fraction, _diff, ok = pngio.compare_with_golden(img, _mock_golden())
    assert ok, (fraction, panel_fraction)


def test_screenshot_checks_fail_on_a_broken_page():
    golden = _mock_golden()
    w, h, rgb = golden
    assert pngio.screenshot_problems(golden) == []
    assert pngio.compare_with_golden(golden, golden)[3]

    blank = _paint(golden, 0, 0, w, h, (255, 255, 255))
    assert any("blank" in p for p in pngio.screenshot_problems(blank))
    assert not pngio.compare_with_golden(blank, golden)[3]

    small = pngio.crop(golden, 0, 0, 1024, 768)
    assert "not 1280x800" in pngio.screenshot_problems(small)[0]

    # The panel gone: its region painted with the view's background.
    no_panel = _paint(golden, 0, 0, 440, h, (247, 248, 250))
    assert any("no control panel" in p for p in pngio.screenshot_problems(no_panel))
    assert not pngio.compare_with_golden(no_panel, golden)[3]

    # The whole layout 16 px to the right (as a wrong scale or margin would put it).
    shifted = (w, h, b"".join(bytes(rgb[(y * w) * 3:(y * w) * 3 + 3]) * 16
                              + rgb[(y * w) * 3:((y + 1) * w - 16) * 3] for y in range(h)))
    assert pngio.screenshot_problems(shifted) == []
    assert not pngio.compare_with_golden(shifted, golden)[3]
