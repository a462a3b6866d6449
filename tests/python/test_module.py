"""The crawlerlab module against the C++ command line: the same engine, the same numbers."""
import json
import os
import re

import numpy as np
import pytest

import crawlerlab

PI_H_12 = 0.01579067440  # docs/model.md, "Fixed policies": reference-hive at Ns = 12


def test_simulate_is_the_cli_number(cli):
    py = crawlerlab.simulate("reference-hive", 12)
    assert py["velocity"] == pytest.approx(PI_H_12, rel=1e-6)
    c = json.loads(cli("simulate", "--suckers", "12", "--policy", "reference-hive", "--json"))
    for k in ("velocity", "cm_start", "cm_end", "steps", "wavelength", "policy", "dynamics"):
        assert py[k] == c[k], k


@pytest.mark.parametrize("params,options", [
    ({"periodic": True, "wavelength": 6}, ["--periodic", "--wavelength", "6"]),
    ({"mass": 0.5}, ["--mass", "0.5"]),
    ({"adhesion_eps": 3.0}, ["--adhesion", "3"]),
    ({"wavelength": 8}, ["--wavelength", "8"]),
])
def test_every_variant_gives_the_cli_number(cli, params, options):
    py = crawlerlab.simulate("pulse", 12, steps=5000, **params)
    c = json.loads(cli("simulate", "--suckers", "12", "--policy", "pulse", "--steps", "5000", "--json", *options))
    assert py["velocity"] == c["velocity"]
    assert py["dynamics"] == c["dynamics"]


def test_a_python_loop_over_crawler_step_is_the_engine_bit_for_bit():
    c = crawlerlab.Crawler(12)
    pol = crawlerlab.Policy("reference-hive", 12)
    c.idle_steps(c.params["equilibration_steps"])
    cm0 = c.center_of_mass
    for _ in range(20000):
        c.step(pol.act(c))
    assert c.crawling_speed(cm0, c.center_of_mass, 20000) == crawlerlab.simulate("reference-hive", 12)["velocity"]


def test_version_is_the_projects(root):
    text = open(os.path.join(root, "CMakeLists.txt")).read()
    assert crawlerlab.__version__ == re.search(r"project\(\s*CrawlerLab\s+VERSION\s+([0-9.]+)", text).group(1)


def test_local_states_are_the_springs_on_each_side():
    c = crawlerlab.Crawler(7)
    rng = np.random.default_rng(3)
    for _ in range(200):
        c.step(rng.integers(0, 2, 7).astype(np.uint8))
        b = [int(x) for x in c.spring_bits]
        expected = [b[0]] + [2 * b[i - 1] + b[i] for i in range(1, 6)] + [b[5]]
        assert [int(s) for s in crawlerlab._crawlerlab.local_states(c)] == expected


def test_arrays_are_read_only_views_of_the_engine():
    c = crawlerlab.Crawler(5)
    x = c.positions
    before = x.copy()
    c.step(np.ones(5, np.uint8))
    c.step(np.zeros(5, np.uint8))
    assert not np.array_equal(x, before), "the view follows the crawler"
    assert not x.flags.writeable
    with pytest.raises(ValueError):
        x[0] = 1.0
    assert c.spring_bits.shape == (4,) and c.spring_bits.dtype == np.uint8
    assert c.adhesion.tolist() == [0, 0, 0, 0, 0]
    del c  # the view keeps its crawler alive
    assert np.isfinite(x).all()


def test_bad_input_names_the_field():
    with pytest.raises(ValueError, match="mass"):
        crawlerlab.Crawler(12, mass=-1)
    with pytest.raises(ValueError, match="bogus"):
        crawlerlab.Crawler(12, bogus=1)
    with pytest.raises(ValueError, match="suckers"):
        crawlerlab.Crawler(1)
    with pytest.raises(ValueError, match="adhesion"):
        crawlerlab.Crawler(12).step(np.ones(11, np.uint8))
    with pytest.raises(ValueError, match="policy"):
        crawlerlab.Policy("nosuch", 12)
    with pytest.raises(ValueError, match="centers"):
        crawlerlab.train("cc", 12, max_episodes=1)


@pytest.mark.parametrize("n, params", [(7, dict(mass=0.2)), (19, dict()), (9, dict(periodic=True, wavelength=4))])
def test_a_batch_is_its_crawlers_played_one_by_one(n, params):
    # 7: one group of eight lanes, not full; 19: three groups; the ring crawler.
    rng = np.random.default_rng(3)
    ns = 12
    batch = crawlerlab.CrawlerBatch(n, ns, **params)
    single = [crawlerlab.Crawler(ns, **params) for _ in range(n)]
    for _ in range(300):
        a = rng.integers(0, 3, size=(n, ns), dtype=np.uint8)  # 2 adheres too: nonzero
        batch.step(a)
        for i, c in enumerate(single):
            c.step(a[i])
    assert batch.positions.tolist() == [list(c.positions) for c in single]
    assert batch.spring_bits.tolist() == [list(c.spring_bits) for c in single]
    assert batch.adhesion.tolist() == [list(c.adhesion) for c in single]
    assert batch.center_of_mass.tolist() == [c.center_of_mass for c in single]
    assert batch.velocity.tolist() == [c.velocity for c in single]
    assert batch.reward.tolist() == [c.reward for c in single]
    with pytest.raises(ValueError, match="actions"):
        batch.step(np.ones((n, ns - 1), np.uint8))


TINY = dict(steps_per_episode=200, schedule_episodes=20, plateau_start=20, max_episodes=30, max_attempts=1,
            exploration_episodes=5, exploration_steps=200, eval_steps=2000, best_count=3)
