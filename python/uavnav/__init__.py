"""uavnav for Python: the navigation environment (Gymnasium API), a vectorized environment
stepped on C++ threads, the safety supervisor, trained policies, evaluation, training, FCL
clearances and the OMPL planner of the uavnav C++ library.

    import uavnav
    env = uavnav.UavNavEnv()                       # configs/scenarios/paper_train.yaml
    obs, info = env.reset(seed=1000000)            # the C++ episode 1000000
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Files (scenario, env, supervisor, checkpoints) are paths; relative ones are relative to the
working directory. `None` picks the project's own file, looked up as the CLI looks up its
defaults (find_data_file): in the working directory, else in the data folder (set_data_dir(),
else $UAVNAV_DATA_DIR, else DATA_DIR: <prefix>/share/uavnav when installed, <build>/share/uavnav
in a build). model_path("navigator_sac") finds a shipped model the same way. Bad input raises
ValueError, a missing file FileNotFoundError, each with the library's one-line message.
"""

import json
import os

import numpy as np

from . import _uavnav
from ._paths import DATA_DIR
from ._spaces import Box as _FallbackBox

try:  # Gymnasium is optional: without it the spaces are uavnav's own small Box.
    import gymnasium as _gym
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None

__all__ = ["UavNavEnv", "VectorEnv", "Policy", "load_policy", "evaluate", "train", "bench",
           "World", "plan", "load_scenario", "data_path", "find_data_file", "model_path",
           "data_dir", "set_data_dir", "version", "DATA_DIR", "ENV_ID"]

#: The Gymnasium id this package registers when gymnasium is importable.
ENV_ID = "uavnav/UavNav-v0"
_TRAIN_SCENARIO = os.path.join("configs", "scenarios", "paper_train.yaml")
_TEST_SCENARIO = os.path.join("configs", "scenarios", "paper_test.yaml")
_DEFAULT_ENV = os.path.join("configs", "env", "hybrid.yaml")
_DEFAULT_SUPERVISOR = os.path.join("configs", "supervisor.yaml")
_DEFAULT_BENCH = os.path.join("configs", "bench.yaml")

# The package's own data folder, for the library's lookups (core/data_files.h) too.
_uavnav.set_installed_data_dir(DATA_DIR)


def version():
    """The build, as `uavnav --version`: version, git commit, build type, compiler, SIMD flags."""
    return _uavnav.version()


def data_dir():
    """The data folder in effect: set_data_dir()'s, else $UAVNAV_DATA_DIR, else DATA_DIR."""
    return _uavnav.data_dir()[0]


def set_data_dir(folder):
    """Uses `folder` as the data folder (as `uavnav --data-dir`); None goes back to the default.
    Raises ValueError when it is not a folder."""
    _uavnav.set_data_dir("" if folder is None else os.fspath(folder))


def data_path(*parts):
    """A path under the data folder, e.g. data_path("configs", "scenarios", "paper_test.yaml")."""
    return os.path.join(data_dir(), *parts)


def find_data_file(*parts):
    """A default file, e.g. find_data_file("configs", "bench.yaml"): the path from the working
    directory when it is there, else in the data folder (the CLI's order, docs/cli.md). Raises
    FileNotFoundError naming both places when it is in neither."""
    return _uavnav.find_data_file(os.path.join(*parts))


def model_path(name):
    """A shipped model by name, e.g. model_path("navigator_sac") -> .../models/navigator_sac.ckpt
    (as `uavnav eval --model`); a name with its extension (.ckpt, .policy) is taken as it is."""
    name = os.fspath(name)
    if not name.endswith((".ckpt", ".policy")):
        name += ".ckpt"
    return find_data_file("models", name)


def load_scenario(path):
    """Loads and validates a scenario YAML file (DESIGN §2)."""
    return _uavnav.load_scenario(os.fspath(path))


def _scenario(scenario, default):
    if scenario is None:
        scenario = find_data_file(default)
    if isinstance(scenario, _uavnav.Scenario):
        return scenario
    return load_scenario(scenario)


def _point(p):
    """None, or (x, y, z) as a list of floats."""
    return None if p is None else [float(x) for x in p]


