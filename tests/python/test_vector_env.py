"""crawlerlab.envs.CrawlerVectorEnv: the same bits as CrawlerBatch (the engine in lanes) and as
one Crawler per environment with the observation and reward computed here in Python, and
Gymnasium 1.x's vector conventions: next-step autoreset, truncation, seeding, buffers."""
import json
import threading

import numpy as np
import pytest

import crawlerlab
from crawlerlab.envs import CrawlerVectorEnv

EQUILIBRATION = 1000  # the [crawler] default of equilibration_steps


def python_reward(velocity):
    """The learners' reward, as docs/model.md defines it: v when positive, else -1."""
    return velocity if velocity > 0 else -1.0


def local_states_in_python(bits):
    """Each sucker's local state from the spring bits: tail and head their one spring, inner
    suckers left bit * 2 + right bit (docs/model.md, "Local states and actions")."""
    ns = len(bits) + 1
    return [bits[0]] + [2 * bits[i - 1] + bits[i] for i in range(1, ns - 1)] + [bits[ns - 2]]


def centre_states_in_python(bits, centers, n):
    """Centre c's state: the n - 1 springs inside it, the first the most significant bit."""
    return [int("".join(str(int(b)) for b in bits[c * n:c * n + n - 1]), 2) if n > 1 else 0 for c in range(centers)]


def centre_adhesion_in_python(actions, n):
    """Centre c's action as its n suckers' adhesion, the first sucker the most significant bit."""
    return np.array([(int(a) >> (n - 1 - j)) & 1 for a in actions for j in range(n)], dtype=np.uint8)


def test_central_view_is_the_batch_bit_for_bit():
    n, ns = 13, 12  # 13: a last group of lanes only partly used
    env = CrawlerVectorEnv(n, suckers=ns, max_steps=1000)
    batch = crawlerlab.CrawlerBatch(n, ns)
    obs, info = env.reset(seed=0)
    batch.reset()
    batch.idle_steps(EQUILIBRATION)
    assert obs.shape == (n, ns - 1) and obs.dtype == np.int8 and info == {}
    np.testing.assert_array_equal(obs, batch.spring_bits)
    rng = np.random.default_rng(1)
    for _ in range(300):
        a = rng.integers(0, 2, size=(n, ns), dtype=np.int8)
        obs, rew, term, trunc, infos = env.step(a)
        batch.step(a)
        np.testing.assert_array_equal(obs, batch.spring_bits)
        np.testing.assert_array_equal(rew, batch.reward)  # exact: the same bits
        assert not term.any() and not trunc.any() and infos == {}
    np.testing.assert_array_equal(env.crawler(12).positions, batch.positions[12])


@pytest.mark.parametrize("view,centers", [("central", None), ("suckers", None), ("centers", 3), ("centers", 1)])
def test_every_view_matches_one_crawler_per_env_observed_in_python(view, centers):
    n, ns = 10, 12
    env = CrawlerVectorEnv(n, suckers=ns, view=view, centers=centers, max_steps=500)
    crawlers = [crawlerlab.Crawler(ns) for _ in range(n)]
    for c in crawlers:
        c.idle_steps(EQUILIBRATION)
    obs, _ = env.reset(seed=5)
    group = ns // (centers or 1)
    rng = np.random.default_rng(2)

    def expected_obs(c):
        bits = [int(b) for b in c.spring_bits]
        if view == "central":
            return bits
        if view == "suckers":
            return local_states_in_python(bits)
        return centre_states_in_python(bits, centers, group)

    for step in range(200):
        for e, c in enumerate(crawlers):
            assert list(obs[e]) == expected_obs(c), f"env {e}, step {step}"
        a = env.action_space.sample()
        a = rng.integers(0, 2 ** group if view == "centers" else 2, size=a.shape)
        obs, rew, _, _, _ = env.step(a)
        for e, c in enumerate(crawlers):
            c.step(centre_adhesion_in_python(a[e], group) if view == "centers" else a[e].astype(np.uint8))
            assert rew[e] == python_reward(c.velocity)
            assert rew[e] == c.reward


