"""Environments with the conventions of Gymnasium and PettingZoo, without depending on either.

CrawlerEnv: one agent sees every spring bit and sets every adhesion (the central architecture).
CrawlerParallelEnv: one agent per sucker (PettingZoo's parallel API) seeing its local state,
or one per control centre (centers=K), all rewarded with the crawler's global reward.

An episode starts with the engine's equilibration (the [crawler] equilibration_steps idle
steps), as every evaluation does; it is truncated after `max_steps` steps (never terminated:
the crawler has no end state). info["speed"] is vbar since the episode started, the number
`crawlerlab simulate` reports.
"""
import numpy as np

from . import _crawlerlab

try:  # the real spaces when gymnasium is there; small stand-ins otherwise
    from gymnasium import spaces as _spaces
except ImportError:  # pragma: no cover - depends on what is installed
    _spaces = None


class MultiBinary:
    """A stand-in for gymnasium.spaces.MultiBinary(n): arrays of n values in {0, 1}."""

    def __init__(self, n, seed=None):
        self.n = int(n)
        self.shape = (self.n,)
        self.dtype = np.int8
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        return self._rng.integers(0, 2, size=self.shape, dtype=self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all((x == 0) | (x == 1)))

    def __repr__(self):
        return f"MultiBinary({self.n})"


class Discrete:
    """A stand-in for gymnasium.spaces.Discrete(n)."""

    def __init__(self, n, seed=None):
        self.n = int(n)
        self.shape = ()
        self.dtype = np.int64
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        return int(self._rng.integers(0, self.n))

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n

    def __repr__(self):
        return f"Discrete({self.n})"


def _multi_binary(n):
    return _spaces.MultiBinary(n) if _spaces else MultiBinary(n)


def _discrete(n):
    return _spaces.Discrete(n) if _spaces else Discrete(n)


class _Episode:
    """The crawler of an environment and its episode bookkeeping."""

    def __init__(self, suckers, max_steps, params):
        self.crawler = _crawlerlab.Crawler(suckers, **params)
        self.max_steps = int(max_steps)
        if self.max_steps < 1:
            raise ValueError("max_steps: must be >= 1")
        self.steps = 0
        self.cm_start = 0.0

    def reset(self):
        self.crawler.reset()
        self.crawler.idle_steps(self.crawler.params["equilibration_steps"])
        self.steps = 0
        self.cm_start = self.crawler.center_of_mass

    def step(self, adhesion):
        self.crawler.step(adhesion)
        self.steps += 1

    def info(self):
        c = self.crawler
        speed = c.crawling_speed(self.cm_start, c.center_of_mass, self.steps) if self.steps else 0.0
        return {"center_of_mass": c.center_of_mass, "time": c.time, "steps": self.steps, "speed": speed}


