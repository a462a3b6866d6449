"""crawlerlab's environments against the conventions of Gymnasium and PettingZoo, assertion by
assertion, with or without those packages installed.

Each test of CrawlerEnv, CrawlerParallelEnv and CrawlerVectorEnv mirrors one assertion (or a
small group) of Gymnasium's environment checker (gymnasium/utils/env_checker.py,
gymnasium/utils/passive_env_checker.py), of Gymnasium's vector environment conventions
(gymnasium/vector/vector_env.py and its tests in tests/vector/) or of PettingZoo's parallel API
test (pettingzoo/test/parallel_test.py parallel_api_test); its docstring names the file and
function. The real checkers run too where the packages are installed (skipped otherwise), as
do gymnasium.make and gymnasium.make_vec of the registered "crawlerlab/Crawler-v0".

The last part tests crawlerlab.spaces (the spaces and batch_space, or their stand-ins) and
crawlerlab._api (the base classes, or their stand-ins) on their own, against Gymnasium 1.x's
documented behaviour; where Gymnasium is installed the stand-ins are also compared with it.

Observations may be read-only buffers that a later step overwrites (double buffering), so
every observation kept across a step is copied first.
"""
import copy
import inspect
import re
import types
import warnings

import numpy as np
import pytest

import crawlerlab
from crawlerlab import _api, spaces
from crawlerlab.envs import CrawlerEnv, CrawlerParallelEnv

SUCKERS = 6
SPRINGS = SUCKERS - 1
MAX_STEPS = 100
NUM_ENVS = 3
PARALLEL_CONFIGS = {"suckers": dict(suckers=SUCKERS, max_steps=MAX_STEPS),
                    "centers=2": dict(suckers=SUCKERS, centers=2, max_steps=MAX_STEPS)}
VIEWS = {"central": dict(view="central"), "suckers": dict(view="suckers"), "centers": dict(view="centers", centers=2)}


# --- helpers -----------------------------------------------------------------------------------

def equivalent(a, b, exact=True):
    """Gymnasium's data_equivalence (gymnasium/utils/env_checker.py): same types, same keys,
    same shapes and dtypes, equal values (exactly, or within 1e-5 when exact=False)."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(equivalent(a[k], b[k], exact) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(equivalent(x, y, exact) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        if a.shape != b.shape or a.dtype != b.dtype:
            return False
        if a.dtype == object:
            return all(equivalent(x, y, exact) for x, y in zip(a, b))
        return bool(np.all(a == b)) if exact else bool(np.allclose(a, b, rtol=1e-5, atol=1e-5))
    return bool(a == b)


def kept(x):
    """x with every array copied, to keep across steps (observations may be reused buffers)."""
    if isinstance(x, np.ndarray):
        return x.copy()
    if isinstance(x, dict):
        return {k: kept(v) for k, v in x.items()}
    if isinstance(x, (tuple, list)):
        return type(x)(kept(v) for v in x)
    return x


def make_env(**params):
    """CrawlerEnv(suckers=6, max_steps=100) unless params say otherwise."""
    return CrawlerEnv(**{"suckers": SUCKERS, "max_steps": MAX_STEPS, **params})


def make_vector_env(num_envs=NUM_ENVS, max_steps=MAX_STEPS, **params):
    """CrawlerVectorEnv(num_envs, suckers=6, max_steps=..., **params)."""
    # Imported here, not at the top: the single-agent and parallel tests must not depend on it.
    from crawlerlab.envs import CrawlerVectorEnv
    return CrawlerVectorEnv(num_envs, suckers=SUCKERS, max_steps=max_steps, **params)


def expected_single_spaces(view, centers=None):
    """(single_observation_space, single_action_space) of CrawlerVectorEnv with this view."""
    if view == "central":
        return spaces.MultiBinary(SPRINGS), spaces.MultiBinary(SUCKERS)
    if view == "suckers":
        return spaces.MultiDiscrete([2] + [4] * (SUCKERS - 2) + [2]), spaces.MultiBinary(SUCKERS)
    n = SUCKERS // centers
    return spaces.MultiDiscrete([2 ** (n - 1)] * centers), spaces.MultiDiscrete([2 ** n] * centers)


def parallel_rollout(env, num_cycles=1000, seed=None):
    """Plays one episode as parallel_api_test does (pettingzoo/test/parallel_test.py): sampled
    actions for the live agents; returns the reset (obs, infos) and, per step, a record of the
    live agents before it, what step returned and the agents after it."""
    env.max_cycles = num_cycles  # parallel_api_test sets this attribute
    obs, infos = env.reset(seed=seed)
    first = (kept(obs), kept(infos), list(env.agents))
    records = []
    live = set(env.agents)
    terminated = {a: False for a in env.agents}
    truncated = {a: False for a in env.agents}
    for _ in range(num_cycles):
        actions = {a: env.action_space(a).sample() for a in env.agents
                   if (a in terminated and not terminated[a]) or (a in truncated and not truncated[a])}
        result = env.step(actions)
        obs, rew, terminated, truncated, info = result
        records.append(types.SimpleNamespace(live_before=set(live), result=kept(result), agents=list(env.agents),
                                             num_agents=env.num_agents))
        live -= {a for a in live if terminated[a] or truncated[a]}
        if not live:
            break
    return first, records


@pytest.fixture
def env():
    """CrawlerEnv(suckers=6, max_steps=100), closed after the test."""
    e = make_env()
    yield e
    e.close()


@pytest.fixture(params=list(PARALLEL_CONFIGS.values()), ids=list(PARALLEL_CONFIGS))
def par_env(request):
    """CrawlerParallelEnv(suckers=6, max_steps=100), by sucker and with centers=2."""
    e = CrawlerParallelEnv(**request.param)
    yield e
    e.close()


@pytest.fixture(params=list(VIEWS.values()), ids=list(VIEWS))
def view(request):
    """The keyword arguments of a CrawlerVectorEnv view: central, suckers, centers (centers=2)."""
    return request.param


@pytest.fixture
def venv(view):
    """CrawlerVectorEnv(3, suckers=6, max_steps=100, **view), closed after the test."""
    e = make_vector_env(**view)
    yield e
    e.close()


# --- CrawlerEnv: gymnasium/utils/env_checker.py check_env ---------------------------------------

def test_env_inherits_from_gymnasium_env(env):
    """Mirrors gymnasium/utils/env_checker.py check_env: the environment must inherit from gymnasium.Env."""
    assert isinstance(env, _api.Env)


def test_env_unwrapped_is_the_env(env):
    """Mirrors gymnasium/utils/env_checker.py check_env: env.unwrapped is env (else a wrapper is suspected)."""
    assert env.unwrapped is env


def test_env_action_space_is_a_valid_space(env):
    """Mirrors gymnasium/utils/passive_env_checker.py check_space (check_action_space): a Space;
    a MultiBinary's shape elements all > 0. The action is every sucker's adhesion."""
    space = env.action_space
    assert isinstance(space, spaces.Space)
    assert np.all(0 < np.asarray(space.shape))
    assert space == spaces.MultiBinary(SUCKERS)


def test_env_observation_space_is_a_valid_space(env):
    """Mirrors gymnasium/utils/passive_env_checker.py check_space (check_observation_space): a
    Space; a MultiBinary's shape elements all > 0. The observation is the spring bits."""
    space = env.observation_space
    assert isinstance(space, spaces.Space)
    assert np.all(0 < np.asarray(space.shape))
    assert space == spaces.MultiBinary(SPRINGS) and space.dtype == np.int8


def test_periodic_env_observes_every_spring():
    """The periodic crawler has as many springs as suckers: MultiBinary(suckers) observations."""
    e = make_env(periodic=True)
    assert e.observation_space == spaces.MultiBinary(SUCKERS)
    obs, _ = e.reset()
    assert obs in e.observation_space


def test_env_has_no_seed_method(env):
    """Mirrors gymnasium/utils/env_checker.py check_seed_deprecation: no env.seed(); seeding is reset(seed=...)."""
    assert not callable(getattr(env, "seed", None))


def test_env_reset_has_no_return_info(env):
    """Mirrors gymnasium/utils/env_checker.py check_reset_return_info_deprecation: no `return_info` argument."""
    assert "return_info" not in inspect.signature(env.reset).parameters


