"""The spaces of crawlerlab's environments: Gymnasium's own when gymnasium is importable,
otherwise stand-ins with the interface and behaviour of Gymnasium 1.x.

Space, Discrete, MultiBinary, MultiDiscrete, Box and batch_space are gymnasium.spaces' and
gymnasium.vector.utils' objects when gymnasium is installed, so that crawlerlab's environments
pass isinstance checks, gymnasium.make and the environment checker. Without gymnasium they are
the stand-ins below: same constructor arguments, attributes (shape, dtype, n, nvec, start, low,
high, np_random), seeding (a PCG64 Generator from np.random.SeedSequence(seed), as
gymnasium.utils.seeding.np_random makes it), sample() dtypes, contains(), equality, repr and
JSON conversion. Sample masks and probabilities, Dict, Tuple and the other composite spaces
are not stood in for: the environments do not use them.

STANDINS holds the stand-ins whichever is in use, so that tests can compare them with Gymnasium.
"""
import types
import warnings
from collections.abc import Sequence
from copy import deepcopy
from functools import singledispatch

import numpy as np

__all__ = ["Space", "Discrete", "MultiBinary", "MultiDiscrete", "Box", "batch_space", "seeding_np_random",
           "HAS_GYMNASIUM", "STANDINS"]


def _standin_np_random(seed=None):
    """gymnasium.utils.seeding.np_random: (a PCG64 Generator for seed, the seed's entropy); seed a
    non-negative Python int or None (fresh entropy)."""
    if seed is not None and not (isinstance(seed, int) and seed >= 0):
        if not isinstance(seed, int):
            raise TypeError(f"Seed must be a python integer, actual type: {type(seed)}")
        raise ValueError(f"Seed must be greater or equal to zero, actual value: {seed}")
    seed_seq = np.random.SeedSequence(seed)
    return np.random.Generator(np.random.PCG64(seed_seq)), seed_seq.entropy


class _Space:
    """Stand-in for gymnasium.spaces.Space: shape, dtype and a lazily seeded np_random."""

    def __init__(self, shape=None, dtype=None, seed=None):
        self._shape = None if shape is None else tuple(shape)
        self.dtype = None if dtype is None else np.dtype(dtype)
        self._np_random = None
        if seed is not None:
            if isinstance(seed, np.random.Generator):
                self._np_random = seed
            else:
                self.seed(seed)

    @property
    def np_random(self):
        """The space's Generator, made from fresh entropy on first use when never seeded."""
        if self._np_random is None:
            self.seed()
        return self._np_random

    @property
    def shape(self):
        """The shape of the space's elements (None for spaces without one)."""
        return self._shape

    @property
    def is_np_flattenable(self):
        """Whether the space flattens to a Box."""
        raise NotImplementedError

    def sample(self, mask=None, probability=None):
        """A random element of the space."""
        raise NotImplementedError

    def seed(self, seed=None):
        """Reseeds np_random; returns the seed used (Gymnasium 1.x returns an int for a simple space)."""
        self._np_random, np_random_seed = _standin_np_random(seed)
        return np_random_seed

    def contains(self, x):
        """Whether x is an element of the space."""
        raise NotImplementedError

    def __contains__(self, x):
        return self.contains(x)

    def to_jsonable(self, sample_n):
        """A batch of samples as JSON-able data."""
        return list(sample_n)

    def from_jsonable(self, sample_n):
        """A batch of samples from JSON-able data."""
        return sample_n


def _no_masks(name, mask, probability):
    # The environments never sample with masks; refusing them beats silently ignoring them.
    if mask is not None or probability is not None:
        raise NotImplementedError(f"{name}.sample: masks and probabilities need gymnasium installed")


