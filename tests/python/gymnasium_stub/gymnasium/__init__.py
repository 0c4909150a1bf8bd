"""A stand-in for the parts of Gymnasium 1.x that uavnav uses (Debian has no gymnasium and PyPI
is not reachable here): Env, spaces.Box, register/registry/make, vector.VectorEnv,
vector.AutoresetMode, utils.seeding.np_random. Only for tests/python/test_gymnasium.py, which
checks that uavnav plugs into them; it is not Gymnasium."""
import importlib

from . import spaces, utils, vector  # noqa: F401

registry = {}


class EnvSpec:
    def __init__(self, id, entry_point, vector_entry_point=None, **kwargs):
        self.id = id
        self.entry_point = entry_point
        self.vector_entry_point = vector_entry_point
        self.kwargs = kwargs


def register(id, entry_point, vector_entry_point=None, **kwargs):
    registry[id] = EnvSpec(id, entry_point, vector_entry_point, **kwargs)


def _load(entry_point):
    module, attr = entry_point.split(":")
    return getattr(importlib.import_module(module), attr)


def make(id, **kwargs):
    spec = registry[id]
    env = _load(spec.entry_point)(**kwargs)
    env.spec = spec
    return env


def make_vec(id, num_envs=1, vectorization_mode="vector_entry_point", **kwargs):
    return _load(registry[id].vector_entry_point)(num_envs=num_envs, **kwargs)


class Env:
    spec = None
    metadata = {"render_modes": []}
    render_mode = None
    _np_random = None
    _np_random_seed = None

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._np_random, self._np_random_seed = utils.seeding.np_random(seed)

    def step(self, action):
        raise NotImplementedError

    @property
    def unwrapped(self):
        return self