def test_env_reset_returns_obs_and_info(env):
    """Mirrors gymnasium/utils/env_checker.py check_reset_return_type: reset() returns a 2-tuple
    (obs, info), obs within the observation space, info a dict."""
    result = env.reset()
    assert isinstance(result, tuple) and len(result) == 2
    obs, info = result
    assert obs in env.observation_space
    assert isinstance(info, dict)


def test_env_reset_takes_seed_and_options_defaulting_to_none(env):
    """Mirrors gymnasium/utils/passive_env_checker.py env_reset_passive_checker and
    env_checker.py check_reset_seed_determinism: reset takes `seed` and `options`; seed's default is None."""
    params = inspect.signature(env.reset).parameters
    assert "seed" in params and "options" in params
    assert params["seed"].default is None


def test_env_seeded_reset_makes_np_random(env):
    """Mirrors gymnasium/utils/env_checker.py check_reset_seed_determinism: after reset(seed=123)
    env.unwrapped._np_random is not None (reset calls super().reset(seed=seed))."""
    env.reset(seed=123)
    assert env.unwrapped._np_random is not None


def test_env_reset_obs_are_in_the_space_for_every_seed(env):
    """Mirrors gymnasium/utils/env_checker.py check_reset_seed_determinism: the observations of
    reset(seed=123), reset(), reset(seed=456) are all within the observation space."""
    for seed in (123, None, 123, None, 456):
        obs, _ = env.reset(seed=seed)
        assert obs in env.observation_space, f"reset(seed={seed})"


def test_env_reset_same_seed_same_obs(env):
    """Mirrors gymnasium/utils/env_checker.py check_reset_seed_determinism: obs of reset(seed=123)
    are equal, and so are those of the reset() after each (data_equivalence, exactly)."""
    obs_1 = kept(env.reset(seed=123)[0])
    obs_2 = kept(env.reset()[0])
    obs_3 = kept(env.reset(seed=123)[0])
    obs_4 = kept(env.reset()[0])
    assert equivalent(obs_1, obs_3)
    assert equivalent(obs_2, obs_4)


def test_env_reset_same_seed_same_rng_state(env):
    """Mirrors gymnasium/utils/env_checker.py check_reset_seed_determinism: the np_random of two
    reset(seed=123) are in the same state."""
    env.reset(seed=123)
    rng_1 = copy.deepcopy(env.unwrapped._np_random)
    env.reset()
    env.reset(seed=123)
    assert rng_1.bit_generator.state == env.unwrapped._np_random.bit_generator.state


def test_env_reset_other_seed_other_rng_state(env):
    """Mirrors gymnasium/utils/env_checker.py check_reset_seed_determinism: reset(seed=456) leaves
    np_random in another state than reset(seed=123)."""
    env.reset(seed=123)
    rng_123 = copy.deepcopy(env.unwrapped._np_random)
    env.reset(seed=456)
    assert env.unwrapped._np_random.bit_generator.state != rng_123.bit_generator.state


def test_env_reset_takes_options(env):
    """Mirrors gymnasium/utils/env_checker.py check_reset_options: reset(options={}) raises no TypeError."""
    obs, info = env.reset(options={})
    assert obs in env.observation_space


def test_env_reset_obs_passes_check_obs(env):
    """Mirrors gymnasium/utils/passive_env_checker.py env_reset_passive_checker and check_obs: a
    MultiBinary observation is a numpy array within the space (and of the space's dtype, int8)."""
    obs, info = env.reset()
    assert isinstance(obs, np.ndarray)
    assert obs in env.observation_space
    assert obs.dtype == env.observation_space.dtype
    assert isinstance(info, dict)


def test_env_step_returns_a_five_tuple(env):
    """Mirrors gymnasium/utils/passive_env_checker.py env_step_passive_checker: step returns a
    tuple of 5 (obs, reward, terminated, truncated, info), not the old 4."""
    env.reset()
    result = env.step(env.action_space.sample())
    assert isinstance(result, tuple) and len(result) == 5


def test_env_step_flags_are_bools(env):
    """Mirrors gymnasium/utils/passive_env_checker.py env_step_passive_checker: terminated and
    truncated are bool or np.bool_."""
    env.reset()
    _, _, terminated, truncated, _ = env.step(env.action_space.sample())
    assert isinstance(terminated, (bool, np.bool_))
    assert isinstance(truncated, (bool, np.bool_))


def test_env_step_obs_passes_check_obs(env):
    """Mirrors gymnasium/utils/passive_env_checker.py env_step_passive_checker and check_obs: the
    step's observation is a numpy array within the observation space, of its dtype."""
    env.reset()
    for _ in range(5):
        obs, *_ = env.step(env.action_space.sample())
        assert isinstance(obs, np.ndarray)
        assert obs in env.observation_space
        assert obs.dtype == env.observation_space.dtype


def test_env_step_reward_is_a_finite_number(env):
    """Mirrors gymnasium/utils/passive_env_checker.py env_step_passive_checker: the reward is an
    int/float (NumPy or not), neither NaN nor inf; crawlerlab's is a Python float."""
    env.reset()
    for _ in range(5):
        _, reward, *_ = env.step(env.action_space.sample())
        assert np.issubdtype(type(reward), np.integer) or np.issubdtype(type(reward), np.floating)
        assert not np.isnan(reward) and not np.isinf(reward)
        assert isinstance(reward, float)


def test_env_step_info_is_a_dict(env):
    """Mirrors gymnasium/utils/passive_env_checker.py env_step_passive_checker: info is a dict."""
    env.reset()
    *_, info = env.step(env.action_space.sample())
    assert isinstance(info, dict)


def test_env_step_keeps_np_random_deterministic(env):
    """Mirrors gymnasium/utils/env_checker.py check_step_determinism: after reset(seed=123) and
    the same action, np_random is in the same state."""
    env.action_space.seed(123)
    action = env.action_space.sample()
    env.reset(seed=123)
    env.step(action)
    rng = copy.deepcopy(env.unwrapped._np_random)
    env.reset(seed=123)
    env.step(action)
    assert env.unwrapped._np_random.bit_generator.state == rng.bit_generator.state


def test_env_step_is_deterministic(env):
    """Mirrors gymnasium/utils/env_checker.py check_step_determinism: the same seed and action
    give equal obs, reward, terminated and info; neither step truncates."""
    env.action_space.seed(123)
    action = env.action_space.sample()
    env.reset(seed=123)
    obs_0, rew_0, term_0, trunc_0, info_0 = kept(env.step(action))
    env.reset(seed=123)
    obs_1, rew_1, term_1, trunc_1, info_1 = kept(env.step(action))
    assert equivalent(obs_0, obs_1)
    assert equivalent(rew_0, rew_1)
    assert equivalent(term_0, term_1)
    assert trunc_0 is False and trunc_1 is False
    assert equivalent(info_0, info_1)


def test_env_close_twice(env):
    """Mirrors gymnasium/utils/env_checker.py check_env (close check): closing a closed environment is allowed."""
    env.close()
    env.close()


def test_env_metadata_declares_render_modes_and_fps(env):
    """Mirrors gymnasium/utils/passive_env_checker.py env_render_passive_checker and
    gymnasium/envs/registration.py _check_metadata: metadata is a dict whose render_modes is a
    list of strings, with a positive numeric render_fps when there are render modes."""
    assert isinstance(env.metadata, dict)
    modes = env.metadata["render_modes"]
    assert isinstance(modes, (list, tuple)) and all(isinstance(m, str) for m in modes)
    fps = env.metadata["render_fps"]
    assert (np.issubdtype(type(fps), np.integer) or np.issubdtype(type(fps), np.floating)) and fps > 0
    assert env.metadata == {"render_modes": ["rgb_array"], "render_fps": 30}


def test_env_render_without_render_mode_is_none(env):
    """Mirrors gymnasium/core.py Env.render: with render_mode None (the default) no frame is computed."""
    assert env.render_mode is None
    env.reset()
    assert env.render() is None


@pytest.mark.skipif(not crawlerlab.has_render, reason="built without the renderer")
def test_env_rgb_array_render_is_an_rgb_frame():
    """Mirrors gymnasium/utils/passive_env_checker.py _check_render_return: an rgb_array frame is a
    uint8 numpy array of 3 axes, the last of size 3."""
    e = make_env(render_mode="rgb_array", render_size=(64, 32))
    e.reset()
    frame = e.render()
    assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8
    assert frame.ndim == 3 and frame.shape == (32, 64, 3)