class _Discrete(_Space):
    """Stand-in for gymnasium.spaces.Discrete(n, seed=None, start=0, dtype=np.int64): {start .. start+n-1}."""

    def __init__(self, n, seed=None, start=0, dtype=np.int64):
        if not np.issubdtype(type(n), np.integer):
            raise TypeError(f"Expects `n` to be an integer, actual dtype: {type(n)}")
        if n <= 0:
            raise ValueError(f"n (counts) have to be positive, actual value: {n}")
        if not np.issubdtype(type(start), np.integer):
            raise TypeError(f"Expects `start` to be an integer, actual type: {type(start)}")
        if dtype is None:
            raise TypeError("Invalid Discrete dtype, cannot be None.")
        dt = np.dtype(dtype)
        if not np.issubdtype(dt, np.integer):
            raise TypeError(f"Invalid Discrete dtype ({dt}), must be an integer dtype")
        info = np.iinfo(dt)
        if not (info.min <= int(start) and int(start) + int(n) - 1 <= info.max and int(n) <= info.max):
            raise ValueError(f"The space values {int(start)}..{int(start) + int(n) - 1} are not representable by the dtype {dt}")
        self.n = dt.type(n)
        self.start = dt.type(start)
        super().__init__((), dt, seed)

    @property
    def is_np_flattenable(self):
        return True

    def sample(self, mask=None, probability=None):
        """A uniform element, as a NumPy scalar of the space's dtype (np.int64 by default)."""
        _no_masks("Discrete", mask, probability)
        return self.start + self.np_random.integers(self.n, dtype=self.dtype.type)

    def contains(self, x):
        """A Python int or a 0-d NumPy integer in {start .. start+n-1}; no floats, no arrays of shape (1,)."""
        if isinstance(x, int):
            info = np.iinfo(self.dtype)
            if not info.min <= x <= info.max:
                return False
            value = int(x)
        elif isinstance(x, (np.generic, np.ndarray)) and np.issubdtype(x.dtype, np.integer) and x.shape == ():
            value = int(x)
        else:
            return False
        return int(self.start) <= value < int(self.start) + int(self.n)

    def __repr__(self):
        info = [str(self.n)]
        if self.start != 0:
            info.append(f"start={self.start}")
        if self.dtype != np.int64:
            info.append(f"dtype={self.dtype}")
        return f"Discrete({', '.join(info)})"

    def __eq__(self, other):
        return (isinstance(other, _Discrete) and self.n == other.n and self.start == other.start
                and self.dtype == other.dtype)

    def to_jsonable(self, sample_n):
        return [int(x) for x in sample_n]

    def from_jsonable(self, sample_n):
        return [self.dtype.type(x) for x in sample_n]


class _MultiBinary(_Space):
    """Stand-in for gymnasium.spaces.MultiBinary(n, seed=None): int8 arrays of 0/1 of shape (n,) or n."""

    def __init__(self, n, seed=None):
        if isinstance(n, (int, np.integer)):
            self.n = int(n)
            shape = (self.n,)
        elif isinstance(n, (Sequence, np.ndarray)):
            self.n = shape = tuple(int(i) for i in n)
        else:
            raise ValueError(f"Expected n to be an int or a sequence of ints, actual type: {type(n)}")
        if not (np.asarray(shape) > 0).all():
            raise ValueError(f"n (counts) have to be positive, got {n}")
        super().__init__(shape, np.int8, seed)

    @property
    def is_np_flattenable(self):
        return True

    def sample(self, mask=None, probability=None):
        """Independent fair coin tosses, an int8 array of the space's shape."""
        _no_masks("MultiBinary", mask, probability)
        return self.np_random.integers(low=0, high=2, size=self.n, dtype=self.dtype)

    def contains(self, x):
        """An array (or a list/tuple) of the space's shape whose values are all 0 or 1, of any dtype."""
        if isinstance(x, Sequence):
            x = np.array(x)
        return bool(isinstance(x, np.ndarray) and self.shape == x.shape and np.all(np.logical_or(x == 0, x == 1)))

    def to_jsonable(self, sample_n):
        return np.array(list(sample_n)).tolist()

    def from_jsonable(self, sample_n):
        return [np.asarray(sample, self.dtype) for sample in sample_n]

    def __repr__(self):
        return f"MultiBinary({self.n})"

    def __eq__(self, other):
        return isinstance(other, _MultiBinary) and self.n == other.n


