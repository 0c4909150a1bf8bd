"""uavnav.VectorEnv: Gymnasium vector semantics (batched arrays, next-step autoreset, infos with
masks), equality with n single envs, independence of the thread count, bad input."""
import unittest

import numpy as np

import uavnav
from testing_support import HYBRID_ENV, TEST_SCENARIO, fixed_actions


def goal_seeking_actions(steps, n, seed):
    # Half the envs fly roughly at the goal (collisions end episodes early), half at random.
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1, 1, (steps, n, 3))
    actions[:, ::2] = np.array([0.9, 0.9, -0.7]) + rng.normal(0, 0.1, (steps, (n + 1) // 2, 3))
    return actions.astype(np.float32)


class NextStepAutoreset(unittest.TestCase):
    N = 4
    STEPS = 1100  # > 2 episodes of 500 steps: every env resets at least twice

    def run_vector(self, threads, supervisor=None):
        venv = uavnav.VectorEnv(self.N, scenario=TEST_SCENARIO, env=HYBRID_ENV,
                                supervisor=supervisor, threads=threads)
        obs, infos = venv.reset(seed=1000000)
        history = [(obs, None, None, None, infos)]
        for a in goal_seeking_actions(self.STEPS, self.N, 3):
            history.append(venv.step(a))
        return venv, history

    def test_equals_n_single_envs(self):
        _, history = self.run_vector(threads=2)
        actions = goal_seeking_actions(self.STEPS, self.N, 3)
        ends = resets = 0
        for i in range(self.N):
            env = uavnav.UavNavEnv(scenario=TEST_SCENARIO, env=HYBRID_ENV)
            obs, info = env.reset(seed=1000000 + i)
            np.testing.assert_array_equal(history[0][0][i], obs)
            self.assertEqual(history[0][4]["seed"][i], 1000000 + i)
            episode = 0
            pending_reset = False
            for t in range(self.STEPS):
                v_obs, v_rew, v_term, v_trunc, v_info = history[t + 1]
                if pending_reset:
                    # Next-step autoreset: this step's action is ignored, env i starts its next
                    # episode, S + i + k·n.
                    episode += 1
                    obs, info = env.reset(seed=1000000 + i + episode * self.N)
                    reward, terminated, truncated = 0.0, False, False
                    self.assertTrue(v_info["_seed"][i])
                    self.assertEqual(v_info["seed"][i], info["seed"])
                    resets += 1
                else:
                    obs, reward, terminated, truncated, info = env.step(actions[t, i])
                    if "_seed" in v_info:
                        self.assertFalse(v_info["_seed"][i])
                np.testing.assert_array_equal(v_obs[i], obs, err_msg=f"env {i} step {t}")
                self.assertEqual(v_rew[i], reward)
                self.assertEqual(v_term[i], terminated)
                self.assertEqual(v_trunc[i], truncated)
                self.assertEqual(v_info["outcome"][i], info["outcome"])
                self.assertEqual(v_info["clearance"][i], info["clearance"])
                pending_reset = terminated or truncated
                if pending_reset:
                    ends += 1
                    self.assertTrue(v_info["_episode"][i])
                    self.assertEqual(v_info["episode"]["return"][i], info["episode"]["return"])
                    self.assertEqual(v_info["episode"]["steps"][i], info["episode"]["steps"])
                    self.assertEqual(v_info["episode"]["outcome"][i], info["episode"]["outcome"])
                elif "_episode" in v_info:
                    self.assertFalse(v_info["_episode"][i])
        self.assertGreaterEqual(resets, 2 * self.N)
        self.assertGreater(ends, 2 * self.N)  # collisions end some episodes early

    def test_thread_count_does_not_matter(self):
        for supervisor in (None, True):
            _, one = self.run_vector(threads=1, supervisor=supervisor)
            venv, two = self.run_vector(threads=2, supervisor=supervisor)
            self.assertEqual(venv.threads, 2)
            for a, b in zip(one, two):
                np.testing.assert_array_equal(a[0], b[0])
                for k in (1, 2, 3):
                    if a[k] is not None:
                        np.testing.assert_array_equal(a[k], b[k])
                np.testing.assert_array_equal(a[4]["maneuver"], b[4]["maneuver"])
            if supervisor:
                self.assertTrue(any(h[4]["supervised"].any() for h in two))

    def test_batched_types(self):
        venv = uavnav.VectorEnv(3, scenario=TEST_SCENARIO)
        self.assertEqual(venv.num_envs, 3)
        self.assertEqual(venv.single_observation_space.shape, (15,))
        self.assertEqual(venv.single_action_space.shape, (3,))
        self.assertEqual(venv.observation_space.shape, (3, 15))
        self.assertEqual(venv.action_space.shape, (3, 3))
        self.assertIn(str(venv.metadata["autoreset_mode"]).lower().split(".")[-1],
                      ("next_step", "nextstep"))
        obs, infos = venv.reset(seed=[5, 9, 2])
        self.assertEqual(obs.shape, (3, 15))
        self.assertEqual(obs.dtype, np.float32)
        np.testing.assert_array_equal(infos["seed"], [5, 9, 2])
        obs, rew, term, trunc, infos = venv.step(venv.action_space.sample())
        self.assertEqual((obs.shape, rew.shape, term.shape, trunc.shape), ((3, 15), (3,), (3,), (3,)))
        self.assertEqual((rew.dtype, term.dtype, trunc.dtype), (np.float64, np.bool_, np.bool_))
        for key in ("outcome", "clearance", "supervised", "maneuver", "trigger"):
            self.assertEqual(len(infos[key]), 3)
            self.assertTrue(infos["_" + key].all())
        # Unseeded resets continue each env's own sequence: seed + n.
        _, infos = venv.reset()
        np.testing.assert_array_equal(infos["seed"], [8, 12, 5])
        _, infos = venv.reset(seed=np.array([1, 2, 3]))
        np.testing.assert_array_equal(infos["seed"], [1, 2, 3])
        _, infos = venv.reset(seed=np.uint64(7))
        np.testing.assert_array_equal(infos["seed"], [7, 8, 9])

    def test_actions_in_any_layout_or_dtype_step_alike(self):
        # float32 C-order arrays take a fast path; everything else goes through NumPy's
        # conversion: both must fly the same actions.
        actions = np.random.default_rng(4).uniform(-1, 1, (3, 3)).astype(np.float32)
        wide = np.zeros((3, 6), np.float32)
        wide[:, ::2] = actions
        forms = (actions, actions.astype(np.float64), np.asfortranarray(actions), wide[:, ::2],
                 actions.tolist(), actions.astype(actions.dtype.newbyteorder()))
        results = []
        for form in forms:
            venv = uavnav.VectorEnv(3, scenario=TEST_SCENARIO)
            venv.reset(seed=11)
            results.append(venv.step(form))
        for r in results[1:]:
            np.testing.assert_array_equal(r[0], results[0][0])
            np.testing.assert_array_equal(r[1], results[0][1])


class RecycledOutputs(unittest.TestCase):
    """A step's arrays are reused at the next step only when the caller dropped them."""

    ACTIONS = np.random.default_rng(8).uniform(-1, 1, (40, 4, 3)).astype(np.float32)

    def reference(self):
        venv = uavnav.VectorEnv(4, scenario=TEST_SCENARIO, env={"max_steps": 15})
        venv.reset(seed=21)
        return [copy_step(venv.step(a)) for a in self.ACTIONS]

    def test_outputs_the_caller_holds_never_change(self):
        venv = uavnav.VectorEnv(4, scenario=TEST_SCENARIO, env={"max_steps": 15})
        venv.reset(seed=21)
        held = [venv.step(a) for a in self.ACTIONS]  # every step's tuple kept
        for got, want in zip(held, self.reference()):
            assert_steps_equal(self, got, want)

    def test_dropped_outputs_are_reused_and_refilled(self):
        venv = uavnav.VectorEnv(4, scenario=TEST_SCENARIO, env={"max_steps": 15})
        venv.reset(seed=21)
        ids = set()
        for k, (a, want) in enumerate(zip(self.ACTIONS, self.reference())):
            step = venv.step(a)
            assert_steps_equal(self, step, want)
            ids.add(id(step[0]))
            obs, rew, term, _, infos = step
            # What a caller may do to arrays it then drops: none of it may reach a later step.
            if k % 4 == 0:
                obs.shape = (obs.size,)
            if k % 4 == 1:
                rew.flags.writeable = False
            if k % 4 == 2:
                infos["_outcome"][:] = False
                term.dtype = np.uint8
            del step, obs, rew, term, infos
        self.assertLess(len(ids), len(self.ACTIONS) // 2)  # obs mostly the same array again


def copy_step(step):
    obs, rew, term, trunc, infos = step
    return (obs.copy(), rew.copy(), term.copy(), trunc.copy(),
            {k: (v.copy() if isinstance(v, np.ndarray) else
                 {kk: vv.copy() for kk, vv in v.items()}) for k, v in infos.items()})


def assert_steps_equal(test, got, want):
    for k in range(4):
        np.testing.assert_array_equal(got[k], want[k])
        test.assertEqual(got[k].dtype, want[k].dtype)
    test.assertEqual(sorted(got[4]), sorted(want[4]))
    for key, value in want[4].items():
        if isinstance(value, dict):
            for kk, vv in value.items():
                np.testing.assert_array_equal(got[4][key][kk], vv)
        else:
            np.testing.assert_array_equal(got[4][key], value)


class BadInput(unittest.TestCase):
    def setUp(self):
        self.venv = uavnav.VectorEnv(2, scenario=TEST_SCENARIO)

    def test_step_before_reset(self):
        with self.assertRaisesRegex(RuntimeError, "reset"):
            self.venv.step(np.zeros((2, 3)))

    def test_wrong_shapes_and_dtypes(self):
        self.venv.reset(seed=1)
        for actions, message in ((np.zeros((2, 2)), r"expected shape \(2, 3\), got \(2, 2\)"),
                                 (np.zeros(3), r"got \(3,\)"),
                                 (np.zeros((3, 3)), r"got \(3, 3\)"),
                                 (np.zeros((2, 3), complex), "dtype complex128"),
                                 ([["a"] * 3] * 2, "dtype <U1")):
            with self.assertRaisesRegex(ValueError, message):
                self.venv.step(actions)
        with self.assertRaisesRegex(ValueError, r"^actions\[1\]: UavNavEnv::Step: action has a non-finite entry$"):
            self.venv.step(np.array([[0, 0, 0], [0, np.nan, 0]]))
        self.assertEqual([self.venv.state(i)["steps"] for i in range(2)], [0, 0])
        for seed in ([1], [1, 2, 3], -1, [1, -2]):
            with self.assertRaisesRegex(ValueError, "seed"):
                self.venv.reset(seed=seed)
        for n in (0, 65536):
            with self.assertRaisesRegex(ValueError, r"num_envs: must be in \[1, 65535\]"):
                uavnav.VectorEnv(n)
        with self.assertRaisesRegex(ValueError, "threads"):
            uavnav.VectorEnv(2, threads=0)

    def test_action_of_a_resetting_env_is_ignored(self):
        venv = uavnav.VectorEnv(2, scenario=TEST_SCENARIO, env={"max_steps": 3})
        venv.reset(seed=1)
        for _ in range(3):
            _, _, _, trunc, _ = venv.step(np.zeros((2, 3)))
        self.assertTrue(trunc.all())
        # Both envs reset on this step, so a NaN action is ignored, not an error.
        obs, rew, term, trunc, infos = venv.step(np.full((2, 3), np.nan))
        np.testing.assert_array_equal(rew, [0.0, 0.0])
        np.testing.assert_array_equal(infos["seed"], [3, 4])


if __name__ == "__main__":
    unittest.main()
