"""uavnav.load_policy and uavnav.evaluate: a shipped policy flown from Python reproduces the
CLI's `uavnav eval` figures on the same seeds; act() shapes; bad checkpoints."""
import math
import os
import shutil
import tempfile
import unittest

import numpy as np

import uavnav
from testing_support import HYBRID_SAC, SUPERVISOR, TEST_SCENARIO, run_cli, source

EPISODES = 20
SEED = 1000000


def fly(policy, env, episodes, seed):
    """Episodes seed .. seed + episodes - 1 flown in Python: env.reset, policy.act, env.step."""
    infos = []
    for e in range(episodes):
        obs, _ = env.reset(seed=seed) if e == 0 else env.reset()
        policy.reset(seed + e)
        total = 0.0
        while True:
            obs, reward, terminated, truncated, info = env.step(policy.act(obs))
            total += reward
            if terminated or truncated:
                break
        infos.append((info["episode"], total))
    return infos


def metrics(episodes):
    """DESIGN §7 metrics of flown episodes (what hybrid::ComputeMetrics computes)."""
    n = len(episodes)
    ok = [e for e in episodes if e["outcome"] == "success"]
    clearances = sorted(e["min_clearance"] for e in episodes)
    return {
        "success_rate": len(ok) / n,
        "collision_rate": sum(e["outcome"] == "collision" for e in episodes) / n,
        "timeout_rate": sum(e["outcome"] == "timeout" for e in episodes) / n,
        "safety_violation_rate": sum(e["safety_violated"] for e in episodes) / n,
        "mean_return": sum(e["return"] for e in episodes) / n,
        "mean_path_length": sum(e["path_length"] for e in ok) / len(ok) if ok else None,
        "mean_time_to_goal": sum(e["time"] for e in ok) / len(ok) if ok else None,
        "min_clearance": {"mean": sum(clearances) / n, "min": clearances[0],
                          "p5": clearances[max(math.ceil(0.05 * n), 1) - 1]},
        "interventions_per_episode": sum(e["interventions"] for e in episodes) / n,
    }


class ReproducesCliEval(unittest.TestCase):
    def check(self, supervisor):
        args = ["eval", "--checkpoint", HYBRID_SAC, "--episodes", str(EPISODES), "--seed",
                str(SEED), "--quiet", "--no-reference", "--threads", "2"]
        if supervisor:
            args += ["--supervisor", "on", "--supervisor-config", SUPERVISOR]
        cli = run_cli(*args)["metrics"]
        policy = uavnav.load_policy(HYBRID_SAC)
        env = uavnav.UavNavEnv(scenario=TEST_SCENARIO, checkpoint=HYBRID_SAC,
                               supervisor=SUPERVISOR if supervisor else None)
        self.assertEqual(env.observation_space.shape, (27,))  # the checkpoint's extended27
        flown = fly(policy, env, EPISODES, SEED)
        for episode, total in flown:
            self.assertAlmostEqual(episode["return"], total, places=6)
        ours = metrics([e for e, _ in flown])
        self.assertGreater(ours["success_rate"], 0.5)  # a trained policy, not a trivial one
        for key, value in ours.items():
            if isinstance(value, dict):
                for k, v in value.items():
                    self.assertAlmostEqual(v, cli[key][k], places=9, msg=f"{key}.{k}")
            elif value is None:
                self.assertIsNone(cli[key])
            else:
                self.assertAlmostEqual(value, cli[key], places=9, msg=key)
        return ours

    def test_policy_alone(self):
        self.check(supervisor=False)

    def test_policy_with_supervisor(self):
        self.check(supervisor=True)

    def test_evaluate_is_the_cli(self):
        cli = run_cli("eval", "--checkpoint", HYBRID_SAC, "--episodes", "10", "--seed", str(SEED),
                      "--quiet", "--supervisor", "on")
        ours = uavnav.evaluate(checkpoint=HYBRID_SAC, episodes=10, seed=SEED, supervisor=True)
        for key in ("method", "scenario", "seed", "reference_path_length", "supervisor"):
            self.assertEqual(ours[key], cli[key], key)
        self.assertEqual(ours["method"], "hybrid/sac+supervisor")
        cli["metrics"].pop("ms_per_step")
        ours["metrics"].pop("ms_per_step")
        self.assertEqual(ours["metrics"], cli["metrics"])
        self.assertEqual(len(ours["episodes"]), 10)
        self.assertEqual([e["seed"] for e in ours["episodes"]], list(range(SEED, SEED + 10)))
        # A baseline by name, and threads do not change the figures.
        a = uavnav.evaluate(controller="straight", episodes=4, threads=1, reference=False)
        b = uavnav.evaluate(controller="straight", episodes=4, threads=2, reference=False)
        self.assertEqual(a["episodes"], b["episodes"])
        self.assertEqual(a["method"], "hybrid/straight")
        self.assertIsNone(a["reference_path_length"])

    def test_evaluate_prints_the_cli_json(self):
        # The whole JSON of `uavnav eval --json`, key for key (timing aside): on the generated
        # suite (general_sac.ckpt, a reference per layout) and with a supervisor config file.
        generated = source("configs", "scenarios", "generated_test.yaml")
        general = source("models", "general_sac.ckpt")
        runs = (
            (["--checkpoint", general, "--scenario", generated],
             dict(checkpoint=general, scenario=generated)),
            (["--checkpoint", HYBRID_SAC, "--supervisor", "on", "--supervisor-config", SUPERVISOR],
             dict(checkpoint=HYBRID_SAC, supervisor=SUPERVISOR)),
        )
        for cli_args, kwargs in runs:
            cli = run_cli("eval", *cli_args, "--episodes", "4", "--seed", str(SEED), "--quiet")
            ours = uavnav.evaluate(episodes=4, seed=SEED, **kwargs)
            episodes = ours.pop("episodes")
            for result in (cli, ours):
                self.assertGreater(result["metrics"].pop("ms_per_step"), 0)
            self.assertEqual(ours, cli)
            self.assertEqual([e["seed"] for e in episodes], list(range(SEED, SEED + 4)))
            self.assertEqual(sum(e["outcome"] == "success" for e in episodes) / 4,
                             cli["metrics"]["success_rate"])
        self.assertEqual(cli["method"], "hybrid/sac+supervisor")
        self.assertEqual(run_cli("eval", *runs[0][0], "--episodes", "1", "--quiet")["reference"],
                         "per_layout")


