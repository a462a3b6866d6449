"""Environments with Gymnasium's and PettingZoo's types when those packages are installed, and
stand-ins with the same interface when not (crawlerlab/_api.py, crawlerlab/spaces.py).

CrawlerEnv: one agent sees every spring bit and sets every adhesion (the central architecture).
CrawlerVectorEnv: num_envs of them (or of the sucker or control-centre views) stepped together
in C++ (crawlerlab/vector_env.py).
CrawlerParallelEnv: one agent per sucker (PettingZoo's parallel API) seeing its local state,
or one per control centre (centers=K), all rewarded with the crawler's global reward.

An episode starts with the engine's equilibration (the [crawler] equilibration_steps idle
steps), as every evaluation does; it is truncated after `max_steps` steps (never terminated:
the crawler has no end state). info["speed"] is vbar since the episode started, the number
`crawlerlab simulate` reports.
"""
import numpy as np

from . import _crawlerlab
from ._api import Env, ParallelEnv, Seeded
from .spaces import Discrete, MultiBinary
from .vector_env import CrawlerVectorEnv, rgb_frame  # noqa: F401  (CrawlerVectorEnv: a public name here)


class _Episode:
    """The crawler of a parallel environment and its episode bookkeeping."""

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
        return {"speed": speed, "center_of_mass": c.center_of_mass, "time": c.time, "steps": self.steps}


class CrawlerEnv(Env):
    """Single-agent environment: observation = the spring bits (Ns - 1 values, 1 = elongated;
    Ns for the periodic crawler), action = the adhesion of every sucker, reward = the learners'
    reward of the step (the centre of mass velocity, or -1 when it is not positive). One step is
    one call into C++; the observation is a read-only view written again two steps later (copy
    what you keep longer). info: speed (vbar since the episode started), center_of_mass, time,
    steps."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, suckers=12, max_steps=20000, render_mode=None, render_size=(640, 240), **params):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: None or 'rgb_array', got {render_mode!r}")
        self._core = _crawlerlab._SingleEnvCore(int(suckers), int(max_steps), **params)
        self._core._bind()
        self._core.reset()
        self.render_mode = render_mode
        self.render_size = tuple(render_size)
        self.observation_space = MultiBinary(self._core.crawler.springs)
        self.action_space = MultiBinary(suckers)
        self.suckers = suckers
        self.max_steps = int(max_steps)

    @property
    def crawler(self):
        """The environment's crawlerlab.Crawler (it steps with the environment)."""
        return self._core.crawler

    def reset(self, *, seed=None, options=None):
        """Back to the start, equilibrated: (observation, info). The crawler is deterministic:
        seed seeds np_random and the spaces' sample()."""
        super().reset(seed=seed)
        if seed is not None:
            self.action_space.seed(seed)
            self.observation_space.seed(seed)
        return self._core.reset(), self._core.info()

    def step(self, action):
        """(observation, reward, terminated=False, truncated, info) of one step with these adhesions."""
        return self._core.step(action)

    def render(self):
        """The crawler as an (h, w, 3) uint8 array when render_mode is 'rgb_array', else None."""
        return rgb_frame(self._core.crawler, self.render_size) if self.render_mode == "rgb_array" else None

    def close(self):
        """Nothing to release: the crawler lives in the C++ core."""


class CrawlerParallelEnv(ParallelEnv, Seeded):
    """PettingZoo-style parallel environment. With centers=None, agents "sucker_0" (tail) ..
    "sucker_{Ns-1}" (head), each observing its local state (Discrete(4): the bits of the
    springs on its two sides; the tail and head see one, Discrete(2)) and choosing its own
    adhesion (Discrete(2)). With centers=K (dividing Ns), agents "center_0".."center_{K-1}",
    each observing the bits of the springs inside its group (MultiBinary(n - 1)) and choosing
    the adhesion of its n = Ns / K suckers (MultiBinary(n)). Every agent gets the global reward.
    state() is the whole crawler's observation, the spring bits (state_space)."""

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
            self.observation_spaces = {a: Discrete(2 if i in (0, suckers - 1) else 4) for i, a in enumerate(self.possible_agents)}
            self.action_spaces = {a: Discrete(2) for a in self.possible_agents}
        else:
            if centers < 1 or suckers % centers != 0:
                raise ValueError(f"centers: must divide suckers ({suckers}), got {centers}")
            n = suckers // centers
            self._group = n
            self.possible_agents = [f"center_{k}" for k in range(centers)]
            self.observation_spaces = {a: MultiBinary(n - 1) for a in self.possible_agents}
            self.action_spaces = {a: MultiBinary(n) for a in self.possible_agents}
        self.state_space = MultiBinary(self._episode.crawler.springs)
        self.agents = []

    def observation_space(self, agent):
        """The observation space of `agent`."""
        return self.observation_spaces[agent]

    def action_space(self, agent):
        """The action space of `agent`."""
        return self.action_spaces[agent]

    spec = None

    def state(self):
        """The global state: every spring bit (int8, state_space)."""
        return np.array(self._episode.crawler.spring_bits, dtype=np.int8)

    @property
    def crawler(self):
        """The environment's crawlerlab.Crawler (it steps with the environment)."""
        return self._episode.crawler

    def _observations(self):
        if self.centers is None:
            states = _crawlerlab.local_states(self._episode.crawler)
            return {a: int(states[i]) for i, a in enumerate(self.agents)}
        bits = self._episode.crawler.spring_bits
        n = self._group
        return {a: np.array(bits[k * n:k * n + n - 1], dtype=np.int8) for k, a in enumerate(self.agents)}

    def reset(self, seed=None, options=None):
        """Back to the start, equilibrated: (observations, infos) of every agent. The crawler is
        deterministic: seed seeds np_random and the agents' spaces (agent i: seed + i)."""
        if seed is not None:
            self._seed(seed)
            for i, a in enumerate(self.possible_agents):
                self.action_spaces[a].seed(seed + i)
                self.observation_spaces[a].seed(seed + i)
        self.agents = list(self.possible_agents)
        self._episode.reset()
        info = self._episode.info()
        return self._observations(), {a: dict(info) for a in self.agents}

    def step(self, actions):
        """(observations, rewards, terminations, truncations, infos) of one step, each a dict by agent."""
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
        """The crawler as an (h, w, 3) uint8 array when render_mode is 'rgb_array', else None."""
        return rgb_frame(self._episode.crawler, self.render_size) if self.render_mode == "rgb_array" else None

    def close(self):
        """Nothing to release."""
