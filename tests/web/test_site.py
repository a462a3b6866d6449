"""The lab's web page in headless Chromium (tests/web/README.md): the engine's numbers against the
native build, live training, the picture at 1280x800 against a golden image, no console errors,
and the page's budgets (size, first frame, frame rate, engine speed).

Needs CRAWLERLAB_WEB_SITE (the folder bash scripts/build-web.sh writes, build-web/site); without
it the module is skipped. Pointed at the harness's mock page (tests/web/mock) it checks only the
harness's mechanics: what the mock's made-up numbers cannot match is skipped there."""
import gzip
import json
import os
import subprocess
import time

import pytest

import pngio

if not os.environ.get("CRAWLERLAB_WEB_SITE"):
    pytest.skip("CRAWLERLAB_WEB_SITE is not set: build the site (bash scripts/build-web.sh) and set "
                "CRAWLERLAB_WEB_SITE=build-web/site to run the browser tests",
                allow_module_level=True)

HERE = os.path.dirname(os.path.abspath(__file__))
GOLDEN_DIR = os.path.join(HERE, "golden")

# pi_H's hive table, one action per named local state in order ->|<-, ->|->, <-|<-, <-|->,
# base|<-, base|->, ->|tip, <-|tip (engine/local_state.h): adhere in <-|<-, base|<- and <-|tip
# (learning/fixed_policies.h).
PI_H_HIVE = [0, 0, 1, 0, 1, 0, 0, 1]

WIDTH, HEIGHT = pngio.WIDTH, pngio.HEIGHT

# Budgets.
MAX_SITE_BYTES = 6_000_000
MAX_SITE_GZIP_BYTES = 2_000_000
MAX_FIRST_FRAME_MS = 3000.0
MIN_FPS = 30.0


def open_lab(page, server, query="", timeout=60):
    page.navigate(server.page_url(query), timeout=timeout)


def assert_no_errors(page):
    assert not page.errors, "console errors or uncaught exceptions:\n" + "\n".join(page.errors)


