"""CrawlerVectorEnv: num_envs crawlers stepped together in C++, with Gymnasium 1.x's vector API.

    >>> from crawlerlab.envs import CrawlerVectorEnv
    >>> env = CrawlerVectorEnv(256, suckers=12)            # view="central"
    >>> obs, info = env.reset(seed=0)                      # (256, 11) int8 spring bits
    >>> obs, rew, term, trunc, info = env.step(env.action_space.sample())

The environments run in CrawlerLanes' SIMD lanes, eight crawlers a register, with the GIL
released; every reset (reset() and the autoreset) includes the equilibration. The crawler has no
terminal state and every episode lasts max_steps steps, so the environments are in lockstep: the
step after a truncation resets all of them, ignoring its actions, and returns their first
observations with reward 0 (Gymnasium's next-step autoreset). The model is deterministic: seeds
seed np_random and the spaces' sample(), not the crawlers.

The arrays step() and reset() return are read-only views of the C++ buffers, written again two
calls later (there are two sets, used in turn, so the previous step's observation is still
valid beside this step's): copy what you keep longer.

Views:
- "central": obs the spring bits (MultiBinary(springs)), action one adhesion bit per sucker;
- "suckers": obs each sucker's local state (tail and head 0..1, inner 0..3: left bit * 2 +
  right bit), action one adhesion bit per sucker (MultiBinary(Ns)), as arrays (num_envs, Ns);
- "centers": obs each of K control centres' state (its n - 1 inner springs, the first the most
  significant bit), action its n suckers' adhesion as an integer (the first sucker the most
  significant bit), as arrays (num_envs, K).
"""
import numpy as np

from . import _crawlerlab
from ._api import AUTORESET_NEXT_STEP, VectorEnv
from .spaces import MultiBinary, MultiDiscrete, batch_space

VIEWS = ("central", "suckers", "centers")


def rgb_frame(crawler, size):
    """The crawler drawn as an (h, w, 3) uint8 array of size (w, h): what render() returns."""
    if not _crawlerlab.has_render:
        raise RuntimeError("render: this crawlerlab was built without the renderer")
    return _crawlerlab.render_frame(crawler, *size)


class CrawlerVectorEnv(VectorEnv):
    """num_envs crawlers of Ns suckers as a Gymnasium vector environment (see the module)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30, "autoreset_mode": AUTORESET_NEXT_STEP}

    def __init__(self, num_envs, suckers=12, view="central", centers=None, max_steps=20000, render_mode=None,
                 render_size=(640, 240), **params):
        if view not in VIEWS:
            raise ValueError(f"view: must be one of {', '.join(map(repr, VIEWS))}, got {view!r}")
        if view == "centers" and centers is None:
            raise ValueError("centers: the 'centers' view needs the number of control centres K (dividing suckers)")
        if view != "centers" and centers is not None:
            raise ValueError(f"centers: only the 'centers' view has control centres (view={view!r})")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: None or 'rgb_array', got {render_mode!r}")
        self._core = _crawlerlab._VectorEnvCore(int(num_envs), int(suckers), view, int(centers or 1), int(max_steps), **params)
        self._core._bind()
        self.num_envs = self._core.num_envs
        self.suckers = int(suckers)
        self.view = view
        self.centers = centers
        self.max_steps = int(max_steps)
        self.render_mode = render_mode
        self.render_size = tuple(render_size)
        n = self._core.group
        if view == "central":
            self.single_observation_space = MultiBinary(self._core.springs)
            self.single_action_space = MultiBinary(self.suckers)
        elif view == "suckers":
            ring = bool(self._core.params["periodic"])
            self.single_observation_space = MultiDiscrete([4] * self.suckers if ring else [2] + [4] * (self.suckers - 2) + [2])
            self.single_action_space = MultiBinary(self.suckers)
        else:
            self.single_observation_space = MultiDiscrete([2 ** (n - 1)] * self._core.centers)
            self.single_action_space = MultiDiscrete([2 ** n] * self._core.centers)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.np_random_seeds = None

    def reset(self, *, seed=None, options=None):
        """Every environment back to its start and equilibrated: (observations, info).
        seed: an int (environment i gets seed + i) or a list of num_envs ints."""
        if options and "reset_mask" in options:
            mask = np.asarray(options["reset_mask"], dtype=bool)
            if not mask.all():
                raise ValueError("options['reset_mask']: the environments are in lockstep; only all of them can be reset")
        if seed is not None:
            seeds = [seed + i for i in range(self.num_envs)] if isinstance(seed, (int, np.integer)) else list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed: expected an int or {self.num_envs} ints, got {len(seeds)}")
            self.np_random_seeds = tuple(int(s) for s in seeds)
            super().reset(seed=self.np_random_seeds[0])
            self.action_space.seed(seeds[0])
            self.observation_space.seed(seeds[0])
        return self._core.reset(), {}

    def step(self, actions):
        """One step of every environment: (observations, rewards, terminations, truncations, infos).
        actions: an array (num_envs, Ns) for the central and suckers views, (num_envs, K) for centers.
        infos holds "speed" (vbar of each episode) on the step that truncates them."""
        return self._core.step(actions)

    @property
    def speeds(self):
        """vbar of each environment since its episode started (a new array)."""
        return self._core.speeds()

    @property
    def steps(self):
        """Steps of the episodes now (the environments are in lockstep)."""
        return self._core.steps

    def crawler(self, i):
        """Environment i's crawler now, as a new crawlerlab.Crawler (for Policy.act or rendering)."""
        return self._core.crawler(int(i))

    def render(self):
        """A tuple of num_envs (h, w, 3) uint8 frames when render_mode is 'rgb_array', else None."""
        if self.render_mode != "rgb_array":
            return None
        return tuple(rgb_frame(self._core.crawler(i), self.render_size) for i in range(self.num_envs))

    def close_extras(self, **kwargs):
        """Nothing to release: the crawlers live in the C++ core."""