class Act(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.policy = uavnav.load_policy(HYBRID_SAC)

    def test_properties(self):
        p = self.policy
        self.assertEqual((p.algorithm, p.observation_dim, p.action_dim), ("sac", 27, 3))
        self.assertEqual(p.metadata["env.observation"], "extended27")
        self.assertEqual(p.metadata["env.profile"], "hybrid")

    def test_single_and_batched(self):
        rng = np.random.default_rng(0)
        batch = rng.uniform(-1, 1, (5, 27)).astype(np.float32)
        actions = self.policy.act(batch)
        self.assertEqual(actions.shape, (5, 3))
        self.assertEqual(actions.dtype, np.float32)
        self.assertTrue(np.all(np.abs(actions) <= 1))
        for i in range(5):
            np.testing.assert_array_equal(self.policy.act(batch[i]), actions[i])
        # float64 input is converted to the network's float32.
        np.testing.assert_array_equal(self.policy.act(batch.astype(np.float64)), actions)

    def test_stochastic_is_seeded(self):
        obs = np.zeros(27, np.float32)
        self.policy.reset(7)
        a = [self.policy.act(obs, deterministic=False) for _ in range(3)]
        self.policy.reset(7)
        b = [self.policy.act(obs, deterministic=False) for _ in range(3)]
        np.testing.assert_array_equal(a, b)
        self.assertFalse(np.array_equal(a[0], a[1]))
        mean = self.policy.act(obs)
        np.testing.assert_array_equal(mean, self.policy.act(obs, deterministic=True))

    def test_bad_observations(self):
        for obs, message in ((np.zeros(15), r"expected shape \(27,\) or \(batch, 27\)"),
                             (np.zeros((2, 26)), r"got \(2, 26\)"),
                             (np.zeros((1, 2, 27)), r"got \(1, 2, 27\)"),
                             (np.zeros(27, complex), "dtype complex128"),
                             ("obs", "observation")):
            with self.assertRaisesRegex(ValueError, message):
                self.policy.act(obs)


class BadCheckpoints(unittest.TestCase):
    def test_missing_and_corrupt(self):
        with tempfile.TemporaryDirectory() as tmp:
            missing = os.path.join(tmp, "missing.ckpt")
            with self.assertRaisesRegex(
                    FileNotFoundError,
                    f"^{missing}: cannot open checkpoint file \\(missing or unreadable\\)$"):
                uavnav.load_policy(missing)
            with self.assertRaises(FileNotFoundError):
                uavnav.evaluate(checkpoint=missing, episodes=1, reference=False)
            missing_yaml = os.path.join(tmp, "missing.yaml")
            for files in (dict(scenario=missing_yaml), dict(env=missing_yaml),
                          dict(supervisor=missing_yaml)):
                with self.assertRaisesRegex(FileNotFoundError, f"^{missing_yaml}: ", msg=files):
                    uavnav.evaluate(controller="straight", episodes=1, reference=False, **files)
            # evaluate() reads files, as `uavnav eval` does: a dict is refused by name.
            with self.assertRaisesRegex(ValueError, "^evaluate: env: expected a file path .* got dict$"):
                uavnav.evaluate(controller="straight", env={"max_steps": 3}, episodes=1)
            truncated = os.path.join(tmp, "truncated.ckpt")
            with open(HYBRID_SAC, "rb") as f:
                data = f.read()
            with open(truncated, "wb") as f:
                f.write(data[: len(data) // 2])
            with self.assertRaisesRegex(ValueError, f"^{truncated}: "):
                uavnav.load_policy(truncated)
            flipped = os.path.join(tmp, "flipped.ckpt")
            corrupt = bytearray(data)
            corrupt[len(data) // 2] ^= 0xFF
            with open(flipped, "wb") as f:
                f.write(bytes(corrupt))
            with self.assertRaisesRegex(ValueError, f"^{flipped}: checksum mismatch, the checkpoint is corrupt$"):
                uavnav.load_policy(flipped)
            not_a_checkpoint = os.path.join(tmp, "scenario.ckpt")
            shutil.copy(TEST_SCENARIO, not_a_checkpoint)
            with self.assertRaisesRegex(ValueError, not_a_checkpoint):
                uavnav.load_policy(not_a_checkpoint)
        with self.assertRaisesRegex(ValueError, "exactly one"):
            uavnav.evaluate(episodes=1)
        with self.assertRaisesRegex(ValueError, "episodes"):
            uavnav.evaluate(controller="straight", episodes=0, reference=False)
        with self.assertRaisesRegex(ValueError, "no_such_controller"):
            uavnav.evaluate(controller="no_such_controller", episodes=1, reference=False)
        # A policy whose observation does not match the env: the library's message.
        with self.assertRaisesRegex(ValueError, "expects 27 observations"):
            uavnav.evaluate(checkpoint=HYBRID_SAC, env=source("configs", "env", "hybrid.yaml"),
                            episodes=1, reference=False)


if __name__ == "__main__":
    unittest.main()
