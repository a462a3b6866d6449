"""What a user does on the lab's web page, in headless Chromium: a click and a touch on a sucker
intervene, a policy file comes in by the file picker and by a drop, and Export's buttons
download a policy file and a screen PNG (tests/web/README.md). The page's status gives the
named widgets' rectangles and the suckers' screen positions, so the tests click what a user
would. Needs CRAWLERLAB_WEB_SITE (the real site: the mock has no panel)."""
import json
import os
import subprocess
import time

import pytest

import pngio

if not os.environ.get("CRAWLERLAB_WEB_SITE"):
    pytest.skip("CRAWLERLAB_WEB_SITE is not set: build the site (bash scripts/build-web.sh) and set "
                "CRAWLERLAB_WEB_SITE=build-web/site to run the browser tests", allow_module_level=True)


@pytest.fixture(autouse=True)
def real_site(site):
    if site.is_mock:
        pytest.skip("the mock page has no panel to click")


def click(page, x, y):
    """A left click at (x, y), the mouse first moved there (ImGui hovers before it clicks)."""
    page.send("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x, "y": y})
    time.sleep(0.15)
    for kind in ("mousePressed", "mouseReleased"):
        page.send("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left", "clickCount": 1})
        time.sleep(0.05)


def click_widget(page, name, timeout=20):
    status = page.wait_for_status(lambda s: name in s.get("widgets", {}), timeout=timeout)
    x0, y0, x1, y1 = status["widgets"][name]
    click(page, (x0 + x1) / 2, (y0 + y1) / 2)


def sucker_point(status, i):
    view = status["view"]
    return view["sucker_x"][i], view["y"] + view["h"] / 2


def wait_for_event(page, method, timeout=20):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        for m, params in list(page.other_events):
            if m == method:
                return params
        time.sleep(0.05)
    raise AssertionError(f"no {method} within {timeout} s")


def wait_for_file(path, timeout=20):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if os.path.isfile(path) and os.path.getsize(path) > 0:
            return path
        time.sleep(0.1)
    raise AssertionError(f"{path} was not downloaded within {timeout} s (folder holds "
                         f"{sorted(os.listdir(os.path.dirname(path)))})")


@pytest.fixture(scope="module")
def policy_file(native, tmp_path_factory):
    """A hive policy file of 6 suckers, trained natively."""
    out = tmp_path_factory.mktemp("web-policy") / "run"
    r = subprocess.run([native, "train", "--arch", "hive", "--suckers", "6", "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return str(out / "best_policy.json")


def test_click_and_touch_mark_suckers_failing(page, server):
    page.navigate(server.page_url("policy=reference-hive&suckers=12"))
    status = page.wait_for_status(lambda s: "view" in s and s["frames"] >= 30, timeout=60)
    assert status["overrides"]["fail"] == 0
    # Paused, so that the suckers stay where the status says they are.
    click_widget(page, "play")
    page.wait_for_status(lambda s: s["playing"] is False, timeout=10)
    # The click mode is "fail" by default: a click marks the sucker failing.
    click(page, *sucker_point(page.status(), 4))
    page.wait_for_status(lambda s: s["overrides"]["fail"] == 1, timeout=10)
    # A tap does the same, once (emscripten's GLFW takes touches as the mouse; page.js keeps the
    # browser from following the tap with mouse events of its own, which would undo it).
    page.send("Emulation.setTouchEmulationEnabled", {"enabled": True, "maxTouchPoints": 1})
    try:
        x, y = sucker_point(page.status(), 8)
        page.send("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": [{"x": x, "y": y}]})
        time.sleep(0.1)
        page.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})
        page.wait_for_status(lambda s: s["overrides"]["fail"] == 2, timeout=10)
        time.sleep(0.5)
        assert page.status()["overrides"]["fail"] == 2, "one tap, one click"
    finally:
        page.send("Emulation.setTouchEmulationEnabled", {"enabled": False})
    assert not page.errors, "\n".join(page.errors)


def test_policy_by_picker_and_drop_then_downloads(page, browser, server, policy_file, tmp_path):
    downloads = tmp_path / "downloads"
    downloads.mkdir()
    browser.send("Browser.setDownloadBehavior", {"behavior": "allow", "downloadPath": str(downloads)})
    page.send("Page.setInterceptFileChooserDialog", {"enabled": True})
    page.navigate(server.page_url("suckers=12"))
    page.wait_for_frames(10, timeout=60)

    # The file picker: "policy file / run" opens it (the page has no paths to type), then the file.
    click_widget(page, "controller:1")
    chooser = wait_for_event(page, "Page.fileChooserOpened")
    page.send("DOM.setFileInputFiles", {"files": [policy_file], "backendNodeId": chooser["backendNodeId"]})
    status = page.wait_for_status(lambda s: str(s.get("policy", "")).endswith("best_policy.json"), timeout=20)
    assert status["policy"] == "/uploads/best_policy.json"
    assert status["suckers"] == 6, "a policy file plays on its own crawler"

    # Save policy: the played policy comes back as a download with the same tables.
    click_widget(page, "save_policy")
    saved = json.load(open(wait_for_file(str(downloads / "lab-policy-001.json"))))
    original = json.load(open(policy_file))
    assert saved["arch"] == original["arch"] and saved["tables"] == original["tables"], saved

    # Screen PNG: the whole page.
    click_widget(page, "export_screen")
    png = open(wait_for_file(str(downloads / "lab-screen-001.png")), "rb").read()
    width, height, _rgb = pngio.read_png(png)
    assert (width, height) == (pngio.WIDTH, pngio.HEIGHT)

    # "Open policy file..." opens the picker again.
    page.other_events.clear()
    click_widget(page, "open_policy")
    wait_for_event(page, "Page.fileChooserOpened")

    # A drop: the same file under another name, dropped on the page.
    text = open(policy_file).read()
    page.evaluate(
        "(() => { const dt = new DataTransfer();"
        f" dt.items.add(new File([{json.dumps(text)}], 'dropped.json', {{type: 'application/json'}}));"
        " window.dispatchEvent(new DragEvent('drop', {dataTransfer: dt, bubbles: true, cancelable: true}));"
        " return true; })()")
    page.wait_for_status(lambda s: s.get("policy") == "/uploads/dropped.json", timeout=20)
    assert not page.errors, "\n".join(page.errors)