TINY_OPTIONS = [f"--{k.replace('_', '-')}={v}" for k, v in TINY.items()]


def test_train_is_the_cli_run(cli, tmp_path):
    seen = []
    py = crawlerlab.train("hive", 5, seed=4, out=tmp_path / "py", progress=seen.append, **TINY)
    cli("train", "--arch", "hive", "--suckers", "5", "--seed", "4", "--out", str(tmp_path / "cli"), *TINY_OPTIONS)
    assert (tmp_path / "py" / "policies.csv").read_bytes() == (tmp_path / "cli" / "policies.csv").read_bytes()
    with open(tmp_path / "cli" / "summary.json") as f:
        summary = json.load(f)
    assert py["summary"]["best_velocity"] == summary["best_velocity"]
    assert len(py["policies"]) == summary["unique_policies"]
    assert [e["phase"] for e in seen].count("exploration") == 5
    assert seen[0]["episode"] == 1 and seen[0]["phase"] == "training"
    # And its best policy plays back through Policy as through --policy DIR.
    c = json.loads(cli("simulate", "--suckers", "5", "--policy", str(tmp_path / "cli"), "--json"))
    assert crawlerlab.simulate(str(tmp_path / "py"), 5)["velocity"] == c["velocity"]


def test_train_without_out_leaves_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    import tempfile
    monkeypatch.setattr(tempfile, "tempdir", None)
    r = crawlerlab.train("distributed", 4, **TINY)
    assert r["path"] is None and r["summary"]["arch"] == "distributed"
    assert list(tmp_path.iterdir()) == []


def test_an_exception_in_progress_stops_the_run_and_propagates(tmp_path):
    def boom(_):
        raise RuntimeError("stop here")
    with pytest.raises(RuntimeError, match="stop here"):
        crawlerlab.train("hive", 5, out=tmp_path / "run", progress=boom, **TINY)
    # Stopped with a checkpoint, like Ctrl-C: `train --resume` can finish it.
    assert (tmp_path / "run" / "checkpoint.bin").exists()
    assert not (tmp_path / "run" / "summary.json").exists()


def test_fixed_policies_are_the_clis():
    names = crawlerlab.fixed_policies()
    assert "reference-hive" in names and "pulse" in names


def test_resume_finishes_a_stopped_run_as_if_it_had_not_stopped(tmp_path):
    def boom(_):
        raise RuntimeError("stop here")
    with pytest.raises(RuntimeError, match="stop here"):
        crawlerlab.train("hive", 5, out=tmp_path / "run", progress=boom, **TINY)
    r = crawlerlab.train("hive", 5, out=tmp_path / "run", resume=True, **TINY)
    whole = crawlerlab.train("hive", 5, out=tmp_path / "whole", **TINY)
    assert r["summary"]["best_velocity"] == whole["summary"]["best_velocity"]
    assert (tmp_path / "run" / "policies.csv").read_bytes() == (tmp_path / "whole" / "policies.csv").read_bytes()


def _refusal(**kw):
    with pytest.raises(ValueError) as e:
        crawlerlab.train("hive", 5, **kw)
    return str(e.value)


def test_train_refusals_name_python_arguments_not_options(tmp_path):
    # Python users pass out= and resume=True: no message may send them to --resume or --out.
    def boom(_):
        raise RuntimeError("stop here")
    with pytest.raises(RuntimeError):
        crawlerlab.train("hive", 5, out=tmp_path / "run", progress=boom, **TINY)
    held = _refusal(out=tmp_path / "run", **TINY)
    assert "resume=True" in held and held.startswith("out: ")
    other = _refusal(out=tmp_path / "run", resume=True, seed=9, **dict(TINY))
    assert "training.seed" in other
    with pytest.raises(ValueError, match="resume=True") as e:
        crawlerlab.Policy(str(tmp_path / "run"), 5)
    messages = [held, other, str(e.value)]
    crawlerlab.train("hive", 5, out=tmp_path / "run", resume=True, **TINY)
    messages.append(_refusal(out=tmp_path / "run", **TINY))
    messages.append(_refusal(out=tmp_path / "run", resume=True, **TINY))
    assert all("read_run(" in m for m in messages[-2:])
    messages.append(_refusal(out=tmp_path / "nosuch", resume=True, **TINY))
    messages.append(_refusal(resume=True, **TINY))
    for m in messages:
        assert "--" not in m and "crawlerlab train" not in m, m
    assert not (tmp_path / "nosuch").exists()


def test_failing_suckers_give_the_cli_number(cli):
    for kw, options in (({"fail": 2}, ["--fail", "2"]), ({"fail_suckers": [0, 11]}, ["--fail-sucker", "0", "--fail-sucker", "11"])):
        py = crawlerlab.simulate("reference-hive", 12, steps=5000, **kw)
        c = json.loads(cli("simulate", "--suckers", "12", "--steps", "5000", "--json", *options))
        for k in ("velocity", "failing_random", "failing_suckers"):
            assert py[k] == c[k], (kw, k)
    assert py["velocity"] < crawlerlab.simulate("reference-hive", 12, steps=5000)["velocity"]
    for kw, name in (({"fail": 13}, "fail"), ({"fail_suckers": [12]}, "fail_suckers"), ({"fail_suckers": [3, 3]}, "fail_suckers"),
                     ({"fail": 1, "fail_suckers": [2]}, "fail, fail_suckers")):
        with pytest.raises(ValueError, match="^" + name + ":"):
            crawlerlab.simulate("reference-hive", 12, **kw)
