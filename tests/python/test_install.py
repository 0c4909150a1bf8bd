"""`cmake --install` puts the package into <prefix>/lib/python3.X/site-packages and configs/ into
<prefix>/share/uavnav, and the installed package finds them (no source tree needed)."""
import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

from testing_support import BINARY_DIR


class Installed(unittest.TestCase):
    def test_import_from_a_fresh_prefix(self):
        with tempfile.TemporaryDirectory() as prefix:
            subprocess.run(["cmake", "--install", BINARY_DIR, "--prefix", prefix], check=True,
                           capture_output=True)
            version = f"python{sys.version_info.major}.{sys.version_info.minor}"
            site = os.path.join(prefix, "lib", version, "site-packages")
            self.assertTrue(os.path.isfile(os.path.join(site, "uavnav", "__init__.py")))
            env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
            env["PYTHONPATH"] = site
            code = textwrap.dedent("""
                import os, uavnav
                print(os.path.dirname(uavnav.__file__))
                print(uavnav.DATA_DIR)
                env = uavnav.UavNavEnv()
                obs, info = env.reset(seed=1)
                print(env.scenario.name, obs.shape[0], uavnav.World().active[0])
            """)
            out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                 env=env, cwd=prefix)
            self.assertEqual(out.returncode, 0, out.stderr)
            package, data, summary = out.stdout.split("\n")[:3]
            self.assertEqual(package, os.path.join(site, "uavnav"))
            self.assertEqual(data, os.path.join(prefix, "share", "uavnav"))
            self.assertEqual(summary, "paper_train 15 pillar_a")


if __name__ == "__main__":
    unittest.main()