def _env_config(env, checkpoint=None, disturbances=None):
    """None: configs/env/hybrid.yaml; a path; a dict of EnvConfig fields (others default).
    disturbances: None (the env's block), a file or a dict of the block's keys (DESIGN §12)."""
    if env is None:
        config = _uavnav.load_env_config(find_data_file(_DEFAULT_ENV))
    elif isinstance(env, _uavnav.EnvConfig):
        config = env
    elif isinstance(env, dict):
        config = _uavnav.env_config_from_yaml(json.dumps(env), "env")
    else:
        config = _uavnav.load_env_config(os.fspath(env))
    if checkpoint is not None:
        config = _uavnav.apply_checkpoint_env(config, os.fspath(checkpoint))
    if isinstance(disturbances, dict):
        config = _uavnav.with_disturbances_yaml(config, json.dumps(disturbances), "disturbances")
    elif disturbances is not None:
        config = _uavnav.with_disturbances_file(config, os.fspath(disturbances))
    return config


def _supervisor_config(supervisor):
    """None/False: none; True: configs/supervisor.yaml; a path; a dict of fields."""
    if supervisor is None or supervisor is False:
        return None
    if supervisor is True:
        return _uavnav.load_supervisor_config(find_data_file(_DEFAULT_SUPERVISOR))
    if isinstance(supervisor, _uavnav.SupervisorConfig):
        return supervisor
    if isinstance(supervisor, dict):
        return _uavnav.supervisor_config_from_yaml(json.dumps(supervisor), "supervisor")
    return _uavnav.load_supervisor_config(os.fspath(supervisor))


def _box(shape):
    if _gym is not None:
        return _gym.spaces.Box(low=-1.0, high=1.0, shape=shape, dtype=np.float32)
    return _FallbackBox(-1.0, 1.0, shape, np.float32)


def _threads(threads, num_envs):
    if threads is None:
        threads = os.cpu_count() or 1
    return min(int(threads), max(1, int(num_envs)))  # the library refuses threads < 1


_EnvBase = _gym.Env if _gym is not None else object


class UavNavEnv(_uavnav.Env, _EnvBase):
    """The navigation MDP of DESIGN §3 (hybrid::UavNavEnv) with Gymnasium's API.

    Args:
        scenario: scenario file (default: configs/scenarios/paper_train.yaml, the training
            scenario; pass configs/scenarios/paper_test.yaml for the test episodes).
        env: env config file, a dict of its keys (absent keys take the built-in defaults), or
            None for configs/env/hybrid.yaml (as `uavnav eval`).
        supervisor: None (no supervisor), True (configs/supervisor.yaml), a file or a dict:
            every step then goes through the SafetySupervisor, which may fly an emergency
            maneuver instead of the action (and flies one for a non-finite action).
        checkpoint: apply the env settings this checkpoint was trained with (profile,
            observation, goal_reward) onto `env`, so that its policy's input matches.
        start, goal: fly another mission, (x, y, z) in metres: replaces the scenario's start /
            goal (on a generator scenario its drawn mission, before sampling), checked as
            `uavnav eval --start/--goal` (inside the bounds, above min_altitude, 4 m clear).
        disturbances: fly outside the perfect simulator (DESIGN §12, docs/disturbances.md): a
            file (e.g. configs/disturbances/realistic.yaml) or a dict of the block's keys
            ({"wind": 1.5, "latency": 1}), replacing the env's block, as `--disturbances`.

    reset(seed=S) flies the C++ episode S (UavNavEnv::Reset(S), the CLI's episode S); a later
    reset() without a seed continues S+1, S+2, ... (so reset(seed=1000000) and then reset()
    walk through `uavnav eval`'s test episodes); the first reset without any seed takes one
    from OS entropy, as Gymnasium does. info: outcome ("running", "success", "collision",
    "timeout"), clearance (min clearance now, m), supervised (the supervisor flew this step),
    maneuver (its name, else None), trigger, and "seed" after reset; when the episode ends,
    info["episode"] holds its statistics. Observations are float32 arrays in [-1, 1].
    """

    metadata = {"render_modes": []}
    render_mode = None
    spec = None

    def __init__(self, scenario=None, env=None, supervisor=None, checkpoint=None,
                 render_mode=None, start=None, goal=None, disturbances=None):
        if render_mode is not None:
            raise ValueError(f"render_mode: UavNavEnv does not render, got {render_mode!r}")
        self.scenario = _scenario(scenario, _TRAIN_SCENARIO)
        if start is not None or goal is not None:
            self.scenario = self.scenario.with_mission(_point(start), _point(goal))
        self.config = _env_config(env, checkpoint, disturbances)
        _uavnav.Env.__init__(self, self.scenario, self.config, _supervisor_config(supervisor))
        self.observation_space = _box((self.observation_dim,))
        self.action_space = _box((3,))

    def reset(self, *, seed=None, options=None):
        """(observation, info); see the class doc for seeding."""
        if _gym is not None and seed is not None:
            _gym.Env.reset(self, seed=seed)  # seeds self.np_random as Gymnasium envs do
        return _uavnav.Env.reset(self, seed, options)

    # step() is the C++ method itself: no Python frame per step.

    def render(self):
        """No rendering (use `uavnav eval --record` and the viewer)."""
        return None

    def close(self):
        """Nothing to release."""

    if _gym is None:
        @property
        def unwrapped(self):
            return self


