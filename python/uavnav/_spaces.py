"""A small stand-in for gymnasium.spaces.Box, used when gymnasium is not importable."""

import numpy as np


class Box:
    """A box [low, high] in R^shape with gymnasium.spaces.Box's common interface.

    Attributes: low, high (arrays of `shape`), shape (tuple), dtype (numpy dtype).
    sample() draws uniformly from the space's own generator (seed() reseeds it).
    """

    def __init__(self, low, high, shape, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        self.shape = tuple(int(s) for s in shape)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        """Reseeds sample(); returns [seed] as Gymnasium does."""
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A uniform draw in [low, high], of `shape` and `dtype`."""
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        """True when x has the space's shape and lies within [low, high]."""
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape
                and self.dtype == other.dtype and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high))
