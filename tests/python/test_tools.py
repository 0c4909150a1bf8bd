"""uavnav.World (clearances against closed forms and the CLI), uavnav.plan, uavnav.train and
uavnav.bench (the CLI's library calls), with their bad-input errors."""
import csv
import json
import os
import tempfile
import unittest

import numpy as np

import uavnav
from testing_support import TEST_SCENARIO, TRAIN_SCENARIO, run_cli, source

ONE_SPHERE = """name: one_sphere
bounds: {min: [0, 0, 0], max: [60, 60, 30]}
min_altitude: 0.5
start: [10, 10, 5]
goal: [50, 50, 10]
static_obstacles:
  - {name: ball, shape: sphere, radius: 2.0, position: [30, 30, 10]}
dynamic_obstacles:
  - name: mover
    shape: sphere
    radius: 1.0
    trajectory: {type: circular, center: [20, 40, 10], radius: 3, angular_speed: 0.5}
"""


class WorldClearance(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.scenario = os.path.join(cls.tmp.name, "one_sphere.yaml")
        with open(cls.scenario, "w") as f:
            f.write(ONE_SPHERE)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_closed_form_sphere(self):
        world = uavnav.World(self.scenario)
        self.assertEqual(world.active, ["ball", "mover"])
        # Far from the mover (centre within 3 m of (20, 40, 10)): the ball decides.
        self.assertAlmostEqual(world.clearance([30, 30, 15], radius=0.5), 5 - 2 - 0.5, places=12)
        self.assertAlmostEqual(world.clearance([30, 30, 11], radius=0.5), 1 - 2 - 0.5, places=12)
        ball = world.clearances([36, 30, 10], radius=0.25)[0]
        self.assertEqual((ball["name"], ball["shape"], ball["dynamic"]), ("ball", "sphere", False))
        self.assertAlmostEqual(ball["clearance"], 6 - 2 - 0.25, places=12)
        np.testing.assert_allclose(ball["nearest_point"], [32, 30, 10], atol=1e-12)

    def test_moving_obstacle_and_batches(self):
        world = uavnav.World(self.scenario)
        # circular: centre + 3 (cos ωt, sin ωt, 0), phase 0.
        for t in (0.0, 1.0, 2.5):
            centre = np.array([20 + 3 * np.cos(0.5 * t), 40 + 3 * np.sin(0.5 * t), 10])
            np.testing.assert_allclose(world.positions(t)[1], centre, atol=1e-12)
            point = centre + [0, 0, 4]
            self.assertAlmostEqual(world.clearances(point, 0.3, t)[1]["clearance"], 4 - 1 - 0.3,
                                   places=12)
        points = np.array([[30, 30, 15], [30, 30, 11], [5, 5, 5]], dtype=np.float64)
        batch = world.clearance(points, radius=0.5, t=1.0)
        self.assertEqual(batch.shape, (3,))
        for p, c in zip(points, batch):
            self.assertEqual(c, world.clearance(p, radius=0.5, t=1.0))

    def test_equals_the_cli(self):
        for seed in (None, 7):
            args = ["clearance", "--scenario", TEST_SCENARIO, "--time", "3.5", "--point",
                    "30,30,7.5", "--radius", "0.3"]
            if seed is not None:
                args += ["--seed", str(seed)]
            cli = run_cli(*args)
            world = uavnav.World(TEST_SCENARIO, seed=seed)
            self.assertEqual(world.clearance([30, 30, 7.5], 0.3, 3.5), cli["min_clearance"])
            ours = world.clearances([30, 30, 7.5], 0.3, 3.5)
            self.assertEqual([o["name"] for o in ours], [o["name"] for o in cli["obstacles"]])
            for o, c in zip(ours, cli["obstacles"]):
                self.assertEqual(o["clearance"], c["clearance"])
                np.testing.assert_array_equal(o["nearest_point"], c["nearest_point"])
        self.assertLess(len(uavnav.World(TEST_SCENARIO, seed=7).active),
                        len(uavnav.World(TEST_SCENARIO).active))  # 7 of the 8 moving ones

    def test_generated_layout_equals_the_cli(self):
        # A generator scenario: the episode's generated layout, as `uavnav clearance --seed`.
        generated = source("configs", "scenarios", "generated_test.yaml")
        cli = run_cli("clearance", "--scenario", generated, "--seed", "1000000", "--time", "3.5",
                      "--point", "30,30,7.5", "--radius", "0.3")
        world = uavnav.World(generated, seed=1000000)
        self.assertEqual(world.clearance([30, 30, 7.5], 0.3, 3.5), cli["min_clearance"])
        ours = world.clearances([30, 30, 7.5], 0.3, 3.5)
        self.assertEqual([o["name"] for o in ours], [o["name"] for o in cli["obstacles"]])
        self.assertEqual([o["clearance"] for o in ours], [o["clearance"] for o in cli["obstacles"]])
        with self.assertRaisesRegex(ValueError, "generates its layouts: pass seed="):
            uavnav.World(generated)

    def test_bad_input(self):
        world = uavnav.World(self.scenario)
        with self.assertRaisesRegex(ValueError, "uav_radius|radius"):
            world.clearance([1, 1, 1], radius=-1.0)
        with self.assertRaisesRegex(ValueError, "^t: must be finite"):
            world.clearance([1, 1, 1], t=float("nan"))
        with self.assertRaisesRegex(ValueError, r"expected shape \(3,\) or \(n, 3\), got \(2,\)"):
            world.clearance([1, 1])
        with self.assertRaisesRegex(ValueError, "non-finite"):
            world.clearance([1, float("inf"), 1])
        with self.assertRaisesRegex(ValueError, "dtype"):
            world.clearance(["a", "b", "c"])
        with self.assertRaisesRegex(ValueError, "seed"):
            uavnav.World(self.scenario, seed=-3)
        with self.assertRaises(FileNotFoundError):
            uavnav.World(os.path.join(self.tmp.name, "missing.yaml"))
        bad = os.path.join(self.tmp.name, "bad.yaml")
        with open(bad, "w") as f:
            f.write(ONE_SPHERE.replace("radius: 2.0", "radius: -2.0"))
        with self.assertRaisesRegex(ValueError, f"^{bad}: static_obstacles\\[0\\]\\.radius: "):
            uavnav.World(bad)


class Plan(unittest.TestCase):
    def test_rrtstar_reference_path(self):
        result = uavnav.plan(TEST_SCENARIO, max_iterations=3000, time=30, seed=3)
        self.assertEqual(result["status"], "solved")
        self.assertEqual(result["planner"], "rrtstar")
        w = result["waypoints"]
        self.assertEqual(w.shape[1], 3)
        np.testing.assert_array_equal(w[0], [10, 10, 5])
        np.testing.assert_array_equal(w[-1], [50, 50, 10])
        self.assertAlmostEqual(result["length"], np.linalg.norm(np.diff(w, axis=0), axis=1).sum(),
                               places=9)
        self.assertGreaterEqual(result["min_clearance"], 2.0 - 1e-9)
        self.assertGreater(result["length"], np.linalg.norm(w[-1] - w[0]))  # around obstacles
        again = uavnav.plan(TEST_SCENARIO, max_iterations=3000, time=30, seed=3)
        np.testing.assert_array_equal(again["waypoints"], w)  # an iteration budget repeats

    def test_bad_input(self):
        with self.assertRaisesRegex(ValueError, "^plan: planner: .*no_such"):
            uavnav.plan(TEST_SCENARIO, planner="no_such")
        with self.assertRaisesRegex(ValueError, "time_limit_s"):
            uavnav.plan(TEST_SCENARIO, time=0)


def write_small_training_config(folder, episodes=3):
    env = os.path.join(folder, "env.yaml")
    with open(env, "w") as f:
        f.write("profile: hybrid\nobservation: extended27\nmax_steps: 40\n")
    path = os.path.join(folder, "train.yaml")
    with open(path, "w") as f:
        f.write(f"scenario: {TRAIN_SCENARIO}\nenv: env.yaml\nepisodes: {episodes}\n"
                "checkpoint_every: 2\n"
                "agent: {algorithm: sac, actor_hidden: [16, 16], critic_hidden: [16, 16], batch_size: 32}\n"
                "trainer: {seed: 5, replay_capacity: 1000, learning_starts: 50}\n")
    return path


class Train(unittest.TestCase):
    def test_small_run(self):
        with tempfile.TemporaryDirectory() as tmp:
            config = write_small_training_config(tmp)
            out = os.path.join(tmp, "run")
            seen = []
            files = uavnav.train(config, out, progress=seen.append)
            self.assertEqual([p["episode"] for p in seen], [0, 1, 2])
            self.assertTrue(all(p["episodes"] == 3 for p in seen))
            self.assertTrue(0 < seen[-1]["env_steps"] <= 3 * 40)  # max_steps 40
            with open(files["log_csv"]) as f:
                rows = list(csv.DictReader(f))
            self.assertEqual([int(r["episode"]) for r in rows], [0, 1, 2])
            self.assertEqual([r["outcome"] for r in rows], [p["outcome"] for p in seen])
            self.assertEqual(int(rows[-1]["env_steps"]), seen[-1]["env_steps"])
            policy = uavnav.load_policy(files["final_model"])
            self.assertEqual((policy.algorithm, policy.observation_dim), ("sac", 27))
            # The folder holds a run now: refused without resume, as the CLI does.
            with self.assertRaisesRegex(ValueError, "--resume|resume"):
                uavnav.train(config, out)

    def test_progress_exception_stops_the_run(self):
        with tempfile.TemporaryDirectory() as tmp:
            config = write_small_training_config(tmp, episodes=5)

            def stop(progress):
                if progress["episode"] == 1:
                    raise KeyError("stop here")

            with self.assertRaisesRegex(KeyError, "stop here"):
                uavnav.train(config, os.path.join(tmp, "run"), progress=stop)
            with open(os.path.join(tmp, "run", "train_log.csv")) as f:
                self.assertEqual(len(f.readlines()), 1 + 2)  # header, episodes 0 and 1

    def test_bad_configs(self):
        with tempfile.TemporaryDirectory() as tmp:
            with self.assertRaises(FileNotFoundError):
                uavnav.train(os.path.join(tmp, "missing.yaml"), os.path.join(tmp, "run"))
            config = write_small_training_config(tmp)
            with open(config, "a") as f:
                f.write("episodez: 3\n")
            with self.assertRaisesRegex(ValueError, f"^{config}: episodez"):
                uavnav.train(config, os.path.join(tmp, "run"))


class Bench(unittest.TestCase):
    def test_tiny_benchmark(self):
        with tempfile.TemporaryDirectory() as tmp:
            config = os.path.join(tmp, "bench.yaml")
            with open(config, "w") as f:
                f.write(f"scenario: {TEST_SCENARIO}\nepisodes: 3\nseed: 1000000\n"
                        f"supervisor: {source('configs', 'supervisor.yaml')}\nmethods:\n"
                        f"  - {{name: hybrid/straight, controller: straight, env: {source('configs', 'env', 'hybrid.yaml')}}}\n"
                        f"  - {{name: hybrid/sac, checkpoint: {os.path.join(tmp, 'none.ckpt')}, env: {source('configs', 'env', 'hybrid.yaml')}}}\n")
            summary = uavnav.bench(config, os.path.join(tmp, "out"), threads=2)
            self.assertEqual(summary["episodes"], 3)
            self.assertEqual(list(summary["methods"]), ["hybrid/straight"])
            self.assertIn("hybrid/sac", summary["skipped"])
            with open(os.path.join(tmp, "out", "summary.json")) as f:
                self.assertEqual(json.load(f), summary)
            straight = uavnav.evaluate(controller="straight", episodes=3, reference=False)
            self.assertEqual(summary["methods"]["hybrid/straight"]["collision_rate"],
                             straight["metrics"]["collision_rate"])


if __name__ == "__main__":
    unittest.main()
