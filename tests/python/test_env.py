"""uavnav.UavNavEnv: the Gymnasium API contract, seeding, step-for-step equality with the C++
env (uavnav_env_trace), and bad input."""
import os
import subprocess
import tempfile
import unittest

import numpy as np

import uavnav
from testing_support import (ENV_TRACE, EXTENDED_ENV, HYBRID_ENV, SUPERVISOR, TEST_SCENARIO,
                             TRAIN_SCENARIO, fixed_actions)


def cpp_trace(scenario, env, supervisor, first_seed, episodes, actions):
    """Runs the C++ env on `actions`; returns {seed: (reset_obs, [steps])} with every number
    parsed from C's exact hex floats."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "actions.txt")
        with open(path, "w") as f:
            for a in actions:
                # float32 values are exact in repr(float(x)), so C reads back the same floats.
                f.write(" ".join(repr(float(x)) for x in a) + "\n")
        out = subprocess.run([ENV_TRACE, scenario, env or "-", supervisor or "-", str(first_seed),
                              str(episodes), path], check=True, capture_output=True, text=True)
    trace = {}
    for line in out.stdout.splitlines():
        fields = line.split()
        if fields[0] == "reset":
            seed = int(fields[1])
            trace[seed] = (np.array([float.fromhex(x) for x in fields[2:]], dtype=np.float32), [])
            continue
        seed = int(fields[0])
        trace[seed][1].append({
            "reward": float.fromhex(fields[2]), "terminated": fields[3] == "1",
            "truncated": fields[4] == "1", "supervised": fields[5] == "1",
            "maneuver": int(fields[6]),
            "obs": np.array([float.fromhex(x) for x in fields[7:]], dtype=np.float32)})
    return trace


MANEUVERS = ["left_turn", "right_turn", "dive", "tilt", "climb"]


class ApiContract(unittest.TestCase):
    def setUp(self):
        self.env = uavnav.UavNavEnv(scenario=TEST_SCENARIO)

    def test_spaces(self):
        env = self.env
        self.assertEqual(env.observation_space.shape, (15,))  # hybrid.yaml: paper15
        self.assertEqual(env.action_space.shape, (3,))
        for space in (env.observation_space, env.action_space):
            self.assertEqual(space.dtype, np.float32)
            np.testing.assert_array_equal(space.low, -np.ones(space.shape, np.float32))
            np.testing.assert_array_equal(space.high, np.ones(space.shape, np.float32))
        a = env.action_space.sample()
        self.assertEqual(a.shape, (3,))
        self.assertEqual(a.dtype, np.float32)
        self.assertTrue(np.all(np.abs(a) <= 1))
        self.assertEqual(uavnav.UavNavEnv(env=EXTENDED_ENV).observation_space.shape, (27,))

    def test_reset_and_step_types(self):
        obs, info = self.env.reset(seed=3)
        self.assertIsInstance(obs, np.ndarray)
        self.assertEqual(obs.dtype, np.float32)
        self.assertEqual(obs.shape, (15,))
        self.assertTrue(np.all(np.abs(obs) <= 1))
        self.assertEqual(info["seed"], 3)
        self.assertEqual(info["outcome"], "running")
        result = self.env.step(np.zeros(3, np.float32))
        self.assertEqual(len(result), 5)
        obs, reward, terminated, truncated, info = result
        self.assertEqual(obs.dtype, np.float32)
        self.assertIsInstance(reward, float)
        self.assertIs(terminated, False)
        self.assertIs(truncated, False)
        self.assertEqual(set(info), {"outcome", "clearance", "supervised", "maneuver", "trigger"})
        self.assertIs(info["supervised"], False)
        self.assertIsNone(info["maneuver"])
        # info["clearance"] is the env's minimum clearance after the step.
        self.assertEqual(info["clearance"], self.env.state()["min_clearance"])

    def test_accepts_lists_float64_and_ints(self):
        outs = []
        for action in ([0.5, -0.25, 0.0], np.array([0.5, -0.25, 0.0]),
                       np.array([0.5, -0.25, 0.0], np.float32), (0.5, -0.25, 0)):
            self.env.reset(seed=11)
            outs.append(self.env.step(action)[0])
        for o in outs[1:]:
            np.testing.assert_array_equal(o, outs[0])
        self.env.reset(seed=11)
        self.env.step(np.array([1, 0, 0], np.int64))  # ints are converted

    def test_episode_ends_with_one_outcome_and_statistics(self):
        self.env.reset(seed=1000000)
        total, steps = 0.0, 0
        while True:
            _, reward, terminated, truncated, info = self.env.step([0.0, 0.0, -1.0])  # hover
            total += reward
            steps += 1
            if terminated or truncated:
                break
        self.assertTrue(truncated)  # hovering at the start never arrives nor collides
        self.assertEqual(steps, 500)
        self.assertEqual(info["outcome"], "timeout")
        episode = info["episode"]
        self.assertEqual(episode["steps"], 500)
        self.assertEqual(episode["outcome"], "timeout")
        self.assertEqual(episode["seed"], 1000000)
        self.assertAlmostEqual(episode["return"], total, places=9)
        self.assertEqual(episode, self.env.episode_info())
        with self.assertRaisesRegex(RuntimeError, "ended|finished|Reset"):
            self.env.step([0.0, 0.0, 0.0])

    def test_step_before_reset(self):
        with self.assertRaises(RuntimeError):
            uavnav.UavNavEnv().step([0.0, 0.0, 0.0])

    def test_default_scenario_is_the_training_scenario(self):
        self.assertEqual(uavnav.UavNavEnv().scenario.name, "paper_train")
        self.assertEqual(uavnav.UavNavEnv(scenario=TRAIN_SCENARIO).scenario.name, "paper_train")

    def test_render_mode_is_refused(self):
        with self.assertRaisesRegex(ValueError, "render_mode"):
            uavnav.UavNavEnv(render_mode="human")


class Seeding(unittest.TestCase):
    def rollout(self, env, steps=60, seed=None):
        obs, info = env.reset(seed=seed)
        observations, rewards = [obs], []
        for a in fixed_actions(steps, 5):
            obs, reward, terminated, truncated, _ = env.step(a)
            observations.append(obs)
            rewards.append(reward)
            if terminated or truncated:
                break
        return info["seed"], np.array(observations), np.array(rewards)

    def test_same_seed_same_episode(self):
        a = self.rollout(uavnav.UavNavEnv(scenario=TEST_SCENARIO), seed=42)
        b = self.rollout(uavnav.UavNavEnv(scenario=TEST_SCENARIO), seed=42)
        np.testing.assert_array_equal(a[1], b[1])
        np.testing.assert_array_equal(a[2], b[2])
        c = self.rollout(uavnav.UavNavEnv(scenario=TEST_SCENARIO), seed=43)
        self.assertFalse(np.array_equal(a[1], c[1]))  # other active obstacles and phases

    def test_unseeded_reset_continues_the_sequence(self):
        env = uavnav.UavNavEnv(scenario=TEST_SCENARIO)
        first = self.rollout(env, seed=1000000)
        second = self.rollout(env)
        third = self.rollout(env)
        self.assertEqual((first[0], second[0], third[0]), (1000000, 1000001, 1000002))
        again = self.rollout(uavnav.UavNavEnv(scenario=TEST_SCENARIO), seed=1000001)
        np.testing.assert_array_equal(second[1], again[1])

    def test_first_unseeded_reset_draws_a_seed(self):
        seeds = {uavnav.UavNavEnv().reset()[1]["seed"] for _ in range(3)}
        self.assertEqual(len(seeds), 3)  # from OS entropy: equal seeds have probability ~2^-62
        env = uavnav.UavNavEnv()
        s = env.reset()[1]["seed"]
        self.assertEqual(env.reset()[1]["seed"], s + 1)

    def test_bad_seeds(self):
        env = uavnav.UavNavEnv()
        for seed in (-1, 2 ** 64, 1.5, "3"):
            with self.assertRaisesRegex(ValueError, "seed"):
                env.reset(seed=seed)
        env.reset(seed=2 ** 64 - 1)  # the largest uint64 is fine
        self.assertEqual(env.reset(seed=np.int64(12))[1]["seed"], 12)  # NumPy integers too
        with self.assertRaisesRegex(ValueError, "seed"):
            env.reset(seed=True)
        with self.assertRaisesRegex(ValueError, "options"):
            env.reset(seed=1, options={"start": [0, 0, 0]})
        env.reset(seed=1, options={})


class EqualToCpp(unittest.TestCase):
    """The Python env, step for step, against the C++ env (tests/python/env_trace.cpp) on the
    same seeds and actions: observations, rewards, flags and supervisor decisions bit-equal."""

    def compare(self, env_file, supervisor, actions, episodes=3, first_seed=1000000,
                env_arg=None):
        trace = cpp_trace(TEST_SCENARIO, env_file, supervisor, first_seed, episodes, actions)
        env = uavnav.UavNavEnv(scenario=TEST_SCENARIO, env=env_arg if env_arg is not None else env_file,
                               supervisor=supervisor)
        supervised = terminations = 0
        for e in range(episodes):
            seed = first_seed + e
            reset_obs, steps = trace[seed]
            obs, info = env.reset(seed=seed) if e == 0 else env.reset()
            self.assertEqual(info["seed"], seed)
            np.testing.assert_array_equal(obs, reset_obs)
            for k, expected in enumerate(steps):
                obs, reward, terminated, truncated, info = env.step(actions[k % len(actions)])
                np.testing.assert_array_equal(obs, expected["obs"], err_msg=f"seed {seed} step {k}")
                self.assertEqual(reward, expected["reward"], f"seed {seed} step {k}")
                self.assertEqual((terminated, truncated),
                                 (expected["terminated"], expected["truncated"]))
                self.assertEqual(info["supervised"], expected["supervised"])
                maneuver = MANEUVERS[expected["maneuver"]] if expected["maneuver"] >= 0 else None
                self.assertEqual(info["maneuver"], maneuver)
                supervised += info["supervised"]
            self.assertTrue(terminated or truncated)
            terminations += terminated
        return supervised, terminations

    def test_random_actions_built_in_defaults(self):
        self.compare(None, None, fixed_actions(4096, 7), env_arg={})

    def test_random_actions_extended27(self):
        self.compare(EXTENDED_ENV, None, fixed_actions(4096, 8))

    @staticmethod
    def at_the_goal():
        # Roughly at the goal at 5 m, through the obstacles that cut the start-goal line.
        rng = np.random.default_rng(9)
        return (np.array([0.9, 0.9, -0.7]) + rng.normal(0, 0.1, (600, 3))).astype(np.float32)

    def test_collisions(self):
        _, terminations = self.compare(HYBRID_ENV, None, self.at_the_goal(), episodes=4)
        self.assertGreater(terminations, 0)

    def test_supervised_flight(self):
        supervised, _ = self.compare(HYBRID_ENV, SUPERVISOR, self.at_the_goal(), episodes=4)
        self.assertGreater(supervised, 0)

    def test_action_repeat(self):
        # A decision of 5 physics substeps, the supervisor deciding before each of them.
        with tempfile.TemporaryDirectory() as tmp:
            env_file = os.path.join(tmp, "repeat5.yaml")
            with open(env_file, "w") as f:
                f.write("action_repeat: 5\nmax_steps: 100\ngoal_reward: difference\n")
            self.assertEqual(uavnav.UavNavEnv(env=env_file).config.action_repeat, 5)
            supervised, _ = self.compare(env_file, SUPERVISOR, self.at_the_goal(), episodes=3)
            self.assertGreater(supervised, 0)
            self.compare(env_file, None, fixed_actions(100, 4), episodes=2)


class BadInput(unittest.TestCase):
    def setUp(self):
        self.env = uavnav.UavNavEnv(scenario=TEST_SCENARIO)
        self.env.reset(seed=1)

    def test_wrong_shapes_and_dtypes(self):
        for action, message in (([0.0, 0.0], r"expected shape \(3,\), got \(2,\)"),
                                (np.zeros((1, 3)), r"expected shape \(3,\), got \(1, 3\)"),
                                (np.zeros(4, np.float32), r"got \(4,\)"),
                                (["a", "b", "c"], "dtype <U1"),
                                (np.zeros(3, complex), "dtype complex128"),
                                (np.zeros(3, bool), "dtype bool"),
                                ({"x": 1}, "action"),
                                (None, "action")):
            with self.assertRaisesRegex(ValueError, message, msg=repr(action)):
                self.env.step(action)
        # Nothing was stepped.
        self.assertEqual(self.env.state()["steps"], 0)

    def test_nan_action_without_supervisor(self):
        for bad in (np.nan, np.inf, -np.inf):
            with self.assertRaisesRegex(ValueError, "^UavNavEnv::Step: action has a non-finite entry$"):
                self.env.step([0.0, bad, 0.0])
        self.assertEqual(self.env.state()["steps"], 0)

    def test_nan_action_goes_to_the_supervisor(self):
        env = uavnav.UavNavEnv(scenario=TEST_SCENARIO, supervisor=True)
        env.reset(seed=1)
        _, _, _, _, info = env.step([np.nan, 0.0, 0.0])
        self.assertTrue(info["supervised"])
        self.assertEqual(info["trigger"], "non_finite_action")
        self.assertIn(info["maneuver"], MANEUVERS)

    def test_bad_files(self):
        with tempfile.TemporaryDirectory() as tmp:
            missing = os.path.join(tmp, "missing.yaml")
            with self.assertRaisesRegex(FileNotFoundError,
                                        f"^{missing}: cannot read file: No such file or directory$"):
                uavnav.UavNavEnv(scenario=missing)
            with self.assertRaises(FileNotFoundError):
                uavnav.UavNavEnv(env=missing)
            with self.assertRaises(FileNotFoundError):
                uavnav.UavNavEnv(supervisor=missing)
            with self.assertRaises(FileNotFoundError):
                uavnav.UavNavEnv(checkpoint=os.path.join(tmp, "missing.ckpt"))
            bad_env = os.path.join(tmp, "env.yaml")
            with open(bad_env, "w") as f:
                f.write("dt: -0.1\n")
            with self.assertRaisesRegex(ValueError, f"^{bad_env}: dt: must be > 0, got -0.1$"):
                uavnav.UavNavEnv(env=bad_env)
            with open(bad_env, "w") as f:
                f.write("no_such_key: 1\n")
            with self.assertRaisesRegex(ValueError, "no_such_key"):
                uavnav.UavNavEnv(env=bad_env)
        with self.assertRaisesRegex(ValueError, "^env: max_steps: must be >= 1, got 0$"):
            uavnav.UavNavEnv(env={"max_steps": 0})
        with self.assertRaisesRegex(ValueError, "^supervisor: trigger_ratio"):
            uavnav.UavNavEnv(supervisor={"trigger_ratio": 2.0})

    def test_env_dict_is_the_yaml_file(self):
        env = uavnav.UavNavEnv(env={"observation": "extended27", "max_steps": 7})
        self.assertEqual(env.config.observation, "extended27")
        self.assertEqual(env.config.max_steps, 7)
        self.assertEqual(env.observation_space.shape, (27,))



class Missions(unittest.TestCase):
    """start= and goal= fly another mission, checked as `uavnav eval --start/--goal`."""

    def test_start_and_goal_replace_the_scenario_s(self):
        env = uavnav.UavNavEnv(scenario=TEST_SCENARIO, start=(50, 10, 5), goal=(10, 50, 10))
        np.testing.assert_array_equal(env.scenario.start, [50, 10, 5])
        np.testing.assert_array_equal(env.scenario.goal, [10, 50, 10])
        env.reset(seed=1000000)
        np.testing.assert_array_equal(env.state()["position"], [50, 10, 5])
        np.testing.assert_array_equal(env.goal, [10, 50, 10])

    def test_bad_points_are_keyed_errors(self):
        cases = [({"start": (20, 22, 15)}, "UavNavEnv: start: within 4 m of obstacle 'pillar_a'"),
                 ({"goal": (70, 22, 15)}, "UavNavEnv: goal: outside the bounds"),
                 ({"goal": (30, 55, 0.2)}, "UavNavEnv: goal: below min_altitude (0.5 m)"),
                 ({"start": (1, 2)}, "UavNavEnv: start: expected 3 numbers (x, y, z), got 2")]
        for kwargs, message in cases:
            with self.subTest(kwargs=kwargs):
                with self.assertRaises(ValueError) as caught:
                    uavnav.UavNavEnv(scenario=TEST_SCENARIO, **kwargs)
                self.assertIn(message, str(caught.exception))


class Disturbances(unittest.TestCase):
    """disturbances= (DESIGN §12) is the env file's block: the same flight as the C++ env with
    the block in its file, bit for bit; a file or a dict; keyed errors."""

    REALISTIC = os.path.join(os.path.dirname(TEST_SCENARIO), "..", "disturbances",
                             "realistic.yaml")

    def test_equal_to_the_cpp_env_with_the_block_in_its_file(self):
        actions = fixed_actions(300, 5)
        with tempfile.TemporaryDirectory() as tmp:
            env_file = os.path.join(tmp, "disturbed.yaml")
            with open(env_file, "w") as f:
                f.write("action_repeat: 5\nobservation: rays\nmax_steps: 60\n"
                        "disturbances: {position_noise: 0.1, latency: 2, wind: 0.75, "
                        "wind_gust: 0.5, track_loss: 0.1, response_time: 0.3}\n")
            trace = cpp_trace(TEST_SCENARIO, env_file, SUPERVISOR, 1000000, 2, actions)
        env = uavnav.UavNavEnv(
            scenario=TEST_SCENARIO, env={"action_repeat": 5, "observation": "rays", "max_steps": 60},
            supervisor=SUPERVISOR,
            disturbances={"position_noise": 0.1, "latency": 2, "wind": 0.75, "wind_gust": 0.5,
                          "track_loss": 0.1, "response_time": 0.3})
        self.assertEqual(env.config.disturbances["disturbances.latency"], "2")
        for e, seed in enumerate((1000000, 1000001)):
            reset_obs, steps = trace[seed]
            obs, _ = env.reset(seed=seed)
            np.testing.assert_array_equal(obs, reset_obs)
            for k, expected in enumerate(steps):
                obs, reward, _, _, info = env.step(actions[k % len(actions)])
                np.testing.assert_array_equal(obs, expected["obs"], err_msg=f"seed {seed} step {k}")
                self.assertEqual(reward, expected["reward"])
                self.assertEqual(info["supervised"], expected["supervised"])

    def test_a_file_and_the_perfect_default(self):
        self.assertEqual(uavnav.UavNavEnv(scenario=TEST_SCENARIO).config.disturbances, {})
        env = uavnav.UavNavEnv(scenario=TEST_SCENARIO, disturbances=self.REALISTIC)
        self.assertEqual(env.config.disturbances["disturbances.wind"], "0.75")
        vec = uavnav.VectorEnv(2, scenario=TEST_SCENARIO, disturbances={"wind": 1.0})
        self.assertEqual(vec.config.disturbances, {"disturbances.wind": "1"})

    def test_bad_blocks_are_keyed_errors(self):
        with self.assertRaisesRegex(ValueError, "disturbances.windy: unknown key"):
            uavnav.UavNavEnv(scenario=TEST_SCENARIO, disturbances={"windy": 1})
        with self.assertRaisesRegex(ValueError, "disturbances.latency: must be a whole number"):
            uavnav.UavNavEnv(scenario=TEST_SCENARIO, disturbances={"latency": 0.5})
        with self.assertRaisesRegex(FileNotFoundError, "no-such.yaml"):
            uavnav.UavNavEnv(scenario=TEST_SCENARIO, disturbances="no-such.yaml")


if __name__ == "__main__":
    unittest.main()