def test_env_spec_is_none_unless_made(env):
    """Mirrors gymnasium/core.py Env.spec: None until gymnasium.make sets it."""
    assert env.spec is None


def test_env_np_random_is_a_lazily_made_generator(env):
    """Mirrors gymnasium/core.py Env.np_random and np_random_seed: a Generator exists before any
    seeding; reset(seed=123) makes np_random_seed 123."""
    assert isinstance(env.np_random, np.random.Generator)
    env.reset(seed=123)
    assert env.np_random_seed == 123


def test_env_str_names_the_class(env):
    """Mirrors gymnasium/core.py Env.__str__: "<CrawlerEnv instance>" without a spec."""
    assert str(env) == "<CrawlerEnv instance>"


def test_env_supports_the_with_statement():
    """Mirrors gymnasium/core.py Env.__enter__/__exit__: `with make_env() as e` gives the environment."""
    with make_env() as e:
        assert isinstance(e, CrawlerEnv)
        e.reset()


def test_env_crawler_is_deterministic_for_any_seed(env):
    """The crawler has no randomness: reset(seed=1) and reset(seed=2) give the same episode."""
    actions = [np.array([1, 0, 1, 0, 1, 0], np.int8), np.ones(SUCKERS, np.int8), np.zeros(SUCKERS, np.int8)] * 5
    runs = []
    for seed in (1, 2):
        obs, _ = env.reset(seed=seed)
        run = [kept(obs)]
        for a in actions:
            run.append(kept(env.step(a)))
        runs.append(run)
    assert equivalent(runs[0], runs[1])


def test_env_truncates_after_max_steps_and_never_terminates(env):
    """The episode is truncated at step max_steps, never before, and never terminated."""
    env.reset()
    flags = [env.step(env.action_space.sample())[2:4] for _ in range(MAX_STEPS)]
    assert [t for _, t in flags] == [False] * (MAX_STEPS - 1) + [True]
    assert not any(term for term, _ in flags)


# --- CrawlerParallelEnv: pettingzoo/test/parallel_test.py parallel_api_test ---------------------

def test_parallel_env_inherits_from_pettingzoo_parallel_env(par_env):
    """Mirrors pettingzoo/test/api_test.py api_test's class check, for the parallel API: the
    environment is a pettingzoo.ParallelEnv."""
    assert isinstance(par_env, _api.ParallelEnv)


def test_parallel_env_has_possible_agents(par_env):
    """Mirrors pettingzoo/test/parallel_test.py parallel_api_test: possible_agents is defined
    (missing_attr_warning otherwise)."""
    assert hasattr(par_env, "possible_agents") and len(par_env.possible_agents) > 0


def test_parallel_env_unwrapped_is_not_a_wrapper(par_env):
    """Mirrors pettingzoo/test/parallel_test.py parallel_api_test: env.unwrapped is none of the
    AEC/parallel conversion wrappers nor a BaseWrapper (here: the environment itself)."""
    assert par_env.unwrapped is par_env
    if _api.HAS_PETTINGZOO:
        from pettingzoo.utils.conversions import aec_to_parallel_wrapper, parallel_to_aec_wrapper
        from pettingzoo.utils.wrappers import BaseWrapper
        assert not isinstance(par_env.unwrapped, (aec_to_parallel_wrapper, parallel_to_aec_wrapper, BaseWrapper))


def test_parallel_env_reset_takes_seed_and_options(par_env):
    """Mirrors pettingzoo/test/parallel_test.py parallel_api_test: reset(seed=0, options={"options": 1})."""
    par_env.reset(seed=0, options={"options": 1})


def test_parallel_env_reset_returns_dicts_covering_the_agents(par_env):
    """Mirrors pettingzoo/test/parallel_test.py parallel_api_test: each of two resets returns
    dicts (obs, infos) whose keys include every agent."""
    for _ in range(2):
        obs, infos = par_env.reset()
        assert isinstance(obs, dict) and isinstance(infos, dict)
        assert set(par_env.agents).issubset(obs.keys())
        assert set(par_env.agents).issubset(infos.keys())


def test_parallel_env_step_returns_five_dicts(par_env):
    """Mirrors pettingzoo/test/parallel_test.py parallel_api_test: step returns dicts of
    observations, rewards, terminations, truncations and infos."""
    _, records = parallel_rollout(par_env)
    for r in records:
        assert len(r.result) == 5 and all(isinstance(d, dict) for d in r.result)


def test_parallel_env_step_keys_are_the_live_agents(par_env):
    """Mirrors pettingzoo/test/parallel_test.py parallel_api_test: every returned dict's keys are
    the agents live before the step (no "Live agent was not given ..." or "Agent was given ...
    but was dead last turn" warning)."""
    _, records = parallel_rollout(par_env)
    for i, r in enumerate(records):
        for name, d in zip("observation reward terminated truncated info".split(), r.result):
            assert set(d.keys()) == r.live_before, f"step {i + 1}: {name}"


def test_parallel_env_agents_are_possible_agents(par_env):
    """Mirrors pettingzoo/test/parallel_test.py parallel_api_test: after every step, agents is a
    subset of possible_agents."""
    first, records = parallel_rollout(par_env)
    assert set(first[2]).issubset(par_env.possible_agents)
    for r in records:
        assert set(r.agents).issubset(par_env.possible_agents)


def test_parallel_env_finished_agents_are_not_revived(par_env):
    """Mirrors pettingzoo/test/parallel_test.py parallel_api_test: an agent that terminated or
    truncated never reappears in agents ("agent cannot be revived once dead")."""
    _, records = parallel_rollout(par_env)
    finished = set()
    for r in records:
        assert not finished & set(r.agents)
        _, _, terms, truncs, _ = r.result
        finished |= {a for a in r.live_before if terms[a] or truncs[a]}


def test_parallel_env_all_possible_agents_finish(par_env):
    """Mirrors pettingzoo/test/parallel_test.py parallel_api_test: when no agents are left, every
    possible agent has terminated or truncated ("No agents present but not all possible_agents
    are terminated or truncated")."""
    _, records = parallel_rollout(par_env)
    assert records[-1].agents == []
    finished = set()
    for r in records:
        _, _, terms, truncs, _ = r.result
        finished |= {a for a in r.live_before if terms[a] or truncs[a]}
    assert finished == set(par_env.possible_agents)


def test_parallel_env_spaces_are_the_same_objects(par_env):
    """Mirrors pettingzoo/test/parallel_test.py parallel_api_test: observation_space(agent) and
    action_space(agent) return the exact same object every call (so that seeding them works)."""
    par_env.reset()
    for a in par_env.agents:
        assert par_env.observation_space(a) is par_env.observation_space(a)
        assert par_env.action_space(a) is par_env.action_space(a)


def test_parallel_env_agents_are_the_live_agents_after_each_step(par_env):
    """Mirrors pettingzoo/test/parallel_test.py parallel_api_test: after each step agents equals
    the live agents less those that just terminated or truncated."""
    _, records = parallel_rollout(par_env)
    for r in records:
        _, _, terms, truncs, _ = r.result
        assert set(r.agents) == {a for a in r.live_before if not (terms[a] or truncs[a])}


def test_parallel_env_num_agents(par_env):
    """Mirrors pettingzoo/test/api_test.py api_test and play_test: num_agents is a positive int
    after reset and equals len(agents) after every step; max_num_agents is len(possible_agents)."""
    par_env.reset()
    assert isinstance(par_env.num_agents, int) and par_env.num_agents > 0
    assert par_env.max_num_agents == len(par_env.possible_agents)
    _, records = parallel_rollout(par_env)
    for r in records:
        assert r.num_agents == len(r.agents)


def test_parallel_env_observations_are_in_the_agents_spaces(par_env):
    """Mirrors pettingzoo/test/api_test.py play_test: every agent's observation is within its observation space."""
    (obs, _, agents), records = parallel_rollout(par_env)
    for a in agents:
        assert par_env.observation_space(a).contains(obs[a]), a
    for r in records:
        for a, o in r.result[0].items():
            assert par_env.observation_space(a).contains(o), a


def test_parallel_env_agents_and_spaces_are_well_formed(par_env):
    """Mirrors pettingzoo/test/api_test.py test_observation_action_spaces: agents are named
    <descriptor>_<number>; their spaces are gymnasium Spaces."""
    par_env.reset()
    for a in par_env.agents:
        assert isinstance(a, str) and re.match("[a-z]+_[0-9]+", a)
        assert isinstance(par_env.observation_space(a), spaces.Space)
        assert isinstance(par_env.action_space(a), spaces.Space)