_VectorBase = _gym.vector.VectorEnv if _gym is not None else object


class VectorEnv(_uavnav.VectorEnv, _VectorBase):
    """num_envs UavNavEnvs stepped in C++ on `threads` threads (default: every core), the GIL
    released while they step. Gymnasium's vector API: batched observations (n, dim) float32,
    rewards (n,), terminations and truncations (n,) bool, and infos as a dict of batched arrays
    with "_key" masks.

    Autoreset: Gymnasium 1.x's default "next-step" mode (metadata["autoreset_mode"]). The step
    on which env i ends returns its final observation with terminated[i] or truncated[i] set
    (and infos["episode"] / infos["_episode"]); the next step() ignores actions[i], resets env i
    and returns its first observation with reward 0 (infos["seed"] / infos["_seed"]).

    Seeding: reset(seed=S) starts env i on episode S + i; its later episodes are S + i + n,
    S + i + 2n, ... (so the n envs never fly the same episode); a list gives each env its seed.
    Results do not depend on the thread count. Arguments as UavNavEnv.
    """

    render_mode = None

    def __init__(self, num_envs, scenario=None, env=None, supervisor=None, checkpoint=None,
                 threads=None, start=None, goal=None, disturbances=None):
        self.scenario = _scenario(scenario, _TRAIN_SCENARIO)
        if start is not None or goal is not None:
            self.scenario = self.scenario.with_mission(_point(start), _point(goal))
        self.config = _env_config(env, checkpoint, disturbances)
        _uavnav.VectorEnv.__init__(self, int(num_envs), self.scenario, self.config,
                                   _supervisor_config(supervisor), _threads(threads, num_envs))
        self.single_observation_space = _box((self.observation_dim,))
        self.single_action_space = _box((3,))
        self.observation_space = _box((self.num_envs, self.observation_dim))
        self.action_space = _box((self.num_envs, 3))
        mode = getattr(getattr(_gym, "vector", None), "AutoresetMode", None)
        self.metadata = {"autoreset_mode": mode.NEXT_STEP if mode is not None else "next_step"}
        self.closed = False

    def reset(self, *, seed=None, options=None):
        """(observations (n, dim), infos)."""
        if _gym is not None and isinstance(seed, int):
            self._np_random, self._np_random_seed = _gym.utils.seeding.np_random(seed)
        return _uavnav.VectorEnv.reset(self, seed, options)

    def render(self):
        return None

    def close(self, **kwargs):
        self.closed = True

    if _gym is None:
        @property
        def unwrapped(self):
            return self


class Policy(_uavnav.Policy):
    """A trained agent (SAC, TD3, DDPG checkpoint): act(observation, deterministic=True) maps an
    observation (dim,) or a batch (b, dim) to action(s) in [-1, 1]^3, float32. Deterministic:
    the policy mean, as `uavnav eval` flies it. reset(seed) seeds the stochastic (SAC) samples
    as the C++ evaluation does for episode `seed`. metadata: what the checkpoint records
    (env.profile, env.observation, ...); make the env with checkpoint=path to match it.
    """

    def __repr__(self):
        return (f"Policy({self.path!r}, algorithm={self.algorithm!r}, "
                f"observation_dim={self.observation_dim})")


def load_policy(path):
    """Loads a checkpoint written by `uavnav train` (e.g. models/hybrid_sac.ckpt)."""
    return Policy(os.fspath(path))


def _eval_file(name, value, default=None):
    """A path argument of evaluate(): as `uavnav eval`, which reads files, not objects."""
    if value is None:
        return find_data_file(default) if default is not None else ""
    if isinstance(value, (str, bytes, os.PathLike)):
        return os.fsdecode(value)
    raise ValueError(f"evaluate: {name}: expected a file path (as uavnav eval reads), got "
                     f"{type(value).__name__}")