class _MultiDiscrete(_Space):
    """Stand-in for gymnasium.spaces.MultiDiscrete(nvec, dtype=np.int64, seed=None, start=None)."""

    def __init__(self, nvec, dtype=np.int64, seed=None, start=None):
        if dtype is None:
            raise ValueError("MultiDiscrete dtype must be explicitly provided, cannot be None.")
        dt = np.dtype(dtype)
        if not np.issubdtype(dt, np.integer):
            raise ValueError(f"Invalid MultiDiscrete dtype ({dt}), must be an integer dtype")
        self.nvec = np.array(nvec, dtype=dt, copy=True)
        self.start = np.zeros(self.nvec.shape, dtype=dt) if start is None else np.array(start, dtype=dt, copy=True)
        if self.start.shape != self.nvec.shape:
            raise ValueError(f"start and nvec (counts) should have the same shape, got {self.start.shape} and {self.nvec.shape}")
        if not (self.nvec > 0).all():
            raise ValueError("nvec (counts) have to be positive")
        super().__init__(self.nvec.shape, dt, seed)

    @property
    def is_np_flattenable(self):
        return True

    def sample(self, mask=None, probability=None):
        """Each entry uniform in its range, an array of the space's dtype (np.int64 by default)."""
        _no_masks("MultiDiscrete", mask, probability)
        return (self.np_random.random(self.nvec.shape) * self.nvec).astype(self.dtype) + self.start

    def contains(self, x):
        """An array (or list) of the space's shape, of a dtype that casts safely to the space's, in range."""
        if isinstance(x, Sequence):
            try:
                x = np.array(x)
            except (ValueError, TypeError):
                return False
        # Compared with the largest element, not through x - start, which could wrap the dtype.
        return bool(isinstance(x, np.ndarray) and x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                    and np.all(self.start <= x) and np.all(x <= self.start + (self.nvec - 1)))

    def to_jsonable(self, sample_n):
        return [sample.tolist() for sample in sample_n]

    def from_jsonable(self, sample_n):
        return [np.array(sample, dtype=self.dtype) for sample in sample_n]

    def __repr__(self):
        if np.any(self.start != 0):
            return f"MultiDiscrete({self.nvec}, start={self.start})"
        return f"MultiDiscrete({self.nvec})"

    def __getitem__(self, index):
        """The subspace of the entries at index: a Discrete for one entry, else a MultiDiscrete."""
        nvec, start = self.nvec[index], self.start[index]
        sub = (_Discrete(nvec, start=start, dtype=self.dtype) if nvec.ndim == 0
               else _MultiDiscrete(nvec, start=start, dtype=self.dtype))
        sub.np_random.bit_generator.state = self.np_random.bit_generator.state
        return sub

    def __len__(self):
        if self.nvec.ndim >= 2:
            warnings.warn("Getting the length of a multi-dimensional MultiDiscrete space.")
        return len(self.nvec)

    def __eq__(self, other):
        return bool(isinstance(other, _MultiDiscrete) and self.dtype == other.dtype and self.shape == other.shape
                    and np.all(self.nvec == other.nvec) and np.all(self.start == other.start))


def _short_repr(arr):
    # Gymnasium's Box repr: one number when every bound is the same.
    if arr.size != 0 and np.min(arr) == np.max(arr):
        return str(np.min(arr))
    return str(arr)


def _is_number(x):
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, bool)