def test_suckers_view_with_pi_h_crawls_at_the_cli_velocity(cli):
    # pi_H by local state (docs/model.md): inner suckers by left * 2 + right, tail and head by their spring.
    ns = 12
    table = np.array([[1, 0]] + [[0, 0, 1, 0]] * (ns - 2) + [[0, 1]], dtype=object)
    env = CrawlerVectorEnv(3, suckers=ns, view="suckers", max_steps=20000)
    obs, _ = env.reset()
    rows = np.arange(ns)
    lookup = np.zeros((ns, 4), dtype=np.int8)
    for i, t in enumerate(table):
        lookup[i, :len(t)] = t
    infos = {}
    for _ in range(20000):
        obs, _, _, trunc, infos = env.step(lookup[rows, obs])
    assert trunc.all() and "speed" in infos and infos["_speed"].all()
    velocity = json.loads(cli("simulate", "--suckers", "12", "--policy", "reference-hive", "--json"))["velocity"]
    np.testing.assert_allclose(infos["speed"], velocity, rtol=1e-12, atol=0)


def test_truncation_then_next_step_autoreset():
    env = CrawlerVectorEnv(9, suckers=6, max_steps=4)
    first, _ = env.reset()
    first = np.array(first)
    ones = np.ones((9, 6), np.int8)
    truncs = []
    for _ in range(4):
        obs, rew, term, trunc, infos = env.step(ones)
        truncs.append(trunc.copy())
    assert [t.all() for t in truncs] == [False, False, False, True] and not any(t.any() for t in truncs[:3])
    assert set(infos) == {"speed", "_speed"} and infos["speed"].shape == (9,)
    # The step after a truncation resets every environment and ignores its actions.
    obs, rew, term, trunc, infos = env.step(np.zeros((9, 6), np.int8))
    np.testing.assert_array_equal(obs, first)
    assert not rew.any() and not term.any() and not trunc.any() and infos == {} and env.steps == 0
    fresh = CrawlerVectorEnv(9, suckers=6, max_steps=4)
    fresh.reset()
    np.testing.assert_array_equal(env.crawler(3).positions, fresh.crawler(3).positions)
    obs, *_ = env.step(ones)
    obs_fresh, *_ = fresh.step(ones)
    np.testing.assert_array_equal(obs, obs_fresh)


def test_speed_at_truncation_is_the_single_envs():
    from crawlerlab.envs import CrawlerEnv
    rng = np.random.default_rng(3)
    actions = rng.integers(0, 2, size=(50, 2, 8), dtype=np.int8)
    env = CrawlerVectorEnv(2, suckers=8, max_steps=50)
    env.reset()
    singles = [CrawlerEnv(8, max_steps=50) for _ in range(2)]
    for s in singles:
        s.reset()
    for a in actions:
        _, rew, _, trunc, infos = env.step(a)
        for e, s in enumerate(singles):
            _, r, _, t, info = s.step(a[e])
            assert r == rew[e] and t == trunc[e]
    assert list(infos["speed"]) == [info["speed"] for info in [s._core.info() for s in singles]]


def test_seeds_seed_the_spaces_not_the_crawler():
    a, b = CrawlerVectorEnv(4, suckers=6), CrawlerVectorEnv(4, suckers=6)
    obs_a, _ = a.reset(seed=7)
    obs_b, _ = b.reset(seed=7)
    assert a.np_random_seeds == (7, 8, 9, 10)
    np.testing.assert_array_equal(a.action_space.sample(), b.action_space.sample())
    obs_c, _ = b.reset(seed=[1, 2, 3, 4])
    assert b.np_random_seeds == (1, 2, 3, 4)
    np.testing.assert_array_equal(obs_a, obs_c)  # the model is deterministic
    with pytest.raises(ValueError, match="seed"):
        b.reset(seed=[1, 2])


def test_outputs_are_read_only_and_the_previous_step_stays_valid():
    env = CrawlerVectorEnv(8, suckers=6)
    with pytest.raises(ValueError, match="reset"):
        env.step(np.ones((8, 6), np.int8))
    obs0, _ = env.reset()
    kept = np.array(obs0)
    rng = np.random.default_rng(4)
    obs1, rew1, *_ = env.step(rng.integers(0, 2, size=(8, 6)))
    np.testing.assert_array_equal(obs0, kept)  # written again only two calls later
    assert obs1 is not obs0
    with pytest.raises(ValueError):
        obs1[0, 0] = 1
    with pytest.raises(ValueError):
        rew1[0] = 0.0


