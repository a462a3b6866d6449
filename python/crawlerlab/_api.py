"""The base classes of crawlerlab's environments: gymnasium.Env, gymnasium.vector.VectorEnv and
pettingzoo.ParallelEnv when those packages are importable, otherwise stand-ins that provide
what those base classes provide (Gymnasium 1.x, PettingZoo 1.24), so that the environments
behave the same with or without them.

Also AUTORESET_NEXT_STEP, the value of a vector environment's metadata["autoreset_mode"] for
Gymnasium's next-step autoreset (gymnasium.vector.AutoresetMode.NEXT_STEP where it exists,
Gymnasium >= 1.1; else its value "NextStep"), and register_envs(), which registers
"crawlerlab/Crawler-v0" with Gymnasium when it is installed.
"""
import warnings

from .spaces import STANDINS

try:
    import gymnasium as _gymnasium
except ImportError:  # pragma: no cover - depends on what is installed
    _gymnasium = None

try:
    from pettingzoo import ParallelEnv as _PettingZooParallelEnv
except ImportError:  # pragma: no cover - depends on what is installed (PettingZoo needs Gymnasium too)
    _PettingZooParallelEnv = None

HAS_GYMNASIUM = _gymnasium is not None
HAS_PETTINGZOO = _PettingZooParallelEnv is not None

ENV_ID = "crawlerlab/Crawler-v0"

# Stand-ins seed as Gymnasium does; their own copy of the seeding, whichever is in use.
_np_random = STANDINS.np_random


class Seeded:
    """np_random and np_random_seed as Gymnasium's Env and VectorEnv have them: a Generator made
    lazily, or by _seed(seed) (reset(seed=...)); mixed into the stand-ins and the parallel
    environment, whose PettingZoo base has none."""

    _np_random = None
    _np_random_seed = None

    def _seed(self, seed):
        """Reseeds np_random with seed (a non-negative int)."""
        self._np_random, self._np_random_seed = _np_random(seed)

    @property
    def np_random(self):
        """The environment's Generator, made from fresh entropy on first use when never seeded."""
        if self._np_random is None:
            self._np_random, self._np_random_seed = _np_random()
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value
        self._np_random_seed = -1  # Gymnasium's mark for a Generator of unknown seed

    @property
    def np_random_seed(self):
        """The seed of np_random (-1 when a Generator was assigned directly)."""
        if self._np_random_seed is None:
            self._np_random, self._np_random_seed = _np_random()
        return self._np_random_seed


class _Env(Seeded):
    """Stand-in for gymnasium.Env: metadata, render_mode, spec, a lazily seeded np_random that
    reset(seed=...) reseeds (environments call super().reset(seed=seed)), unwrapped, close and
    the with-statement."""

    metadata = {"render_modes": []}
    render_mode = None
    spec = None

    def step(self, action):
        """One step: (observation, reward, terminated, truncated, info)."""
        raise NotImplementedError

    def reset(self, *, seed=None, options=None):
        """Reseeds np_random when seed is given (a non-negative int); subclasses return (observation, info)."""
        if seed is not None:
            self._seed(seed)

    def render(self):
        """The frame of the render_mode given at construction."""
        raise NotImplementedError

    def close(self):
        """Releases what the environment holds; may be called more than once."""

    @property
    def unwrapped(self):
        """The base environment: this one."""
        return self

    def has_wrapper_attr(self, name):
        """Whether the environment has the attribute name."""
        return hasattr(self, name)

    def get_wrapper_attr(self, name):
        """The attribute name of the environment."""
        return getattr(self, name)

    def set_wrapper_attr(self, name, value, *, force=True):
        """Sets the attribute name of the environment; returns whether it was set."""
        if force or hasattr(self, name):
            setattr(self, name, value)
            return True
        return False

    def __str__(self):
        if self.spec is None:
            return f"<{type(self).__name__} instance>"
        return f"<{type(self).__name__}<{self.spec.id}>>"

    def __enter__(self):
        return self

    def __exit__(self, *args):
        self.close()
        return False  # exceptions propagate