def test_parallel_env_rewards_and_flags(par_env):
    """Mirrors pettingzoo/test/api_test.py test_rewards_dones and test_reward: rewards convert to a
    finite float; terminations and truncations are bools; infos are dicts."""
    _, records = parallel_rollout(par_env)
    for r in records:
        _, rew, terms, truncs, infos = r.result
        for a in r.live_before:
            assert np.isfinite(float(rew[a]))
            assert isinstance(terms[a], (bool, np.bool_)) and isinstance(truncs[a], (bool, np.bool_))
            assert isinstance(infos[a], dict)


def test_parallel_env_agent_spaces():
    """Agents sucker_0..sucker_5: Discrete(2) observations at the ends, Discrete(4) inside,
    Discrete(2) actions; with centers=2, center_0 and center_1: MultiBinary(2) observations
    (their inner springs), MultiBinary(3) actions."""
    e = CrawlerParallelEnv(**PARALLEL_CONFIGS["suckers"])
    assert e.possible_agents == [f"sucker_{i}" for i in range(SUCKERS)]
    assert [e.observation_space(a) for a in e.possible_agents] == [spaces.Discrete(2)] + [spaces.Discrete(4)] * 4 + [
        spaces.Discrete(2)]
    assert all(e.action_space(a) == spaces.Discrete(2) for a in e.possible_agents)
    e = CrawlerParallelEnv(**PARALLEL_CONFIGS["centers=2"])
    assert e.possible_agents == ["center_0", "center_1"]
    assert all(e.observation_space(a) == spaces.MultiBinary(2) for a in e.possible_agents)
    assert all(e.action_space(a) == spaces.MultiBinary(3) for a in e.possible_agents)


def test_parallel_env_space_dicts_match_the_methods(par_env):
    """Mirrors pettingzoo/utils/env.py ParallelEnv: observation_spaces / action_spaces hold, by
    possible agent, the objects observation_space(agent) / action_space(agent) return."""
    assert set(par_env.observation_spaces) == set(par_env.possible_agents)
    assert set(par_env.action_spaces) == set(par_env.possible_agents)
    for a in par_env.possible_agents:
        assert par_env.observation_spaces[a] is par_env.observation_space(a)
        assert par_env.action_spaces[a] is par_env.action_space(a)


def test_parallel_env_state_is_the_spring_bits(par_env):
    """Mirrors pettingzoo/utils/env.py ParallelEnv.state (overridden): the global state, the
    int8 spring bits, within state_space = MultiBinary(springs)."""
    assert par_env.state_space == spaces.MultiBinary(SPRINGS)
    par_env.reset()
    for _ in range(3):
        state = par_env.state()
        assert isinstance(state, np.ndarray) and state.dtype == np.int8
        assert state in par_env.state_space
        par_env.step({a: par_env.action_space(a).sample() for a in par_env.agents})


def test_parallel_env_truncates_every_agent_at_max_steps(par_env):
    """The episode ends at step max_steps with every agent truncated, none terminated, and agents == []."""
    _, records = parallel_rollout(par_env)
    assert len(records) == MAX_STEPS
    _, _, terms, truncs, _ = records[-1].result
    assert all(truncs.values()) and not any(terms.values())
    assert records[-1].agents == [] and par_env.agents == []
    assert not any(any(r.result[3].values()) for r in records[:-1])


def test_parallel_env_has_np_random(par_env):
    """Like Gymnasium's environments, the parallel environment has np_random, a Generator."""
    assert isinstance(par_env.np_random, np.random.Generator)


def test_parallel_env_has_spec(par_env):
    """Like Gymnasium's environments, the parallel environment has spec, None when not made from a registry."""
    assert par_env.spec is None


def test_parallel_env_metadata_names_the_environment(par_env):
    """Mirrors pettingzoo/utils/env.py ParallelEnv.__str__ and state(): metadata is a dict with
    the environment's name (and its render modes)."""
    assert isinstance(par_env.metadata, dict) and isinstance(par_env.metadata["name"], str)
    assert isinstance(par_env.metadata["render_modes"], (list, tuple))


# --- CrawlerVectorEnv: gymnasium/vector/vector_env.py and tests/vector ---------------------------

def test_vector_env_inherits_from_gymnasium_vector_env(venv):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv: the environment is a gymnasium.vector.VectorEnv."""
    assert isinstance(venv, _api.VectorEnv)


def test_vector_env_num_envs(venv):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv.num_envs: the number of sub-environments."""
    assert venv.num_envs == NUM_ENVS


def test_vector_env_single_spaces(venv, view):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv.single_observation_space and
    single_action_space: one sub-environment's spaces (central: the spring bits and adhesions;
    suckers: the local states; centers: each centre's bits and adhesions as integers)."""
    obs_space, act_space = expected_single_spaces(**view)
    assert venv.single_observation_space == obs_space
    assert venv.single_action_space == act_space


def test_vector_env_batched_spaces(venv):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv.observation_space and action_space: the
    single spaces batched by batch_space(space, num_envs)."""
    assert venv.observation_space == spaces.batch_space(venv.single_observation_space, NUM_ENVS)
    assert venv.action_space == spaces.batch_space(venv.single_action_space, NUM_ENVS)


def test_vector_env_autoreset_mode_is_next_step(venv):
    """Mirrors gymnasium/envs/registration.py make_vec (warns when metadata has no AutoresetMode)
    and tests/vector/test_autoreset_mode.py: metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP."""
    mode = venv.metadata["autoreset_mode"]
    assert mode == _api.AUTORESET_NEXT_STEP
    assert getattr(mode, "value", mode) == "NextStep"


def test_vector_env_default_attributes(venv):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv: render_mode None, spec None, closed
    False, unwrapped the environment itself, np_random a Generator."""
    assert venv.render_mode is None
    assert venv.spec is None
    assert venv.closed is False
    assert venv.unwrapped is venv
    assert isinstance(venv.np_random, np.random.Generator)


def test_vector_env_close_calls_close_extras_once(venv):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv.close: close() calls close_extras() once,
    sets closed, and a second close() does nothing."""
    calls = []
    original = venv.close_extras
    venv.close_extras = lambda **kwargs: (calls.append(kwargs), original(**kwargs))
    venv.close()
    venv.close()
    assert venv.closed is True and len(calls) == 1


def test_vector_env_repr(venv):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv.__repr__: "CrawlerVectorEnv(num_envs=3)" without a spec."""
    assert repr(venv) == f"{type(venv).__name__}(num_envs={NUM_ENVS})"


def test_vector_env_reset_returns_batched_obs_and_info(venv):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv.reset and tests/vector/test_vector_env.py
    test_vector_obs_action_spaces: (observations within observation_space, an info dict)."""
    obs, info = venv.reset()
    assert isinstance(obs, np.ndarray) and obs.shape == (NUM_ENVS,) + venv.single_observation_space.shape
    assert obs in venv.observation_space
    assert isinstance(info, dict)


def test_vector_env_reset_takes_int_and_list_seeds(venv):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv.reset and tests/vector/test_vector_env.py
    test_partial_reset: seed may be an int or a list of one int per sub-environment; equal
    seeds give equal observations."""
    obs_1 = kept(venv.reset(seed=123)[0])
    obs_2 = kept(venv.reset(seed=[0, 1, 2])[0])
    obs_3 = kept(venv.reset(seed=123)[0])
    assert equivalent(obs_1, obs_3)
    assert obs_2 in venv.observation_space


def test_vector_env_reset_takes_options(venv):
    """Mirrors gymnasium/utils/env_checker.py check_reset_options, for the vector environment: reset(options={})."""
    obs, _ = venv.reset(options={})
    assert obs in venv.observation_space