class _Box(_Space):
    """Stand-in for gymnasium.spaces.Box(low, high, shape=None, dtype=np.float32, seed=None)."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        if dtype is None:
            raise ValueError("Box dtype must be explicitly provided, cannot be None.")
        self.dtype = np.dtype(dtype)
        if self.dtype.kind not in "iufb":
            raise ValueError(f"Invalid Box dtype ({self.dtype}), must be an integer, floating, or bool dtype")
        if shape is not None:
            shape = tuple(int(d) for d in shape)
        elif isinstance(low, np.ndarray) and isinstance(high, np.ndarray):
            if low.shape != high.shape:
                raise ValueError(f"Box low.shape and high.shape don't match, low.shape={low.shape}, high.shape={high.shape}")
            shape = low.shape
        elif isinstance(low, np.ndarray):
            shape = low.shape
        elif isinstance(high, np.ndarray):
            shape = high.shape
        elif _is_number(low) and _is_number(high):
            shape = (1,)
        else:
            raise ValueError(f"Box shape is not specified and cannot be inferred from low={type(low)}, high={type(high)}")
        self._shape = shape
        if self.dtype.kind == "b":
            lo, hi = 0, 1
        elif self.dtype.kind == "f":
            lo, hi = float(np.finfo(self.dtype).min), float(np.finfo(self.dtype).max)
        else:
            lo, hi = int(np.iinfo(self.dtype).min), int(np.iinfo(self.dtype).max)
        self.low, self.bounded_below = self._cast(low, lo, below=True)
        self.high, self.bounded_above = self._cast(high, hi, below=False)
        if self.low.shape != shape or self.high.shape != shape:
            raise ValueError(f"Box low/high shapes {self.low.shape}/{self.high.shape} don't match shape {shape}")
        if np.any(self.low > self.high):
            raise ValueError(f"Box all low values must be less than or equal to high, low={self.low}, high={self.high}")
        super().__init__(shape, self.dtype, seed)

    def _cast(self, bound, limit, below):
        """The bound as an array of the dtype and where it is finite; an infinite bound of an
        integer Box becomes the dtype's limit (and stays unbounded), as in Gymnasium."""
        if _is_number(bound):
            arr = np.full(self._shape, bound)
        elif isinstance(bound, np.ndarray):
            arr = bound
        else:
            raise ValueError(f"Box bounds must be a np.ndarray, integer, or float, actual type={type(bound)}")
        if arr.dtype.kind not in "iufb":
            raise ValueError(f"Box bounds must be a floating, integer, or bool dtype, actual dtype={arr.dtype}")
        if arr.shape != self._shape:
            raise ValueError(f"Box bound shape {arr.shape} doesn't match the shape {self._shape}")
        if np.any(np.isnan(arr)):
            raise ValueError(f"No bound can be equal to `np.nan`, got {bound}")
        bounded = (arr > -np.inf) if below else (arr < np.inf)
        if not np.all(bounded):
            if self.dtype.kind in "ub":
                raise ValueError(f"Box unsigned int and bool dtypes don't support infinite bounds, got {bound}")
            if self.dtype.kind == "i":
                # Set in the target dtype: the int64 limits do not survive a float64 round trip.
                out = np.where(bounded, arr, 0).astype(self.dtype)
                out[~bounded] = limit
                return out, bounded
        elif arr.dtype != self.dtype and (np.any(arr < limit) if below else np.any(arr > limit)):
            raise ValueError(f"Box bound is out of the range of the dtype {self.dtype}, got {bound}")
        return arr.astype(self.dtype), np.asarray(bounded)

    @property
    def shape(self):
        return self._shape

    @property
    def is_np_flattenable(self):
        return True

    def is_bounded(self, manner="both"):
        """Whether the box is bounded "below", "above" or on "both" sides."""
        below, above = bool(np.all(self.bounded_below)), bool(np.all(self.bounded_above))
        if manner == "both":
            return below and above
        if manner == "below":
            return below
        if manner == "above":
            return above
        raise ValueError(f"manner is not in {{'below', 'above', 'both'}}, actual value: {manner}")

    def sample(self, mask=None, probability=None):
        """Uniform on bounded coordinates, exponential on half-bounded ones, normal on unbounded ones;
        integer boxes sample integers low..high inclusive."""
        _no_masks("Box", mask, probability)
        high = self.high if self.dtype.kind == "f" else self.high.astype("int64") + 1
        sample = np.empty(self.shape)
        unbounded = ~self.bounded_below & ~self.bounded_above
        upp_bounded = ~self.bounded_below & self.bounded_above
        low_bounded = self.bounded_below & ~self.bounded_above
        bounded = self.bounded_below & self.bounded_above
        rng = self.np_random
        sample[unbounded] = rng.normal(size=unbounded[unbounded].shape)
        sample[low_bounded] = rng.exponential(size=low_bounded[low_bounded].shape) + self.low[low_bounded]
        sample[upp_bounded] = -rng.exponential(size=upp_bounded[upp_bounded].shape) + high[upp_bounded]
        sample[bounded] = rng.uniform(low=self.low[bounded], high=high[bounded], size=bounded[bounded].shape)
        if self.dtype.kind in "iub":
            sample = np.floor(sample)
        if np.issubdtype(self.dtype, np.integer):
            info = np.iinfo(self.dtype)
            margin = 2 if np.issubdtype(self.dtype, np.signedinteger) else 0
            sample = sample.clip(min=info.min + margin, max=info.max - margin)
        sample = sample.astype(self.dtype)
        if self.dtype == np.int64:
            # float64 cannot hold every int64: clip what rounding pushed out of the box.
            sample = sample.clip(min=self.low, max=self.high)
        return sample

    def contains(self, x):
        """An array of the box's shape, of a dtype that casts safely to the box's, within the bounds."""
        if not isinstance(x, np.ndarray):
            warnings.warn("Casting input x to numpy array.")
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                    and np.all(x >= self.low) and np.all(x <= self.high))

    def to_jsonable(self, sample_n):
        return [sample.tolist() for sample in sample_n]

    def from_jsonable(self, sample_n):
        return [np.asarray(sample, dtype=self.dtype) for sample in sample_n]

    def __repr__(self):
        return f"Box({_short_repr(self.low)}, {_short_repr(self.high)}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, _Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.allclose(self.low, other.low) and np.allclose(self.high, other.high))


