"""Paths and helpers shared by the Python tests (ctest sets the environment variables)."""
import json
import os
import subprocess

import numpy as np

SOURCE_DIR = os.environ.get(
    "UAVNAV_SOURCE_DIR", os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..")))
BINARY_DIR = os.environ.get("UAVNAV_BINARY_DIR", os.path.join(SOURCE_DIR, "build"))
CLI = os.environ.get("UAVNAV_CLI", os.path.join(BINARY_DIR, "apps", "uavnav"))
ENV_TRACE = os.environ.get("UAVNAV_ENV_TRACE",
                           os.path.join(BINARY_DIR, "tests", "python", "uavnav_env_trace"))
PYTHON = os.environ.get("UAVNAV_PYTHON", "/usr/bin/python3")


def source(*parts):
    """A path in the source tree."""
    return os.path.join(SOURCE_DIR, *parts)


TEST_SCENARIO = source("configs", "scenarios", "paper_test.yaml")
TRAIN_SCENARIO = source("configs", "scenarios", "paper_train.yaml")
HYBRID_ENV = source("configs", "env", "hybrid.yaml")
EXTENDED_ENV = source("configs", "env", "hybrid_extended27.yaml")
SUPERVISOR = source("configs", "supervisor.yaml")
HYBRID_SAC = source("models", "hybrid_sac.ckpt")


def run_cli(*args):
    """Runs build/apps/uavnav in the source folder (its default files are relative to it) with
    `args` plus --json and returns the parsed JSON."""
    out = subprocess.run([CLI, *args, "--json"], capture_output=True, text=True, cwd=SOURCE_DIR)
    if out.returncode != 0:
        raise AssertionError(f"{CLI} {' '.join(args)}: exit {out.returncode}: {out.stderr}")
    return json.loads(out.stdout)


def fixed_actions(count, seed):
    """`count` float32 actions in [-1, 1]^3 from a seeded generator (the same every run)."""
    return np.random.default_rng(seed).uniform(-1.0, 1.0, (count, 3)).astype(np.float32)
