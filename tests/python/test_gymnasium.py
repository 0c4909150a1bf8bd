"""With gymnasium importable, uavnav's envs are gymnasium.Env / gymnasium.vector.VectorEnv with
gymnasium.spaces.Box spaces, and "uavnav/UavNav-v0" is registered. Debian has no gymnasium, so
this runs against tests/python/gymnasium_stub (the few Gymnasium 1.x names uavnav uses) in a
subprocess; without the stub, the fallback Box is checked."""
import os
import subprocess
import sys
import textwrap
import unittest

import numpy as np

import uavnav
from testing_support import TEST_SCENARIO

STUB = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gymnasium_stub")

CHECK = textwrap.dedent(f"""
    import gymnasium, numpy as np, uavnav
    assert uavnav._gym is gymnasium
    spec = gymnasium.registry["uavnav/UavNav-v0"]
    assert spec.entry_point == "uavnav:UavNavEnv", spec.entry_point
    assert spec.vector_entry_point == "uavnav:VectorEnv", spec.vector_entry_point
    env = gymnasium.make("uavnav/UavNav-v0", scenario={TEST_SCENARIO!r})
    assert isinstance(env, gymnasium.Env) and isinstance(env, uavnav.UavNavEnv)
    assert isinstance(env.observation_space, gymnasium.spaces.Box)
    assert isinstance(env.action_space, gymnasium.spaces.Box)
    assert env.observation_space.shape == (15,) and env.observation_space.dtype == np.float32
    obs, info = env.reset(seed=1000000)
    assert env.unwrapped._np_random is not None and info["seed"] == 1000000
    direct = uavnav.UavNavEnv(scenario={TEST_SCENARIO!r})
    assert (direct.reset(seed=1000000)[0] == obs).all()
    a = env.action_space.sample()
    assert (env.step(a)[0] == direct.step(a)[0]).all()
    venv = gymnasium.make_vec("uavnav/UavNav-v0", num_envs=3, scenario={TEST_SCENARIO!r})
    assert isinstance(venv, gymnasium.vector.VectorEnv)
    assert venv.metadata["autoreset_mode"] is gymnasium.vector.AutoresetMode.NEXT_STEP
    assert isinstance(venv.single_action_space, gymnasium.spaces.Box)
    assert venv.action_space.shape == (3, 3)
    venv.reset(seed=4)
    assert venv._np_random is not None
    venv.step(venv.action_space.sample())
    print("ok")
""")


class WithGymnasium(unittest.TestCase):
    def test_registration_and_classes(self):
        env = dict(os.environ)
        env["PYTHONPATH"] = STUB + os.pathsep + env.get("PYTHONPATH", "")
        out = subprocess.run([sys.executable, "-c", CHECK], capture_output=True, text=True, env=env)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertEqual(out.stdout.strip(), "ok")


class WithoutGymnasium(unittest.TestCase):
    @unittest.skipIf(uavnav._gym is not None, "gymnasium is installed")
    def test_fallback_box(self):
        env = uavnav.UavNavEnv(scenario=TEST_SCENARIO)
        space = env.action_space
        self.assertIsInstance(space, uavnav._spaces.Box)
        self.assertEqual((space.shape, space.dtype), ((3,), np.float32))
        space.seed(3)
        a = space.sample()
        space.seed(3)
        np.testing.assert_array_equal(a, space.sample())
        self.assertTrue(space.contains(a))
        self.assertFalse(space.contains(np.full(3, 2, np.float32)))
        self.assertFalse(space.contains(np.zeros(4, np.float32)))
        self.assertIs(env.unwrapped, env)


if __name__ == "__main__":
    unittest.main()