class _VectorEnv(Seeded):
    """Stand-in for gymnasium.vector.VectorEnv: metadata, spec, render_mode, closed, np_random,
    unwrapped and close() (once, through close_extras()); subclasses set num_envs,
    single_observation_space, single_action_space, observation_space and action_space."""

    metadata = {}
    spec = None
    render_mode = None
    closed = False

    # Set by every subclass (Gymnasium declares them the same way, without values).
    num_envs: int
    observation_space: object
    action_space: object
    single_observation_space: object
    single_action_space: object

    def reset(self, *, seed=None, options=None):
        """Reseeds np_random when seed is an int; subclasses return (observations, infos)."""
        if seed is not None:
            self._seed(seed)

    def step(self, actions):
        """One step of every sub-environment: (observations, rewards, terminations, truncations, infos)."""
        raise NotImplementedError(f"{self} step function is not implemented.")

    def render(self):
        """The frames of the sub-environments."""
        raise NotImplementedError(f"{self} render function is not implemented.")

    def close(self, **kwargs):
        """Closes the environment once: close_extras(**kwargs), then closed = True."""
        if self.closed:
            return
        self.close_extras(**kwargs)
        self.closed = True

    def close_extras(self, **kwargs):
        """What a subclass releases on close()."""

    @property
    def unwrapped(self):
        """The base environment: this one."""
        return self

    def __del__(self):
        if not getattr(self, "closed", True):
            self.close()

    def __repr__(self):
        num_envs = getattr(self, "num_envs", "?")
        if self.spec is None:
            return f"{type(self).__name__}(num_envs={num_envs})"
        return f"{type(self).__name__}({self.spec.id}, num_envs={num_envs})"


class _ParallelEnv:
    """Stand-in for pettingzoo.ParallelEnv: num_agents, max_num_agents, observation_space(agent)
    and action_space(agent) from the observation_spaces / action_spaces dicts, state(), close,
    unwrapped; subclasses set metadata, possible_agents, agents and the spaces."""

    # Set by every subclass (PettingZoo declares them the same way, without values).
    metadata: dict
    agents: list
    possible_agents: list
    observation_spaces: dict
    action_spaces: dict

    def reset(self, seed=None, options=None):
        """Starts an episode: (observations, infos), dicts keyed by agent."""
        raise NotImplementedError

    def step(self, actions):
        """Every live agent acts: (observations, rewards, terminations, truncations, infos) by agent."""
        raise NotImplementedError

    def render(self):
        """A frame of the environment."""
        raise NotImplementedError

    def close(self):
        """Releases what the environment holds."""

    def state(self):
        """A global view of the environment (for centralised training)."""
        name = getattr(self, "metadata", {}).get("name", type(self).__name__)
        raise NotImplementedError(f"state() method has not been implemented in the environment {name}.")

    def observation_space(self, agent):
        """The observation space of agent (the same object every call)."""
        warnings.warn("Your environment should override the observation_space function. "
                      "Attempting to use the observation_spaces dict attribute.")
        return self.observation_spaces[agent]

    def action_space(self, agent):
        """The action space of agent (the same object every call)."""
        warnings.warn("Your environment should override the action_space function. "
                      "Attempting to use the action_spaces dict attribute.")
        return self.action_spaces[agent]

    @property
    def num_agents(self):
        """The number of live agents."""
        return len(self.agents)

    @property
    def max_num_agents(self):
        """The number of possible agents."""
        return len(self.possible_agents)

    def __str__(self):
        if hasattr(self, "metadata"):
            return self.metadata.get("name", type(self).__name__)
        return type(self).__name__

    @property
    def unwrapped(self):
        """The base environment: this one."""
        return self


for _cls, _name in ((_Env, "Env"), (_VectorEnv, "VectorEnv"), (_ParallelEnv, "ParallelEnv")):
    _cls.__name__ = _cls.__qualname__ = _name
del _cls, _name

if HAS_GYMNASIUM:
    Env = _gymnasium.Env
    VectorEnv = _gymnasium.vector.VectorEnv
    try:  # Gymnasium >= 1.1 names the autoreset modes
        from gymnasium.vector.vector_env import AutoresetMode as _AutoresetMode

        AUTORESET_NEXT_STEP = _AutoresetMode.NEXT_STEP
    except ImportError:  # pragma: no cover - Gymnasium 1.0
        AUTORESET_NEXT_STEP = "NextStep"
else:  # pragma: no cover - depends on what is installed
    Env, VectorEnv = _Env, _VectorEnv
    AUTORESET_NEXT_STEP = "NextStep"

ParallelEnv = _PettingZooParallelEnv if HAS_PETTINGZOO else _ParallelEnv


def register_envs():
    """Registers ENV_ID ("crawlerlab/Crawler-v0": CrawlerEnv, and CrawlerVectorEnv for
    gymnasium.make_vec) with Gymnasium, once; without Gymnasium it does nothing. Returns whether
    Gymnasium knows the id. No max_episode_steps: the environments truncate themselves."""
    if not HAS_GYMNASIUM:
        return False
    if ENV_ID not in _gymnasium.registry:  # registering again would warn "Overriding environment"
        kwargs = dict(id=ENV_ID, entry_point="crawlerlab.envs:CrawlerEnv")
        try:
            _gymnasium.register(**kwargs, vector_entry_point="crawlerlab.envs:CrawlerVectorEnv")
        except TypeError:  # pragma: no cover - Gymnasium < 1.0 has no vector_entry_point
            _gymnasium.register(**kwargs)
    return True
