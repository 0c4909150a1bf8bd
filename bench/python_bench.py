#!/usr/bin/env python3
"""The Python binding's speed targets (issue 15), as ratios measured in one run:

  1. one Python env.step <= 3 x the C++ BM_EnvStep (binding overhead bounded);
  2. VectorEnv(64) on both cores >= 1.5 x the single-core C++ step rate (env-steps/s).

Each repetition runs the C++ benchmark (build/bench/uavnav_bench, BM_EnvStep/extended27:0: the
test scenario, built-in EnvConfig, random actions, reset when an episode ends) and then the same
workload from Python, back to back, so that both see the same machine load. Reports every
repetition and the median/min/max of the ratios, wall and CPU time.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--repeats 5] [--seconds 0.5]
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import time

import numpy as np

import uavnav

SCENARIO = uavnav.data_path("configs", "scenarios", "paper_test.yaml")


def cpp_env_step(bench, seconds):
    """(wall ns, cpu ns) per step of BM_EnvStep/extended27:0."""
    out = subprocess.run([bench, "--benchmark_filter=BM_EnvStep/extended27:0$",
                          f"--benchmark_min_time={seconds}", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True)
    run = json.loads(out.stdout)["benchmarks"][0]
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[run["time_unit"]]
    return run["real_time"] * scale, run["cpu_time"] * scale


def python_env_step(seconds):
    """(wall ns, cpu ns) per env.step, the BM_EnvStep workload through uavnav.UavNavEnv."""
    env = uavnav.UavNavEnv(scenario=SCENARIO, env={})  # built-in EnvConfig, as BM_EnvStep
    actions = np.random.default_rng(20240601).uniform(-1, 1, (4096, 3)).astype(np.float32)
    env.reset(seed=0)
    steps = 0
    wall0, cpu0 = time.perf_counter(), time.thread_time()
    while time.perf_counter() - wall0 < seconds:
        for k in range(4096):
            _, _, terminated, truncated, _ = env.step(actions[k])
            if terminated or truncated:
                env.reset()
        steps += 4096
    return ((time.perf_counter() - wall0) / steps * 1e9,
            (time.thread_time() - cpu0) / steps * 1e9)


def vector_env_rate(num_envs, threads, seconds):
    """(env-steps/s wall, process cpu ns per env-step) of VectorEnv(num_envs, threads)."""
    venv = uavnav.VectorEnv(num_envs, scenario=SCENARIO, env={}, threads=threads)
    actions = np.random.default_rng(1).uniform(-1, 1, (64, num_envs, 3)).astype(np.float32)
    venv.reset(seed=0)
    steps = 0
    usage0 = resource.getrusage(resource.RUSAGE_SELF)
    wall0 = time.perf_counter()
    while time.perf_counter() - wall0 < seconds:
        for k in range(64):
            venv.step(actions[k])
        steps += 64 * num_envs
    wall = time.perf_counter() - wall0
    usage1 = resource.getrusage(resource.RUSAGE_SELF)
    cpu = (usage1.ru_utime - usage0.ru_utime) + (usage1.ru_stime - usage0.ru_stime)
    return steps / wall, cpu / steps * 1e9


def spread(values):
    return f"median {statistics.median(values):.2f}, min {min(values):.2f}, max {max(values):.2f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=0.5, help="per measurement")
    # In a build tree the package is <build>/python/uavnav, the benchmark <build>/bench.
    build = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(uavnav.__file__))))
    parser.add_argument("--bench", default=os.path.join(build, "bench", "uavnav_bench"))
    parser.add_argument("--envs", type=int, default=64)
    args = parser.parse_args()
    if not os.path.exists(args.bench):
        sys.exit(f"python_bench: {args.bench}: no such benchmark binary (pass --bench)")
    print(f"load average before: {os.getloadavg()}, cores: {os.cpu_count()}")
    step_wall, step_cpu, vec_wall, vec1_wall = [], [], [], []
    for r in range(args.repeats):
        cpp_wall, cpp_cpu = cpp_env_step(args.bench, args.seconds)
        py_wall, py_cpu = python_env_step(args.seconds)
        rate2, cpu2 = vector_env_rate(args.envs, 2, args.seconds)
        rate1, cpu1 = vector_env_rate(args.envs, 1, args.seconds)
        cpp_rate = 1e9 / cpp_wall
        step_wall.append(py_wall / cpp_wall)
        step_cpu.append(py_cpu / cpp_cpu)
        vec_wall.append(rate2 / cpp_rate)
        vec1_wall.append(rate1 / cpp_rate)
        print(f"[{r}] C++ BM_EnvStep {cpp_wall:.0f} ns wall / {cpp_cpu:.0f} ns cpu; "
              f"Python env.step {py_wall:.0f} / {py_cpu:.0f} ns; "
              f"VectorEnv({args.envs}) 2 threads {rate2:,.0f} steps/s ({cpu2:.0f} cpu ns/step), "
              f"1 thread {rate1:,.0f} steps/s ({cpu1:.0f}); C++ {cpp_rate:,.0f} steps/s")
    print(f"load average after: {os.getloadavg()}")
    print(f"Python env.step / C++ BM_EnvStep, wall: {spread(step_wall)}   (target <= 3)")
    print(f"Python env.step / C++ BM_EnvStep, cpu:  {spread(step_cpu)}")
    print(f"VectorEnv({args.envs}) 2 threads / C++ single-core rate, wall: {spread(vec_wall)}"
          "   (target >= 1.5)")
    print(f"VectorEnv({args.envs}) 1 thread / C++ single-core rate, wall: {spread(vec1_wall)}")


if __name__ == "__main__":
    main()
