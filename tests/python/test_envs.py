"""crawlerlab.envs: the conventions of Gymnasium and PettingZoo, and pi_H through them gives
the command line's velocity."""
import json

import numpy as np
import pytest

import crawlerlab
from crawlerlab.envs import CrawlerEnv, CrawlerParallelEnv

# The paper's pi_H by local state (docs/model.md, "Local states and actions"; the README's
# policy file): inner suckers by left * 2 + right spring bit (1 = elongated), the tail and the
# head by their one spring.
PI_H_INNER = [0, 0, 1, 0]
PI_H_TAIL = [1, 0]
PI_H_HEAD = [0, 1]


def cli_velocity(cli, *options):
    return json.loads(cli("simulate", "--suckers", "12", "--policy", "reference-hive", "--json", *options))["velocity"]


def test_crawler_env_plays_pi_h_at_the_cli_velocity(cli):
    env = CrawlerEnv(suckers=12, max_steps=20000)
    obs, info = env.reset(seed=1)
    assert obs.shape == (11,) and env.observation_space.contains(obs)
    assert info["steps"] == 0
    pol = crawlerlab.Policy("reference-hive", 12)
    truncated = False
    steps = 0
    while not truncated:
        action = pol.act(env.crawler)
        assert env.action_space.contains(action)
        obs, reward, terminated, truncated, info = env.step(action)
        assert not terminated and isinstance(reward, float)
        steps += 1
    assert steps == 20000
    assert info["speed"] == pytest.approx(cli_velocity(cli), rel=1e-12, abs=0)


def test_parallel_env_with_pi_h_tables_crawls_at_the_cli_velocity(cli):
    env = CrawlerParallelEnv(suckers=12, max_steps=20000)
    obs, infos = env.reset(seed=0)
    assert env.agents == env.possible_agents and len(env.agents) == 12
    assert env.observation_space("sucker_0").n == 2 and env.observation_space("sucker_5").n == 4
    info = None
    while env.agents:
        actions = {}
        for a, s in obs.items():
            i = int(a.split("_")[1])
            table = PI_H_TAIL if i == 0 else PI_H_HEAD if i == 11 else PI_H_INNER
            actions[a] = table[s]
        obs, rewards, terms, truncs, infos = env.step(actions)
        assert len(set(rewards.values())) == 1, "one global reward"
        info = next(iter(infos.values()))
    assert info["steps"] == 20000
    assert info["speed"] == pytest.approx(cli_velocity(cli), rel=1e-12, abs=0)


def test_parallel_env_with_control_centres():
    env = CrawlerParallelEnv(suckers=12, centers=3, max_steps=50)
    obs, _ = env.reset(seed=2)
    assert env.agents == ["center_0", "center_1", "center_2"]
    assert all(o.shape == (3,) for o in obs.values())
    assert env.action_space("center_1").shape == (4,)
    for _ in range(50):
        obs, rewards, terms, truncs, infos = env.step({a: env.action_space(a).sample() for a in env.agents})
    assert env.agents == [] and all(truncs.values())
    with pytest.raises(ValueError, match="centers"):
        CrawlerParallelEnv(suckers=12, centers=5)


def test_truncation_and_reset():
    env = CrawlerEnv(suckers=5, max_steps=3)
    env.reset()
    results = [env.step(np.ones(5, np.uint8)) for _ in range(3)]
    assert [r[3] for r in results] == [False, False, True]
    obs, info = env.reset()
    assert info["steps"] == 0
    with pytest.raises(ValueError, match="action"):
        env.step(np.ones(4))


def test_gymnasium_checker_when_installed():
    gym = pytest.importorskip("gymnasium")
    from gymnasium.utils.env_checker import check_env
    check_env(CrawlerEnv(suckers=6, max_steps=100), skip_render_check=True)
    assert gym is not None


def test_pettingzoo_checker_when_installed():
    pytest.importorskip("pettingzoo")
    from pettingzoo.test import parallel_api_test
    parallel_api_test(CrawlerParallelEnv(suckers=6, max_steps=100), num_cycles=50)