def test_vector_env_step_returns_batched_arrays(venv):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv.step: observations within
    observation_space; rewards float64, terminations and truncations bool, each of shape
    (num_envs,); infos a dict."""
    venv.reset(seed=0)
    obs, rewards, terminations, truncations, infos = venv.step(venv.action_space.sample())
    assert obs in venv.observation_space
    assert isinstance(rewards, np.ndarray) and rewards.dtype == np.float64 and rewards.shape == (NUM_ENVS,)
    for flags in (terminations, truncations):
        assert isinstance(flags, np.ndarray) and flags.dtype == np.bool_ and flags.shape == (NUM_ENVS,)
    assert isinstance(infos, dict)


def test_vector_env_sampled_actions_are_accepted(venv):
    """Mirrors tests/vector/test_vector_env.py test_vector_env_equal and
    test_vector_obs_action_spaces: action_space.sample() is within action_space and steps,
    the observations staying within observation_space."""
    venv.action_space.seed(1)
    venv.reset(seed=0)
    for _ in range(10):
        actions = venv.action_space.sample()
        assert actions in venv.action_space
        obs, *_ = venv.step(actions)
        assert obs in venv.observation_space


def test_vector_env_never_terminates(venv):
    """The crawler has no end state: terminations are always False."""
    venv.reset()
    for _ in range(10):
        _, _, terminations, _, _ = venv.step(venv.action_space.sample())
        assert not terminations.any()


def test_vector_env_autoresets_on_the_next_step(view):
    """Mirrors tests/vector/test_autoreset_mode.py test_autoreset_next_step: the step after a
    truncation resets that sub-environment, returning its reset observation with reward 0 and
    terminated and truncated False; the next episode then runs max_steps steps again."""
    max_steps = 3
    e = make_vector_env(max_steps=max_steps, **view)
    reset_obs = kept(e.reset(seed=0)[0])
    e.action_space.seed(0)
    truncs = []
    for step in range(1, 2 * max_steps + 2):
        obs, rewards, terminations, truncations, _ = kept(e.step(e.action_space.sample()))
        truncs.append(truncations.copy())
        assert not terminations.any()
        if step == max_steps + 1:  # the autoreset step
            assert equivalent(obs, reset_obs), "the reset observation (the crawler is deterministic)"
            assert np.all(rewards == 0.0) and not truncations.any()
    expected = [np.full(NUM_ENVS, s in (max_steps, 2 * max_steps + 1)) for s in range(1, 2 * max_steps + 2)]
    assert equivalent(truncs, expected)
    e.close()


def _single_env_episodes(view, max_steps):
    """num_envs single-agent environments seeing what one sub-environment of the view sees:
    CrawlerEnv for central, CrawlerParallelEnv's suckers (as one array) for suckers."""
    if view == "central":
        envs = [make_env(max_steps=max_steps) for _ in range(NUM_ENVS)]
        return envs, lambda e, a: kept(e.step(a)), lambda e: kept(e.reset()[0])
    envs = [CrawlerParallelEnv(suckers=SUCKERS, max_steps=max_steps) for _ in range(NUM_ENVS)]

    def as_array(obs):
        return np.array([obs[f"sucker_{i}"] for i in range(SUCKERS)], dtype=np.int64)

    def step(e, a):
        obs, rew, term, trunc, _ = e.step({f"sucker_{i}": int(a[i]) for i in range(SUCKERS)})
        return as_array(obs), rew["sucker_0"], term["sucker_0"], trunc["sucker_0"], {}

    return envs, step, lambda e: as_array(e.reset()[0])


@pytest.mark.parametrize("view_name", ["central", "suckers"])
def test_vector_env_equals_its_single_environments(view_name):
    """Mirrors tests/vector/test_vector_env.py test_vector_env_equal (a vector environment steps
    as its sub-environments do): observations, rewards and truncations equal those of
    num_envs single environments given the same actions, across a next-step autoreset."""
    max_steps = 7
    venv = make_vector_env(max_steps=max_steps, **VIEWS[view_name])
    envs, step, reset = _single_env_episodes(view_name, max_steps)
    obs = kept(venv.reset(seed=0)[0])
    assert equivalent(obs, np.stack([reset(e) for e in envs]).astype(obs.dtype))
    venv.action_space.seed(2)
    done = [False] * NUM_ENVS
    for _ in range(2 * max_steps + 3):
        actions = venv.action_space.sample()
        obs, rewards, _, truncations, _ = kept(venv.step(actions))
        for i, e in enumerate(envs):
            if done[i]:  # next-step autoreset, done by hand for the single environment
                o, r, t = reset(e), 0.0, False
            else:
                o, r, _, t, _ = step(e, actions[i])
            done[i] = t
            assert equivalent(obs[i], np.asarray(o).astype(obs.dtype)), f"env {i}"
            assert rewards[i] == pytest.approx(r, rel=1e-12, abs=1e-15), f"env {i}"
            assert bool(truncations[i]) == t, f"env {i}"
    venv.close()


def test_vector_env_rejects_a_wrong_number_of_actions(venv):
    """Mirrors tests/vector/test_vector_env.py test_action_count_compatibility: one action too
    few or too many raises ValueError."""
    venv.reset()
    actions = venv.action_space.sample()
    with pytest.raises(ValueError):
        venv.step(actions[: NUM_ENVS - 1])
    with pytest.raises(ValueError):
        venv.step(np.concatenate([actions, actions[:1]]))


# --- the real checkers, where the packages are installed ---------------------------------------

def _gymnasium_warnings(record):
    """The messages of the recorded warnings that Gymnasium raised (its checker reports through
    gymnasium.logger, that is warnings.warn from Gymnasium's modules); others are not ours to judge."""
    return [str(w.message) for w in record if "gymnasium" in w.filename]


def test_gymnasium_check_env_passes_without_warnings():
    """gymnasium/utils/env_checker.py check_env itself, warnings included, on CrawlerEnv(suckers=6, max_steps=100)."""
    pytest.importorskip("gymnasium")
    from gymnasium.utils.env_checker import check_env
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        check_env(make_env(), skip_render_check=True)
    assert _gymnasium_warnings(record) == []


def test_gymnasium_make_registered_env():
    """gymnasium.make("crawlerlab/Crawler-v0") after register_envs(): a CrawlerEnv with its spec,
    passing check_env, truncating itself at max_steps through the wrappers (no TimeLimit)."""
    gymnasium = pytest.importorskip("gymnasium")
    from gymnasium.utils.env_checker import check_env
    assert _api.register_envs()
    e = gymnasium.make(_api.ENV_ID, suckers=SUCKERS, max_steps=MAX_STEPS)
    assert isinstance(e.unwrapped, CrawlerEnv)
    assert e.spec.id == _api.ENV_ID and e.spec.max_episode_steps is None
    check_env(e.unwrapped, skip_render_check=True)
    e.reset(seed=0)
    truncated = [e.step(e.action_space.sample())[3] for _ in range(MAX_STEPS)]
    assert truncated == [False] * (MAX_STEPS - 1) + [True]
    e.close()


def test_gymnasium_make_vec_with_the_vector_entry_point():
    """gymnasium.make_vec(..., vectorization_mode="vector_entry_point") makes a CrawlerVectorEnv,
    without make_vec's autoreset-metadata warnings."""
    gymnasium = pytest.importorskip("gymnasium")
    from crawlerlab.envs import CrawlerVectorEnv
    assert _api.register_envs()
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        e = gymnasium.make_vec(_api.ENV_ID, num_envs=NUM_ENVS, vectorization_mode="vector_entry_point",
                               suckers=SUCKERS, max_steps=10)
    assert not [m for m in _gymnasium_warnings(record) if "autoreset" in m.lower()]
    assert isinstance(e, CrawlerVectorEnv) and e.num_envs == NUM_ENVS
    assert e.spec.id == _api.ENV_ID
    obs, _ = e.reset(seed=0)
    assert obs in e.observation_space
    e.step(e.action_space.sample())
    e.close()


def test_gymnasium_sync_vector_env_matches_the_central_view():
    """gymnasium.make_vec(..., vectorization_mode="sync") of CrawlerEnv has the central view's
    spaces and steps to the same observations as CrawlerVectorEnv(view="central")."""
    gymnasium = pytest.importorskip("gymnasium")
    assert _api.register_envs()
    sync = gymnasium.make_vec(_api.ENV_ID, num_envs=NUM_ENVS, vectorization_mode="sync", suckers=SUCKERS, max_steps=10)
    ours = make_vector_env(max_steps=10, view="central")
    assert sync.single_observation_space == ours.single_observation_space
    assert sync.observation_space == ours.observation_space and sync.action_space == ours.action_space
    assert equivalent(kept(sync.reset(seed=0)[0]), kept(ours.reset(seed=0)[0]))
    sync.action_space.seed(3)
    for _ in range(25):
        actions = sync.action_space.sample()
        a, b = kept(sync.step(actions)), kept(ours.step(actions))
        assert equivalent(a[0], b[0]) and equivalent(a[3], b[3])
    sync.close()
    ours.close()