class CrawlerEnv:
    """Gymnasium-style single-agent environment: observation = the spring bits (Ns - 1
    values, 1 = elongated), action = the adhesion of every sucker, reward = the learners'
    reward of the step (the centre of mass velocity, or -1 when it is not positive)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, suckers=12, max_steps=20000, render_mode=None, render_size=(640, 240), **params):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: None or 'rgb_array', got {render_mode!r}")
        self._episode = _Episode(suckers, max_steps, params)
        self.render_mode = render_mode
        self.render_size = tuple(render_size)
        springs = self._episode.crawler.springs
        self.observation_space = _multi_binary(springs)
        self.action_space = _multi_binary(suckers)
        self.suckers = suckers

    @property
    def crawler(self):
        return self._episode.crawler

    def _obs(self):
        return np.array(self._episode.crawler.spring_bits, dtype=np.int8)

    def reset(self, seed=None, options=None):
        if seed is not None:
            self.action_space.seed(seed)
            self.observation_space.seed(seed)
        self._episode.reset()
        return self._obs(), self._episode.info()

    def step(self, action):
        a = np.asarray(action)
        if a.shape != (self.suckers,):
            raise ValueError(f"action: expected shape ({self.suckers},), got {a.shape}")
        self._episode.step(a.astype(np.uint8))
        truncated = self._episode.steps >= self._episode.max_steps
        return self._obs(), float(self._episode.crawler.reward), False, truncated, self._episode.info()

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        if not _crawlerlab.has_render:
            raise RuntimeError("render: this crawlerlab was built without the renderer")
        w, h = self.render_size
        return _crawlerlab.render_frame(self._episode.crawler, w, h)

    def close(self):
        pass


class CrawlerParallelEnv:
    """PettingZoo-style parallel environment. With centers=None, agents "sucker_0" (tail) ..
    "sucker_{Ns-1}" (head), each observing its local state (Discrete(4): the bits of the
    springs on its two sides; the tail and head see one, Discrete(2)) and choosing its own
    adhesion (Discrete(2)). With centers=K (dividing Ns), agents "center_0".."center_{K-1}",
    each observing the bits of the springs inside its group (MultiBinary(n - 1)) and choosing
    the adhesion of its n = Ns / K suckers (MultiBinary(n)). Every agent gets the global reward."""

    metadata = {"render_modes": ["rgb_array"], "name": "crawlerlab_parallel_v0"}

    def __init__(self, suckers=12, centers=None, max_steps=20000, render_mode=None, render_size=(640, 240), **params):
        if params.get("periodic"):
            raise ValueError("periodic: the parallel environment is for the open crawler")
        self._episode = _Episode(suckers, max_steps, params)
        self.suckers = suckers
        self.centers = centers
        self.render_mode = render_mode
        self.render_size = tuple(render_size)
        if centers is None:
            self.possible_agents = [f"sucker_{i}" for i in range(suckers)]
            self._obs_spaces = {a: _discrete(2 if i in (0, suckers - 1) else 4) for i, a in enumerate(self.possible_agents)}
            self._act_spaces = {a: _discrete(2) for a in self.possible_agents}
        else:
            if centers < 1 or suckers % centers != 0:
                raise ValueError(f"centers: must divide suckers ({suckers}), got {centers}")
            n = suckers // centers
            self._group = n
            self.possible_agents = [f"center_{k}" for k in range(centers)]
            self._obs_spaces = {a: _multi_binary(n - 1) for a in self.possible_agents}
            self._act_spaces = {a: _multi_binary(n) for a in self.possible_agents}
        self.agents = []

    def observation_space(self, agent):
        return self._obs_spaces[agent]

    def action_space(self, agent):
        return self._act_spaces[agent]

    @property
    def crawler(self):
        return self._episode.crawler

    def _observations(self):
        if self.centers is None:
            states = _crawlerlab.local_states(self._episode.crawler)
            return {a: int(states[i]) for i, a in enumerate(self.agents)}
        bits = self._episode.crawler.spring_bits
        n = self._group
        return {a: np.array(bits[k * n:k * n + n - 1], dtype=np.int8) for k, a in enumerate(self.agents)}

    def reset(self, seed=None, options=None):
        if seed is not None:
            for i, a in enumerate(self.possible_agents):
                self._act_spaces[a].seed(seed + i)
                self._obs_spaces[a].seed(seed + i)
        self.agents = list(self.possible_agents)
        self._episode.reset()
        info = self._episode.info()
        return self._observations(), {a: dict(info) for a in self.agents}

    def step(self, actions):
        if not self.agents:
            raise RuntimeError("step: the episode is over; call reset()")
        adhesion = np.zeros(self.suckers, dtype=np.uint8)
        if self.centers is None:
            for i, a in enumerate(self.possible_agents):
                adhesion[i] = 1 if int(actions[a]) else 0
        else:
            n = self._group
            for k, a in enumerate(self.possible_agents):
                adhesion[k * n:(k + 1) * n] = np.asarray(actions[a], dtype=np.uint8) != 0
        self._episode.step(adhesion)
        reward = float(self._episode.crawler.reward)
        truncated = self._episode.steps >= self._episode.max_steps
        obs = self._observations()
        info = self._episode.info()
        agents = list(self.agents)
        if truncated:
            self.agents = []
        return (obs, {a: reward for a in agents}, {a: False for a in agents}, {a: truncated for a in agents},
                {a: dict(info) for a in agents})

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        w, h = self.render_size
        return _crawlerlab.render_frame(self._episode.crawler, w, h)

    def close(self):
        pass
