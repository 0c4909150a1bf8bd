"""`cmake --install` puts the package into <prefix>/<UAVNAV_PYTHON_INSTALL_DIR> and the data
folder (configs/, models/) into <prefix>/share/uavnav, and the installed package finds its
default files there from any folder (no source tree needed); the default files are looked up as
the CLI looks them up (working folder, then the data folder, which UAVNAV_DATA_DIR and
set_data_dir override)."""
import os
import shutil
import subprocess
import sys
import tempfile
import textwrap
import unittest

from testing_support import BINARY_DIR, SOURCE_DIR


def python_dir():
    """The package's folder under a prefix, as CMake installs it (tests/python/CMakeLists.txt)."""
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    return os.environ.get("UAVNAV_PYTHON_INSTALL_DIR", os.path.join("lib", version, "site-packages"))


class Installed(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.prefix = tempfile.mkdtemp()
        subprocess.run(["cmake", "--install", BINARY_DIR, "--prefix", cls.prefix], check=True,
                       capture_output=True)
        cls.site = os.path.join(cls.prefix, python_dir())
        cls.folder = tempfile.mkdtemp()  # an empty working folder, outside the source tree

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.prefix)
        shutil.rmtree(cls.folder)

    def run_python(self, code, **env_vars):
        env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "UAVNAV_DATA_DIR")}
        env["PYTHONPATH"] = self.site
        env.update(env_vars)
        return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                              text=True, env=env, cwd=self.folder)

    def test_import_from_a_fresh_prefix(self):
        self.assertTrue(os.path.isfile(os.path.join(self.site, "uavnav", "__init__.py")))
        out = self.run_python("""
            import os, uavnav
            print(os.path.dirname(uavnav.__file__))
            print(uavnav.DATA_DIR)
            print(uavnav.data_dir())
            env = uavnav.UavNavEnv()
            obs, info = env.reset(seed=1)
            print(env.scenario.name, obs.shape[0], uavnav.World().active[0])
            print(uavnav.model_path("navigator_sac"))
        """)
        self.assertEqual(out.returncode, 0, out.stderr)
        package, data, in_effect, summary, model = out.stdout.split("\n")[:5]
        self.assertEqual(package, os.path.join(self.site, "uavnav"))
        self.assertEqual(data, os.path.join(self.prefix, "share", "uavnav"))
        self.assertEqual(in_effect, data)
        self.assertEqual(summary, "paper_train 15 pillar_a")
        self.assertEqual(model, os.path.join(data, "models", "navigator_sac.ckpt"))

    def test_the_working_folder_comes_first_then_the_override(self):
        # UavNavEnv()'s default scenario: the working folder's own configs/ wins over the data
        # folder's; with none there, UAVNAV_DATA_DIR's is used, and set_data_dir's over that.
        own = os.path.join(self.folder, "configs", "scenarios")
        other = os.path.join(self.folder, "other")
        os.makedirs(os.path.join(other, "configs", "scenarios"))
        empty = os.path.join(SOURCE_DIR, "configs", "scenarios", "empty.yaml")
        shutil.copy(empty, os.path.join(other, "configs", "scenarios", "paper_train.yaml"))
        code = """
            import uavnav
            print(uavnav.UavNavEnv(env={}).scenario.name)
            uavnav.set_data_dir(uavnav.DATA_DIR)
            print(uavnav.UavNavEnv(env={}).scenario.name)
        """
        out = self.run_python(code, UAVNAV_DATA_DIR=other)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertEqual(out.stdout.split(), ["empty", "paper_train"])
        os.makedirs(own)
        try:
            shutil.copy(empty, os.path.join(own, "paper_train.yaml"))
            out = self.run_python(code, UAVNAV_DATA_DIR=other)
            self.assertEqual(out.returncode, 0, out.stderr)
            self.assertEqual(out.stdout.split(), ["empty", "empty"])
        finally:
            shutil.rmtree(os.path.join(self.folder, "configs"))
        shutil.rmtree(other)

    def test_a_default_in_neither_folder_names_both(self):
        out = self.run_python("""
            import uavnav
            try:
                uavnav.find_data_file("configs", "nothing.yaml")
            except FileNotFoundError as e:
                print(e)
            try:
                uavnav.set_data_dir("/nonexistent")
            except ValueError as e:
                print(e)
        """)
        self.assertEqual(out.returncode, 0, out.stderr)
        data = os.path.join(self.prefix, "share", "uavnav")
        self.assertEqual(out.stdout.split("\n")[:2], [
            f"configs/nothing.yaml: not in the working folder {os.path.realpath(self.folder)} "
            f"nor in the data folder {data} (the installation); give the file, or the data "
            "folder with --data-dir DIR or UAVNAV_DATA_DIR",
            "set_data_dir: not a folder: '/nonexistent'"])


if __name__ == "__main__":
    unittest.main()