def test_actions_of_any_integer_dtype_and_lists():
    envs = [CrawlerVectorEnv(3, suckers=5) for _ in range(4)]
    a = np.array([[1, 0, 1, 0, 1], [0, 0, 1, 1, 0], [1, 1, 1, 1, 1]])
    outs = []
    for env, act in zip(envs, [a.astype(np.int64), a.astype(bool), a.astype(np.uint16), a.tolist()]):
        env.reset()
        outs.append(np.array(env.step(act)[1]))
    for o in outs[1:]:
        np.testing.assert_array_equal(o, outs[0])
    # Non-contiguous rows (a column slice) are read through their stride.
    env = CrawlerVectorEnv(3, suckers=5)
    env.reset()
    wide = np.zeros((3, 10), np.int8)
    wide[:, ::2] = a
    np.testing.assert_array_equal(env.step(wide[:, ::2].copy())[1], outs[0])


def test_bad_arguments_name_themselves():
    with pytest.raises(ValueError, match="view"):
        CrawlerVectorEnv(4, view="hive")
    with pytest.raises(ValueError, match="centers"):
        CrawlerVectorEnv(4, view="centers")
    with pytest.raises(ValueError, match="centers"):
        CrawlerVectorEnv(4, suckers=12, view="centers", centers=5)
    with pytest.raises(ValueError, match="centers"):
        CrawlerVectorEnv(4, view="central", centers=2)
    with pytest.raises(ValueError, match="num_envs"):
        CrawlerVectorEnv(0)
    with pytest.raises(ValueError, match="max_steps"):
        CrawlerVectorEnv(4, max_steps=0)
    with pytest.raises(ValueError, match="wavelength"):
        CrawlerVectorEnv(4, wavelength=-1)
    env = CrawlerVectorEnv(4, suckers=6, view="centers", centers=2)
    env.reset()
    with pytest.raises(ValueError, match="actions"):
        env.step(np.zeros((4, 6), np.int8))
    with pytest.raises(ValueError, match="actions: a centre's action must be in 0..7"):
        env.step(np.full((4, 2), 8))
    with pytest.raises(TypeError, match="actions"):
        env.step(np.zeros((4, 2), np.float64))
    with pytest.raises(ValueError, match="reset_mask"):
        env.reset(options={"reset_mask": np.array([True, False, True, True])})


def test_spaces_describe_the_arrays():
    for view, centers in [("central", None), ("suckers", None), ("centers", 2)]:
        env = CrawlerVectorEnv(5, suckers=8, view=view, centers=centers)
        obs, _ = env.reset(seed=0)
        assert env.num_envs == 5
        assert obs.shape == env.observation_space.shape == (5,) + env.single_observation_space.shape
        assert obs.dtype == env.single_observation_space.dtype
        assert env.observation_space.contains(np.array(obs))
        a = env.action_space.sample()
        assert a.shape == (5,) + env.single_action_space.shape
        obs, *_ = env.step(a)
        assert env.observation_space.contains(np.array(obs))
    assert list(CrawlerVectorEnv(2, suckers=8, view="centers", centers=2).single_action_space.nvec) == [16, 16]
    ring = CrawlerVectorEnv(2, suckers=8, view="suckers", periodic=True)
    assert list(ring.single_observation_space.nvec) == [4] * 8


def test_stepping_releases_the_gil():
    env = CrawlerVectorEnv(64, suckers=12, equilibration_steps=200000)
    done = threading.Event()

    def reset():
        env.reset()
        done.set()

    t = threading.Thread(target=reset)
    count = 0
    t.start()
    while not done.is_set():
        count += 1
    t.join()
    # With the GIL held for the whole reset this thread would not run at all meanwhile.
    assert count > 1000


@pytest.mark.skipif(not crawlerlab.has_render, reason="built without the renderer")
def test_render_gives_a_frame_per_env():
    env = CrawlerVectorEnv(3, suckers=6, render_mode="rgb_array", render_size=(160, 90))
    env.reset()
    env.step(np.ones((3, 6), np.int8))
    frames = env.render()
    assert len(frames) == 3 and all(f.shape == (90, 160, 3) and f.dtype == np.uint8 for f in frames)
    assert frames[0].std() > 0  # something is drawn
    assert CrawlerVectorEnv(1).render() is None