def test_register_envs_is_idempotent():
    """register_envs() registers once: a second call warns of no override; without Gymnasium it does nothing."""
    if not _api.HAS_GYMNASIUM:
        assert _api.register_envs() is False
        return
    import gymnasium
    assert _api.register_envs() is True
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        assert _api.register_envs() is True
    assert not [m for m in _gymnasium_warnings(record) if "Overriding" in m]
    spec = gymnasium.spec(_api.ENV_ID)
    assert spec.entry_point == "crawlerlab.envs:CrawlerEnv"
    assert spec.vector_entry_point == "crawlerlab.envs:CrawlerVectorEnv"


@pytest.mark.parametrize("config", list(PARALLEL_CONFIGS.values()), ids=list(PARALLEL_CONFIGS))
def test_pettingzoo_parallel_api_test(config):
    """pettingzoo/test/parallel_test.py parallel_api_test itself, through a whole episode."""
    pytest.importorskip("pettingzoo")
    from pettingzoo.test import parallel_api_test
    parallel_api_test(CrawlerParallelEnv(**config), num_cycles=1000)


def test_the_real_types_are_used_when_installed():
    """With Gymnasium / PettingZoo installed, crawlerlab's spaces and base classes are theirs."""
    if _api.HAS_GYMNASIUM:
        import gymnasium
        assert spaces.MultiBinary is gymnasium.spaces.MultiBinary and spaces.Discrete is gymnasium.spaces.Discrete
        assert spaces.batch_space is gymnasium.vector.utils.batch_space
        assert _api.Env is gymnasium.Env and _api.VectorEnv is gymnasium.vector.VectorEnv
    else:
        assert spaces.MultiBinary is spaces.STANDINS.MultiBinary and _api.Env is _api._Env
    if _api.HAS_PETTINGZOO:
        import pettingzoo
        assert _api.ParallelEnv is pettingzoo.ParallelEnv
    else:
        assert _api.ParallelEnv is _api._ParallelEnv


def test_standins_sample_and_batch_like_gymnasium():
    """The stand-ins draw the same samples as Gymnasium's spaces for the same seed, and batch to equal spaces."""
    gymnasium = pytest.importorskip("gymnasium")
    from gymnasium.vector.utils import batch_space
    S, G = spaces.STANDINS, gymnasium.spaces
    pairs = [(S.Discrete(5, seed=3), G.Discrete(5, seed=3)), (S.MultiBinary(7, seed=3), G.MultiBinary(7, seed=3)),
             (S.MultiDiscrete([2, 4, 4, 2], seed=3), G.MultiDiscrete([2, 4, 4, 2], seed=3)),
             (S.Box(0, 3, (2, 3), np.int64, seed=3), G.Box(0, 3, (2, 3), np.int64, seed=3)),
             (S.Box(-1.0, 1.0, (4,), np.float32, seed=3), G.Box(-1.0, 1.0, (4,), np.float32, seed=3))]
    for s, g in pairs:
        assert repr(s) == repr(g)
        for _ in range(5):
            assert equivalent(s.sample(), g.sample()), repr(s)
        assert repr(S.batch_space(s, 3)) == repr(batch_space(g, 3))


# --- crawlerlab.spaces: the spaces and batch_space (or their stand-ins) -------------------------

def _namespaces():
    """The stand-ins, and Gymnasium's spaces (through crawlerlab.spaces) when installed."""
    active = types.SimpleNamespace(Space=spaces.Space, Discrete=spaces.Discrete, MultiBinary=spaces.MultiBinary,
                                   MultiDiscrete=spaces.MultiDiscrete, Box=spaces.Box, batch_space=spaces.batch_space,
                                   np_random=spaces.seeding_np_random)
    return [pytest.param(spaces.STANDINS, id="standins")] + (
        [pytest.param(active, id="gymnasium")] if spaces.HAS_GYMNASIUM else [])


@pytest.fixture(params=_namespaces())
def S(request):
    """A namespace of Space, Discrete, MultiBinary, MultiDiscrete, Box, batch_space, np_random."""
    return request.param


def test_discrete_attributes_and_samples(S):
    """Discrete(n): n, start 0, shape (), dtype int64; samples are np.int64 in 0..n-1; flattenable."""
    d = S.Discrete(4, seed=0)
    assert d.n == 4 and d.start == 0 and d.shape == () and d.dtype == np.int64
    assert isinstance(d, S.Space) and d.is_np_flattenable
    samples = [d.sample() for _ in range(50)]
    assert all(type(x) is np.int64 for x in samples)
    assert set(int(x) for x in samples) == {0, 1, 2, 3}


def test_discrete_contains(S):
    """Discrete.contains: Python ints and 0-d NumPy integers in range; no floats, no 1-element arrays."""
    d = S.Discrete(4)
    for x in (0, 3, np.int64(1), np.int8(2), np.array(1)):
        assert d.contains(x) and x in d, repr(x)
    for x in (-1, 4, 1.0, np.float64(1), np.array([1]), "1", None):
        assert not d.contains(x), repr(x)


def test_discrete_start_and_dtype(S):
    """Discrete(n, start=..., dtype=...): samples in start..start+n-1 of that dtype; both in the repr."""
    d = S.Discrete(3, seed=1, start=-1)
    assert {int(d.sample()) for _ in range(50)} == {-1, 0, 1}
    assert -1 in d and 2 not in d
    assert repr(d) == "Discrete(3, start=-1)"
    d32 = S.Discrete(3, dtype=np.int32)
    assert type(d32.sample()) is np.int32 and repr(d32) == "Discrete(3, dtype=int32)"


def test_discrete_rejects_bad_arguments(S):
    """Discrete needs a positive integer n (ValueError, TypeError; Gymnasium 1.0 asserted instead)."""
    with pytest.raises((ValueError, AssertionError)):
        S.Discrete(0)
    with pytest.raises((TypeError, AssertionError)):
        S.Discrete(2.0)


def test_discrete_equality_repr_and_json(S):
    """Discrete: equal for equal n, start and dtype; repr "Discrete(n)"; JSON as ints and back."""
    assert S.Discrete(2) == S.Discrete(2) and S.Discrete(2) != S.Discrete(3)
    assert S.Discrete(2) != S.MultiBinary(1)
    assert repr(S.Discrete(2)) == "Discrete(2)"
    d = S.Discrete(5, seed=2)
    xs = [d.sample() for _ in range(4)]
    js = d.to_jsonable(xs)
    assert all(type(x) is int for x in js)
    assert all(type(x) is np.int64 and x == y for x, y in zip(d.from_jsonable(js), xs))


def test_multibinary_attributes_and_samples(S):
    """MultiBinary(n): n, shape (n,), dtype int8; MultiBinary((a, b)) has shape (a, b); samples
    are int8 arrays of 0/1 of the shape."""
    m = S.MultiBinary(5, seed=0)
    assert m.n == 5 and m.shape == (5,) and m.dtype == np.int8 and m.is_np_flattenable
    x = m.sample()
    assert isinstance(x, np.ndarray) and x.dtype == np.int8 and x.shape == (5,) and set(x.tolist()) <= {0, 1}
    m2 = S.MultiBinary((2, 3))
    assert m2.n == (2, 3) and m2.shape == (2, 3) and m2.sample().shape == (2, 3)


def test_multibinary_contains(S):
    """MultiBinary.contains: arrays or lists of the shape whose values are all 0 or 1, of any dtype."""
    m = S.MultiBinary(3)
    for x in ([0, 1, 1], (1, 1, 1), np.array([0, 1, 0], np.int8), np.array([0.0, 1.0, 0.0]),
              np.array([True, False, True]), np.array([1, 0, 1], np.uint8)):
        assert m.contains(x) and x in m, repr(x)
    for x in ([0, 2, 0], np.array([0, 1]), np.array([[0, 1, 0]]), 1, None, np.array([-1, 0, 0])):
        assert not m.contains(x), repr(x)


def test_multibinary_rejects_non_positive_sizes(S):
    """MultiBinary needs positive sizes (ValueError; Gymnasium 1.0 asserted instead)."""
    with pytest.raises((ValueError, AssertionError)):
        S.MultiBinary(0)
    with pytest.raises((ValueError, AssertionError)):
        S.MultiBinary((2, 0))