def run_native(native, *args):
    r = subprocess.run([native, *args], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, f"{native} {' '.join(args)}: exit {r.returncode}\n{r.stderr}"
    return json.loads(r.stdout)


def test_velocity_matches_native(page, server, site, native, web_report):
    """The page plays reference-hive for steps=20000 and gets the native velocity."""
    open_lab(page, server, "policy=reference-hive&suckers=12&steps=20000")
    status = page.wait_for_status(lambda s: "velocity" in s, timeout=120)
    expected = run_native(native, "simulate", "--policy", "reference-hive", "--suckers", "12",
                          "--steps", "20000", "--json")
    web_report["velocity"] = {"page": status["velocity"], "native": expected["velocity"],
                              "steps": status.get("steps")}
    assert_no_errors(page)
    assert status.get("steps") == 20000, f"status.steps is {status.get('steps')}, not 20000"
    if site.is_mock:
        pytest.skip(f"mock site: velocity {status['velocity']} not compared with the native {expected['velocity']}")
    assert status["velocity"] == pytest.approx(expected["velocity"], rel=1e-9, abs=0), (
        f"page velocity {status['velocity']!r}, native {expected['velocity']!r}")


def test_training_hive_finds_pi_h(page, server, web_report):
    """Live training of a hive of 12 at full speed reaches pi_H's table as its greedy policy."""
    start = time.monotonic()
    open_lab(page, server, "train=hive&suckers=12&rate=0")

    def reached(s):
        if s.get("greedy_policy") == PI_H_HIVE:
            return True
        if s.get("phase") == "done":
            raise AssertionError(f"training ended without pi_H: greedy policy {s.get('greedy_policy')}, "
                                 f"episode {s.get('episode')}, attempt {s.get('attempt')}")
        return False

    status = page.wait_for_status(reached, timeout=300, poll=0.25)
    wall = time.monotonic() - start
    web_report["training"] = {"wall_seconds": round(wall, 2), "episode": status.get("episode"),
                              "attempt": status.get("attempt"), "phase": status.get("phase")}
    assert status.get("arch") == "hive", f"status.arch is {status.get('arch')!r}"
    assert isinstance(status.get("episode"), int), f"no integer episode in {status}"
    assert isinstance(status.get("attempt"), int), f"no integer attempt in {status}"
    assert_no_errors(page)


def test_screenshot_matches_golden(page, server, site, artifacts, web_report):
    """The page at 1280x800, playing reference-hive, after 60 frames, against the golden image."""
    open_lab(page, server, "policy=reference-hive&suckers=12")
    status = page.wait_for_frames(60, timeout=90)
    png = page.screenshot()
    assert_no_errors(page)
    name = "mock-1280x800.png" if site.is_mock else "lab-1280x800.png"
    golden = os.path.join(GOLDEN_DIR, name)
    actual_path = os.path.join(artifacts, "actual-" + name)
    with open(actual_path, "wb") as f:
        f.write(png)
    img = pngio.read_png(png)

    # Whatever the golden says: the right size, not blank, a panel.
    assert (status.get("width"), status.get("height")) == (WIDTH, HEIGHT), (
        f"the page says it is {status.get('width')}x{status.get('height')}")
    problems = pngio.screenshot_problems(img)
    assert not problems, "; ".join(problems) + f": {actual_path}"

    if os.environ.get("CRAWLERLAB_UPDATE_GOLDEN") == "1":
        os.makedirs(GOLDEN_DIR, exist_ok=True)
        with open(golden, "wb") as f:
            f.write(png)
        os.remove(actual_path)
        pytest.skip(f"CRAWLERLAB_UPDATE_GOLDEN=1: wrote {os.path.relpath(golden)}; look at it, then commit it")
    if not os.path.isfile(golden):
        pytest.fail(f"no golden image {os.path.relpath(golden)}: make it with CRAWLERLAB_UPDATE_GOLDEN=1 "
                    f"(this run's screenshot: {actual_path})")

    expected = pngio.read_png_file(golden)
    fraction, panel_fraction, diff, ok = pngio.compare_with_golden(img, expected)
    web_report["screenshot"] = {"frames": status.get("frames"), "differing": round(fraction, 5),
                                "panel_differing": round(panel_fraction, 5)}
    if not ok:
        diff_path = os.path.join(artifacts, "diff-" + name)
        pngio.write_png(diff_path, *diff)
        pytest.fail(f"screenshot differs from {os.path.relpath(golden)}: {fraction:.2%} of the pixels "
                    f"(at most {pngio.MAX_DIFFERING:.0%}), {panel_fraction:.2%} of the panel (at most "
                    f"{pngio.MAX_PANEL_DIFFERING:.0%}) by more than {pngio.PIXEL_THRESHOLD} in a channel\n"
                    f"  actual:   {actual_path}\n  diff:     {diff_path}\n  expected: {golden}")
    os.remove(actual_path)


def test_default_page_has_no_console_errors(page, server):
    """The page without parameters loads and draws 120 frames with no console error."""
    open_lab(page, server, "")
    page.wait_for_frames(120, timeout=120)
    assert_no_errors(page)


def _site_sizes(path):
    total = zipped = 0
    files = {}
    for dirpath, _dirs, names in os.walk(path):
        for n in sorted(names):
            full = os.path.join(dirpath, n)
            with open(full, "rb") as f:
                data = f.read()
            z = len(gzip.compress(data, compresslevel=9, mtime=0))
            files[os.path.relpath(full, path)] = {"bytes": len(data), "gzip_bytes": z}
            total += len(data)
            zipped += z
    return total, zipped, files


def test_budgets(browser, server, site, native, web_report):
    """Site size, first frame, frame rate while playing at 1280x800, and the page's engine speed
    against the native one (reported, not asserted)."""
    total, zipped, files = _site_sizes(site.path)
    budgets = {"site_bytes": total, "site_gzip_bytes": zipped, "files": files}

    # First frame and frame rate: a first visit (no cache), playing reference-hive.
    page = browser.new_page()
    try:
        page.send("Network.enable")
        page.send("Network.setCacheDisabled", {"cacheDisabled": True})
        open_lab(page, server, "policy=reference-hive&suckers=12")
        status = page.wait_for_status(lambda s: s.get("first_frame_ms") is not None, timeout=60)
        first_frame = float(status["first_frame_ms"])
        # About 5 s of playing after the first frame, then the page's own frame rate.
        status = page.wait_for_status(
            lambda s: page.evaluate("performance.now()") - first_frame >= 5000, timeout=60, poll=0.25)
        fps = float(status["fps"])
        budgets.update(first_frame_ms=round(first_frame, 1), fps=round(fps, 2),
                       frames_after_5s=status.get("frames"), size=[status.get("width"), status.get("height")])
        assert_no_errors(page)
    finally:
        page.close()

    # The engine: steps=2000000 (a tenth of a second or more) in the page, then natively in the
    # same sitting (best of 3).
    page = browser.new_page()
    try:
        open_lab(page, server, "policy=reference-hive&suckers=12&steps=2000000")
        status = page.wait_for_status(lambda s: "velocity" in s, timeout=120)
        assert_no_errors(page)
    finally:
        page.close()
    page_sps = status["steps"] / status["sim_seconds"] if status.get("sim_seconds") else float("inf")
    native_sps = max(run_native(native, "simulate", "--policy", "reference-hive", "--suckers", "12",
                                "--steps", "2000000", "--json")["steps_per_second"] for _ in range(3))
    budgets.update(page_steps=status["steps"], page_sim_seconds=status.get("sim_seconds"),
                   page_steps_per_second=page_sps, native_steps_per_second=native_sps,
                   page_over_native=page_sps / native_sps)
    if site.is_mock:
        budgets["mock"] = True
    web_report["budgets"] = budgets

    failed = []
    if total > MAX_SITE_BYTES:
        failed.append(f"site is {total} bytes (budget {MAX_SITE_BYTES})")
    if zipped > MAX_SITE_GZIP_BYTES:
        failed.append(f"site is {zipped} bytes gzipped (budget {MAX_SITE_GZIP_BYTES})")
    if first_frame > MAX_FIRST_FRAME_MS:
        failed.append(f"first frame at {first_frame:.0f} ms (budget {MAX_FIRST_FRAME_MS:.0f} ms)")
    if fps < MIN_FPS:
        failed.append(f"{fps:.1f} fps at {WIDTH}x{HEIGHT} while playing (budget {MIN_FPS:.0f})")
    assert not failed, "over budget:\n  " + "\n  ".join(failed) + "\n" + json.dumps(
        {k: v for k, v in budgets.items() if k != "files"}, indent=2)