def evaluate(checkpoint=None, controller=None, scenario=None, env=None, episodes=100,
             seed=1000000, supervisor=False, threads=None, reference=True, start=None, goal=None,
             disturbances=None):
    """`uavnav eval` as a function: the same library call (hybrid::RunEval) and the same JSON,
    as a dict {method, scenario, seed, reference_path_length, [reference], metrics,
    [supervisor]} plus "episodes", one dict per episode. Give a checkpoint or a baseline
    controller (straight, random, potential_field, rrtstar_tracker). Files are paths, as the
    CLI's flags: scenario (default configs/scenarios/paper_test.yaml), env (default
    configs/env/hybrid.yaml with the checkpoint's recorded env settings, as the CLI without
    --env; a given env file is used as it is, as --env), supervisor: False/None (off), True
    (on, the built-in configs/supervisor.yaml values, as --supervisor on) or a supervisor
    config file (--supervisor-config), start / goal (x, y, z) another mission (--start,
    --goal), disturbances a disturbances file (--disturbances). Episode i is seeded seed + i;
    results do not depend on threads.
    """
    if (checkpoint is None) == (controller is None):
        raise ValueError("evaluate: give exactly one of checkpoint and controller")
    supervised = supervisor is not None and supervisor is not False
    # True: the built-in supervisor config, as `uavnav eval --supervisor on` without a file.
    supervisor_file = ""
    if supervised and supervisor is not True:
        supervisor_file = _eval_file("supervisor", supervisor)
    text, episode_list = _uavnav.evaluate(
        controller=controller or "", checkpoint=_eval_file("checkpoint", checkpoint),
        scenario=_eval_file("scenario", scenario, _TEST_SCENARIO),
        env=_eval_file("env", env, _DEFAULT_ENV), env_given=env is not None,
        supervisor=supervised, supervisor_config=supervisor_file,
        episodes=int(episodes), seed=int(seed), threads=_threads(threads, int(episodes)),
        reference=bool(reference), start=_point(start), goal=_point(goal),
        disturbances=_eval_file("disturbances", disturbances, None))
    result = json.loads(text)
    result["episodes"] = episode_list
    return result


def train(config, out, seed=None, resume=False, progress=None):
    """`uavnav train`: trains as the config file says, writing into folder `out`
    (train_log.csv, checkpoint.ckpt, model.ckpt, ...). progress: None or a callable that gets a
    dict per episode (episode, episodes, env_steps, return, outcome, reward_ma50, ...). Ctrl-C
    stops between episodes. Returns the output file paths."""
    return _uavnav.train(os.fspath(config), os.fspath(out), -1 if seed is None else int(seed),
                         bool(resume), progress)


def bench(config=None, out=None, threads=None):
    """`uavnav bench`: every method of the config (default: configs/bench.yaml, found as the
    other defaults) on the same episodes; writes summary.json, summary.md and episodes.csv into
    `out` and returns summary.json's content."""
    if out is None:
        raise ValueError("bench: out: give the output folder")
    config = find_data_file(_DEFAULT_BENCH) if config is None else config
    return json.loads(_uavnav.bench(os.fspath(config), os.fspath(out),
                                    int(threads or os.cpu_count() or 1)))


class World(_uavnav.World):
    """The obstacles of a scenario at time t, with exact FCL clearances (geometry::World).

    World(scenario=None, seed=None): every obstacle of the file at its file phase (as
    `uavnav clearance`), or the active subset and phases of episode `seed`.
    clearance(point, radius=0, t=0): smallest surface-to-surface distance (m, negative depth
    when overlapping) of a sphere at point (3,), or (n,) for points (n, 3).
    clearances(point, radius, t): per obstacle; positions(t): centres (k, 3).
    """

    def __init__(self, scenario=None, seed=None):
        _uavnav.World.__init__(self, _scenario(scenario, _TEST_SCENARIO), seed)


def plan(scenario=None, planner="rrtstar", time=1.0, seed=1, max_iterations=0,
         safety_distance=2.0, uav_radius=0.3, monotone_altitude=False):
    """`uavnav plan`: an OMPL reference path around the static obstacles. Returns status,
    planner, length, planning_time, first_solution_time, iterations, min_clearance and
    waypoints (k, 3). RRT* and PRM* repeat exactly with max_iterations > 0."""
    return _uavnav.plan(_scenario(scenario, _TEST_SCENARIO), planner, float(time), int(seed),
                        int(max_iterations), float(safety_distance), float(uav_radius),
                        bool(monotone_altitude))


if _gym is not None:
    if ENV_ID not in _gym.registry:
        try:
            _gym.register(id=ENV_ID, entry_point="uavnav:UavNavEnv",
                          vector_entry_point="uavnav:VectorEnv")
        except TypeError:  # gymnasium < 1.0 has no vector entry points
            _gym.register(id=ENV_ID, entry_point="uavnav:UavNavEnv")