@singledispatch
def _batch_space(space, n=1):
    """Stand-in for gymnasium.vector.utils.batch_space: the space of n stacked elements of space."""
    raise TypeError(f"The space provided to `batch_space` is not a supported Space instance, type: {type(space)}, {space}")


@_batch_space.register(_Box)
def _(space, n=1):
    repeats = tuple([n] + [1] * space.low.ndim)
    return _Box(low=np.tile(space.low, repeats), high=np.tile(space.high, repeats), dtype=space.dtype,
                seed=deepcopy(space.np_random))


@_batch_space.register(_Discrete)
def _(space, n=1):
    # n Discrete(k) are one MultiDiscrete([k] * n), as in Gymnasium.
    return _MultiDiscrete(np.full((n,), space.n, dtype=space.dtype), dtype=space.dtype, seed=deepcopy(space.np_random),
                          start=np.full((n,), space.start, dtype=space.dtype))


@_batch_space.register(_MultiDiscrete)
def _(space, n=1):
    # Gymnasium batches a MultiDiscrete into an integer Box (bounds start .. start + nvec - 1).
    repeats = tuple([n] + [1] * space.nvec.ndim)
    low = np.tile(space.start, repeats)
    return _Box(low=low, high=low + np.tile(space.nvec, repeats) - 1, dtype=space.dtype, seed=deepcopy(space.np_random))


@_batch_space.register(_MultiBinary)
def _(space, n=1):
    # Gymnasium batches a MultiBinary into an int8 Box of 0/1 of shape (n, *shape).
    return _Box(low=0, high=1, shape=(n,) + space.shape, dtype=space.dtype, seed=deepcopy(space.np_random))


# The stand-ins carry the names they stand in for (in reprs, errors and type names).
for _cls, _name in ((_Space, "Space"), (_Discrete, "Discrete"), (_MultiBinary, "MultiBinary"),
                    (_MultiDiscrete, "MultiDiscrete"), (_Box, "Box")):
    _cls.__name__ = _cls.__qualname__ = _name
del _cls, _name

STANDINS = types.SimpleNamespace(Space=_Space, Discrete=_Discrete, MultiBinary=_MultiBinary, MultiDiscrete=_MultiDiscrete,
                                 Box=_Box, batch_space=_batch_space, np_random=_standin_np_random)

try:  # Gymnasium's own objects when it is installed: isinstance checks and the checker need them.
    from gymnasium.spaces import Box, Discrete, MultiBinary, MultiDiscrete, Space
    from gymnasium.utils.seeding import np_random as seeding_np_random
    from gymnasium.vector.utils import batch_space

    HAS_GYMNASIUM = True
except ImportError:  # pragma: no cover - depends on what is installed
    Space, Discrete, MultiBinary, MultiDiscrete, Box = _Space, _Discrete, _MultiBinary, _MultiDiscrete, _Box
    batch_space = _batch_space
    seeding_np_random = _standin_np_random
    HAS_GYMNASIUM = False