def test_multibinary_equality_repr_and_json(S):
    """MultiBinary: equal for equal n; repr "MultiBinary(n)"; JSON as lists and back to int8 arrays."""
    assert S.MultiBinary(3) == S.MultiBinary(3) and S.MultiBinary(3) != S.MultiBinary(4)
    assert S.MultiBinary(3) != S.MultiDiscrete([2, 2, 2])
    assert repr(S.MultiBinary(3)) == "MultiBinary(3)" and repr(S.MultiBinary((2, 3))) == "MultiBinary((2, 3))"
    m = S.MultiBinary(4, seed=5)
    xs = [m.sample() for _ in range(3)]
    js = m.to_jsonable(xs)
    assert js == [x.tolist() for x in xs]
    back = m.from_jsonable(js)
    assert all(b.dtype == np.int8 and np.array_equal(b, x) for b, x in zip(back, xs))


def test_multidiscrete_attributes_and_samples(S):
    """MultiDiscrete(nvec): nvec as an int64 array, shape, dtype int64 (or the given dtype);
    samples of that dtype with entry i in 0..nvec[i]-1."""
    md = S.MultiDiscrete([2, 4, 4, 2], seed=0)
    assert md.nvec.dtype == np.int64 and md.nvec.tolist() == [2, 4, 4, 2]
    assert md.shape == (4,) and md.dtype == np.int64 and md.is_np_flattenable
    xs = np.array([md.sample() for _ in range(200)])
    assert xs.dtype == np.int64 and np.all(xs >= 0) and np.all(xs < md.nvec)
    assert {int(v) for v in xs[:, 1]} == {0, 1, 2, 3}
    assert S.MultiDiscrete([3, 3], dtype=np.int32).sample().dtype == np.int32


def test_multidiscrete_contains(S):
    """MultiDiscrete.contains: arrays or lists of the shape, of a dtype that casts safely to the
    space's (so int8 and bool are in, floats are not), each entry in range."""
    md = S.MultiDiscrete([2, 4, 2])
    for x in ([1, 3, 0], np.array([0, 0, 0]), np.array([1, 2, 1], np.int8), np.array([True, False, True])):
        assert md.contains(x) and x in md, repr(x)
    for x in ([1, 4, 0], [-1, 0, 0], np.array([1.0, 2.0, 1.0]), np.array([0, 0]), 0, None):
        assert not md.contains(x), repr(x)


def test_multidiscrete_equality_repr_len_and_items(S):
    """MultiDiscrete: equal for equal nvec, start and dtype; repr "MultiDiscrete([2 4 2])"; len
    is len(nvec); md[i] is Discrete(nvec[i]), a slice a MultiDiscrete."""
    md = S.MultiDiscrete([2, 4, 2])
    assert md == S.MultiDiscrete([2, 4, 2]) and md != S.MultiDiscrete([2, 4, 3])
    assert md != S.MultiDiscrete([2, 4, 2], dtype=np.int32)
    assert repr(md) == "MultiDiscrete([2 4 2])"
    assert len(md) == 3
    assert md[1] == S.Discrete(4) and md[0:2] == S.MultiDiscrete([2, 4])


def test_multidiscrete_start(S):
    """MultiDiscrete(nvec, start=...): entries in start..start+nvec-1; start in the repr."""
    md = S.MultiDiscrete([2, 3], seed=4, start=[-1, 5])
    xs = np.array([md.sample() for _ in range(100)])
    assert set(xs[:, 0].tolist()) == {-1, 0} and set(xs[:, 1].tolist()) == {5, 6, 7}
    assert [-1, 7] in md and [1, 5] not in md
    assert repr(md) == "MultiDiscrete([2 3], start=[-1  5])"


def test_multidiscrete_json(S):
    """MultiDiscrete: JSON as lists and back to arrays of the space's dtype."""
    md = S.MultiDiscrete([3, 3], seed=1)
    xs = [md.sample() for _ in range(3)]
    back = md.from_jsonable(md.to_jsonable(xs))
    assert all(b.dtype == np.int64 and np.array_equal(b, x) for b, x in zip(back, xs))


def test_box_attributes_samples_and_repr(S):
    """Box(low, high, shape, dtype): bounds as arrays of the dtype; integer samples in low..high
    inclusive; repr "Box(low, high, shape, dtype)"; shape inferred from array bounds."""
    b = S.Box(0, 1, (3, 2), np.int8, seed=0)
    assert b.shape == (3, 2) and b.dtype == np.int8 and b.is_np_flattenable
    assert b.low.dtype == np.int8 and np.all(b.low == 0) and np.all(b.high == 1)
    xs = np.array([b.sample() for _ in range(50)])
    assert xs.dtype == np.int8 and set(xs.ravel().tolist()) == {0, 1}
    assert repr(b) == "Box(0, 1, (3, 2), int8)"
    assert repr(S.Box(-1.0, 2.0, (3, 4), np.float32)) == "Box(-1.0, 2.0, (3, 4), float32)"
    arr = S.Box(np.array([0, 1]), np.array([3, 4]), dtype=np.int64)
    assert arr.shape == (2,) and repr(arr) == "Box([0 1], [3 4], (2,), int64)"
    f = S.Box(-1.0, 1.0, (100,), np.float32, seed=1).sample()
    assert f.dtype == np.float32 and np.all(f >= -1) and np.all(f <= 1)


def test_box_contains(S):
    """Box.contains: arrays of the shape, of a dtype that casts safely to the box's, within the bounds."""
    b = S.Box(0, 3, (2,), np.int64)
    assert b.contains(np.array([0, 3])) and np.array([1, 2], np.int8) in b
    assert not b.contains(np.array([0, 4])) and not b.contains(np.array([-1, 0]))
    assert not b.contains(np.array([1.0, 2.0])) and not b.contains(np.array([1, 2, 3]))


def test_box_bounds(S):
    """Box: low > high is refused; infinite bounds of an integer box become the dtype's limits
    and count as unbounded; is_bounded tells which sides are bounded."""
    with pytest.raises((ValueError, AssertionError)):
        S.Box(1, 0, (2,), np.int64)
    b = S.Box(-np.inf, 5, (2,), np.int64)
    assert b.low[0] == np.iinfo(np.int64).min and not b.is_bounded("below") and b.is_bounded("above")
    assert S.Box(0, np.inf, (1,), np.int64).high[0] == np.iinfo(np.int64).max
    assert S.Box(0.0, 1.0, (2,)).is_bounded() and S.Box(0.0, 1.0, (2,)).dtype == np.float32
    u = S.Box(-np.inf, np.inf, (3,), np.float64, seed=0).sample()
    assert np.all(np.isfinite(u))


def test_box_equality(S):
    """Box: equal for equal shape, dtype and bounds."""
    assert S.Box(0, 1, (2, 3), np.int8) == S.Box(0, 1, (2, 3), np.int8)
    assert S.Box(0, 1, (2, 3), np.int8) != S.Box(0, 1, (2, 3), np.int64)
    assert S.Box(0, 1, (2, 3), np.int8) != S.Box(0, 2, (2, 3), np.int8)
    assert S.Box(0, 1, (2, 3), np.int8) != S.MultiBinary((2, 3))


def test_seed_returns_the_seed_and_reproduces_samples(S):
    """Space.seed(seed) returns the seed (an int, Gymnasium 1.x) and makes the samples repeat;
    a seed given to the constructor does the same, and a Generator is used as it is."""
    m = S.MultiBinary(16)
    assert m.seed(42) == 42
    first = [m.sample() for _ in range(3)]
    m.seed(42)
    assert equivalent([m.sample() for _ in range(3)], first)
    assert equivalent([S.MultiBinary(16, seed=42).sample() for _ in range(1)], first[:1])
    rng = np.random.default_rng(9)
    assert S.Discrete(3, seed=rng).np_random is rng


def test_np_random_is_lazy_and_fresh_seeds_are_ints(S):
    """Space.np_random is made on first use (not at construction); seed() picks fresh entropy, an int."""
    d = S.Discrete(2)
    assert d._np_random is None
    assert isinstance(d.np_random, np.random.Generator)
    assert isinstance(d.seed(), int)


def test_seed_rejects_negative_and_non_int_seeds(S):
    """Seeds are non-negative Python ints (Gymnasium raises its error.Error, the stand-ins TypeError/ValueError)."""
    for bad in (-1, 1.5):
        with pytest.raises(Exception):
            S.Discrete(2).seed(bad)


