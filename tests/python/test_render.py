"""Rendering from Python through OSMesa: the CLI's bytes, deterministic frames."""
import numpy as np
import pytest

import crawlerlab

pytestmark = pytest.mark.skipif(not crawlerlab.has_render, reason="built without the renderer")


def played_crawler(steps=200):
    c = crawlerlab.Crawler(12)
    pol = crawlerlab.Policy("reference-hive", 12)
    for _ in range(steps):
        c.step(pol.act(c))
    return c


def test_render_frame_is_an_rgb_array_the_same_every_time():
    c = played_crawler()
    a = crawlerlab.render_frame(c, 320, 120, "pi_H")
    b = crawlerlab.render_frame(c, 320, 120, "pi_H")
    assert a.shape == (120, 320, 3) and a.dtype == np.uint8
    assert np.array_equal(a, b)
    colours = {tuple(p) for p in a.reshape(-1, 3)[::7]}
    assert len(colours) > 20, "a crawler, not a blank frame"
    with pytest.raises(ValueError, match="width"):
        crawlerlab.render_frame(c, 0, 120)


def test_kymograph_writes_the_clis_png(cli, tmp_path):
    img = crawlerlab.kymograph("pulse", 12, steps=400, out=str(tmp_path / "py.png"))
    cli("kymograph", "--policy", "pulse", "--suckers", "12", "--steps", "400", "--out", str(tmp_path / "cli.png"))
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    assert img.ndim == 3 and img.shape[2] == 3


def test_kymograph_with_failing_suckers_is_the_clis(cli, tmp_path):
    crawlerlab.kymograph("pulse", 12, steps=400, out=str(tmp_path / "py.png"), fail_suckers=[3, 7])
    cli("kymograph", "--policy", "pulse", "--suckers", "12", "--steps", "400", "--fail-sucker", "3", "--fail-sucker", "7",
        "--out", str(tmp_path / "cli.png"))
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    assert not np.array_equal(crawlerlab.kymograph("pulse", 12, steps=400, fail=2), crawlerlab.kymograph("pulse", 12, steps=400))
    with pytest.raises(ValueError, match="^fail_suckers:"):
        crawlerlab.kymograph("pulse", 12, fail_suckers=[12])


def test_strip_writes_the_clis_png(cli, tmp_path):
    img = crawlerlab.strip("reference-hive", 10, frames=4, interval=7.5, width=600, out=str(tmp_path / "py.png"),
                           wavelength=5)
    cli("strip", "--policy", "reference-hive", "--suckers", "10", "--frames", "4", "--interval", "7.5", "--width", "600",
        "--wavelength", "5", "--out", str(tmp_path / "cli.png"))
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    assert img.shape[1] == 600 and img.shape[2] == 3
    with pytest.raises(ValueError, match="frames"):
        crawlerlab.strip(frames=0)
    with pytest.raises(ValueError, match="interval"):
        crawlerlab.strip(interval=1e300)


def test_write_video_writes_the_clis_mp4(cli, tmp_path):
    codec = crawlerlab.write_video(str(tmp_path / "py.mp4"), "pulse", 12, seconds=1, width=320, height=240)
    cli("video", "--policy", "pulse", "--suckers", "12", "--seconds", "1", "--size", "320x240", "--out", str(tmp_path / "cli.mp4"))
    assert codec in ("libx264", "mpeg4")
    assert (tmp_path / "py.mp4").read_bytes() == (tmp_path / "cli.mp4").read_bytes()
    with pytest.raises(ValueError, match="out"):
        crawlerlab.write_video(str(tmp_path / "x.avi"), seconds=1)


def test_env_render_mode_rgb_array():
    from crawlerlab.envs import CrawlerEnv
    env = CrawlerEnv(suckers=8, render_mode="rgb_array", render_size=(200, 100))
    env.reset()
    frame = env.render()
    assert frame.shape == (100, 200, 3)


@pytest.mark.skipif(not crawlerlab.has_render, reason="built without the renderer")
@pytest.mark.parametrize("call,kwargs,field", [
    ("strip", {"panel_height": 5}, "panel_height:"),
    ("write_video", {"steps_per_frame": 0}, "steps_per_frame:"),
    ("write_video", {"width": 5}, "width, height:"),
])
def test_bad_picture_arguments_are_named_as_python_keywords(call, kwargs, field, tmp_path):
    if call == "write_video":
        kwargs = dict(kwargs, out=str(tmp_path / "v.mp4"))
    with pytest.raises(ValueError) as e:
        getattr(crawlerlab, call)(**kwargs)
    assert str(e.value).startswith(field) and "-" not in str(e.value).split(":")[0]
    assert not list(tmp_path.iterdir()), "nothing written"


@pytest.mark.skipif(not crawlerlab.has_render, reason="built without the renderer")
def test_font_scale_and_the_default_interval_are_the_clis(cli, tmp_path):
    img = crawlerlab.strip("reference-hive", 8, frames=3, width=600, font_scale=2, out=str(tmp_path / "py.png"))
    cli("strip", "--policy", "reference-hive", "--suckers", "8", "--frames", "3", "--width", "600", "--font-scale", "2",
        "--out", str(tmp_path / "cli.png"))
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    assert img.shape[1] == 600
    crawlerlab.kymograph("reference-hive", 8, steps=300, font_scale=1.5, out=str(tmp_path / "pk.png"))
    cli("kymograph", "--policy", "reference-hive", "--suckers", "8", "--steps", "300", "--font-scale", "1.5",
        "--out", str(tmp_path / "ck.png"))
    assert (tmp_path / "pk.png").read_bytes() == (tmp_path / "ck.png").read_bytes()
    with pytest.raises(ValueError, match="^font_scale:"):
        crawlerlab.strip(font_scale=9)
    with pytest.raises(ValueError, match="^font_scale:"):
        crawlerlab.kymograph(font_scale=0.1)
