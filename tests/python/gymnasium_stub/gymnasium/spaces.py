import numpy as np


class Box:
    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, self.dtype)
        self.high = np.full(self.shape, high, self.dtype)
        self.np_random = np.random.default_rng(seed)

    def sample(self):
        return self.np_random.uniform(self.low, self.high).astype(self.dtype)