def test_seeding_is_numpys_default_rng(S):
    """Gymnasium's seeding (gymnasium/utils/seeding.py np_random) is np.random.default_rng's stream for the seed."""
    rng, seed = S.np_random(7)
    assert seed == 7
    assert np.array_equal(rng.integers(0, 1000, 10), np.random.default_rng(7).integers(0, 1000, 10))


def test_batch_space_of_multibinary(S):
    """Mirrors gymnasium/vector/utils/space_utils.py batch_space: MultiBinary(k) batches into an
    int8 Box(0, 1, (n, k)) holding n stacked samples."""
    single = S.MultiBinary(5, seed=0)
    batched = S.batch_space(single, 3)
    assert batched == S.Box(0, 1, (3, 5), np.int8)
    assert np.stack([single.sample() for _ in range(3)]) in batched
    assert batched.sample().shape == (3, 5) and batched.sample().dtype == np.int8


def test_batch_space_of_multidiscrete(S):
    """Mirrors gymnasium/vector/utils/space_utils.py batch_space: MultiDiscrete(nvec) batches into
    an integer Box of shape (n, len(nvec)), bounds 0 .. tile(nvec) - 1."""
    single = S.MultiDiscrete([2, 4, 4, 2], seed=0)
    batched = S.batch_space(single, 3)
    assert batched == S.Box(np.zeros((3, 4), np.int64), np.tile([1, 3, 3, 1], (3, 1)), dtype=np.int64)
    assert np.stack([single.sample() for _ in range(3)]) in batched
    assert np.array([[1, 4, 0, 0]] * 3) not in batched


def test_batch_space_of_discrete(S):
    """Mirrors gymnasium/vector/utils/space_utils.py batch_space: Discrete(k) batches into MultiDiscrete([k] * n)."""
    batched = S.batch_space(S.Discrete(4), 3)
    assert batched == S.MultiDiscrete([4, 4, 4])
    assert np.array([0, 3, 2]) in batched


def test_batch_space_of_box(S):
    """Mirrors gymnasium/vector/utils/space_utils.py batch_space: a Box batches into its bounds tiled along a new first axis."""
    batched = S.batch_space(S.Box(np.array([0, 1]), np.array([2, 3]), dtype=np.int64), 3)
    assert batched == S.Box(np.tile([0, 1], (3, 1)), np.tile([2, 3], (3, 1)), dtype=np.int64)


def test_batch_space_seeds_from_the_single_space(S):
    """Mirrors gymnasium/vector/utils/space_utils.py batch_space: the batched space's np_random is
    a copy of the single space's, so both draw the same stream without sharing it."""
    single = S.MultiBinary(4, seed=11)
    state = copy.deepcopy(single.np_random.bit_generator.state)
    batched = S.batch_space(single, 2)
    assert batched.np_random is not single.np_random
    assert batched.np_random.bit_generator.state == state


def test_batch_space_rejects_non_spaces(S):
    """Mirrors gymnasium/vector/utils/space_utils.py batch_space: anything but a Space raises TypeError."""
    with pytest.raises(TypeError):
        S.batch_space("MultiBinary(3)", 2)


# --- crawlerlab._api: the base classes (or their stand-ins) ------------------------------------

def _bases(standin, real):
    return [pytest.param(standin, id="standin")] + ([pytest.param(real, id="real")] if real is not standin else [])


@pytest.fixture(params=_bases(_api._Env, _api.Env))
def EnvBase(request):
    """The stand-in Env, and gymnasium.Env when installed."""
    return request.param


@pytest.fixture(params=_bases(_api._VectorEnv, _api.VectorEnv))
def VectorBase(request):
    """The stand-in VectorEnv, and gymnasium.vector.VectorEnv when installed."""
    return request.param


@pytest.fixture(params=_bases(_api._ParallelEnv, _api.ParallelEnv))
def ParallelBase(request):
    """The stand-in ParallelEnv, and pettingzoo.ParallelEnv when installed."""
    return request.param


def test_env_base_reset_seeds_np_random(EnvBase):
    """Mirrors gymnasium/core.py Env.reset: super().reset(seed=s) reseeds np_random as seeding.np_random(s)
    does and sets np_random_seed; reset() without a seed keeps the Generator."""
    class Tiny(EnvBase):
        def reset(self, seed=None, options=None):
            super().reset(seed=seed)
            return 0, {}

    e = Tiny()
    e.reset(seed=5)
    assert e.np_random_seed == 5
    assert e.np_random.bit_generator.state == spaces.seeding_np_random(5)[0].bit_generator.state
    rng = e.np_random
    e.reset()
    assert e.np_random is rng


def test_env_base_np_random_is_lazy(EnvBase):
    """Mirrors gymnasium/core.py Env.np_random: made on first use with an int seed; assigning a
    Generator sets np_random_seed to -1."""
    e = EnvBase()
    assert e._np_random is None
    assert isinstance(e.np_random, np.random.Generator) and isinstance(e.np_random_seed, int)
    e.np_random = np.random.default_rng(0)
    assert e.np_random_seed == -1


def test_env_base_defaults(EnvBase):
    """Mirrors gymnasium/core.py Env: metadata {"render_modes": []}, render_mode None, spec None,
    unwrapped itself, str "<Tiny instance>", with-statement closing it, step unimplemented."""
    closed = []

    class Tiny(EnvBase):
        def close(self):
            closed.append(True)

    e = Tiny()
    assert e.metadata == {"render_modes": []} and e.render_mode is None and e.spec is None
    assert e.unwrapped is e and str(e) == "<Tiny instance>"
    with e as inside:
        assert inside is e
    assert closed == [True]
    with pytest.raises(NotImplementedError):
        e.step(0)


def test_vector_base_defaults_and_close(VectorBase):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv: metadata {}, spec and render_mode None,
    closed False until close(), which calls close_extras() once; np_random lazy; unwrapped itself; repr."""
    extras = []

    class Tiny(VectorBase):
        def __init__(self):
            self.num_envs = 2

        def close_extras(self, **kwargs):
            extras.append(kwargs)

    e = Tiny()
    assert e.metadata == {} and e.spec is None and e.render_mode is None and e.closed is False
    assert e.unwrapped is e and repr(e) == "Tiny(num_envs=2)"
    assert isinstance(e.np_random, np.random.Generator)
    e.close()
    e.close()
    assert e.closed is True and extras == [{}]


def test_vector_base_reset_seeds_np_random(VectorBase):
    """Mirrors gymnasium/vector/vector_env.py VectorEnv.reset: an int seed reseeds np_random."""
    e = VectorBase()
    e.reset(seed=8)
    assert e.np_random_seed == 8
    assert e.np_random.bit_generator.state == spaces.seeding_np_random(8)[0].bit_generator.state


def test_parallel_base_provides_the_helpers(ParallelBase):
    """Mirrors pettingzoo/utils/env.py ParallelEnv: num_agents, max_num_agents, observation_space /
    action_space from the dicts (with a warning to override them), state() unimplemented,
    unwrapped itself, str the metadata name."""
    class Tiny(ParallelBase):
        metadata = {"name": "tiny_v0"}

        def __init__(self):
            self.possible_agents = ["a_0", "a_1"]
            self.agents = ["a_1"]
            self.observation_spaces = {a: spaces.Discrete(2) for a in self.possible_agents}
            self.action_spaces = {a: spaces.Discrete(3) for a in self.possible_agents}

    e = Tiny()
    assert e.num_agents == 1 and e.max_num_agents == 2
    with pytest.warns(UserWarning):
        assert e.observation_space("a_0") is e.observation_spaces["a_0"]
    with pytest.warns(UserWarning):
        assert e.action_space("a_1") is e.action_spaces["a_1"]
    with pytest.raises(NotImplementedError, match="tiny_v0"):
        e.state()
    assert e.unwrapped is e and str(e) == "tiny_v0"
    e.close()


def test_autoreset_next_step_constant():
    """AUTORESET_NEXT_STEP is gymnasium.vector's AutoresetMode.NEXT_STEP where it exists (Gymnasium >= 1.1), else "NextStep"."""
    try:
        from gymnasium.vector.vector_env import AutoresetMode
    except ImportError:
        assert _api.AUTORESET_NEXT_STEP == "NextStep"
    else:
        assert _api.AUTORESET_NEXT_STEP is AutoresetMode.NEXT_STEP
