#!/usr/bin/env python3
"""The Python binding's speed targets (issue 15), as ratios measured in one run:

  1. one Python env.step <= 3 x the C++ BM_EnvStep (binding overhead bounded);
  2. VectorEnv(64) on both cores >= 1.5 x the single-core C++ step rate (env-steps/s).

Each repetition runs, on each core in turn (pinned), the C++ benchmark (build/bench/uavnav_bench,
BM_EnvStep/extended27:0: the test scenario, built-in EnvConfig, random actions, reset when an
episode ends) and then the same workload from Python, back to back, so that both see the same
core and load; then VectorEnv(64) on both cores and on one (unpinned), and the same 64 envs
in C++ alone on both (BM_EnvStepInTurn). The cores of a shared virtual machine need not be
equally fast (here one vCPU has run 40 % slower than the other for minutes), so:
  - env.step's ratio is taken on each core against that core's C++ time; the worse core's counts;
  - VectorEnv's rate is divided by the faster core's C++ rate (the best one core does), never by
    a slow core's, so a slow core can only lower the ratio.
Reports every repetition and the median/min/max of the ratios, and VectorEnv's ratio again over
the repetitions in which both cores ran alike (BM_EnvStep within 8 %).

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
ENVS = 64  # the VectorEnv target's size (and BM_EnvStepInTurn's)
ALIKE = 1.08  # cores whose BM_EnvStep times are within 8 % count as running alike


def cpp_bench(bench, name, seconds, cpus):
    """The JSON record of one uavnav_bench benchmark, run on `cpus`."""
    out = subprocess.run([bench, f"--benchmark_filter={name}$", f"--benchmark_min_time={seconds}",
                          "--benchmark_format=json"], check=True, capture_output=True, text=True,
                         preexec_fn=lambda: os.sched_setaffinity(0, cpus))
    return json.loads(out.stdout)["benchmarks"][0]


def cpp_env_step(bench, seconds, cpu):
    """(wall ns, cpu ns) per step of BM_EnvStep/extended27:0, pinned to `cpu`."""
    run = cpp_bench(bench, "BM_EnvStep/extended27:0", seconds, {cpu})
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
    args = parser.parse_args()
    if not os.path.exists(args.bench):
        sys.exit(f"python_bench: {args.bench}: no such benchmark binary (pass --bench)")
    cpus = sorted(os.sched_getaffinity(0))
    print(f"load average before: {os.getloadavg()}, cores: {cpus}")
    step_wall, step_cpu, vec_wall, vec1_wall, vec_ceiling, vec_alike = [], [], [], [], [], []
    for r in range(args.repeats):
        per_core = {}  # cpu -> (C++ wall, C++ cpu, Python wall, Python cpu) ns per step
        for cpu in cpus:
            os.sched_setaffinity(0, {cpu})
            try:
                per_core[cpu] = (*cpp_env_step(args.bench, args.seconds, cpu),
                                 *python_env_step(args.seconds))
            finally:
                os.sched_setaffinity(0, cpus)  # the VectorEnv's threads inherit this
        rate2, cpu2 = vector_env_rate(ENVS, 2, args.seconds)
        # The same envs in turn in C++ alone, half on each core: what the binding can reach.
        ceiling = cpp_bench(args.bench, f"BM_EnvStepInTurn/envs:{ENVS}/real_time/threads:2",
                            args.seconds, set(cpus))["items_per_second"]
        rate1, cpu1 = vector_env_rate(ENVS, 1, args.seconds)
        cpp_rate = max(1e9 / t[0] for t in per_core.values())  # the faster core
        step_wall.append(max(t[2] / t[0] for t in per_core.values()))
        step_cpu.append(max(t[3] / t[1] for t in per_core.values()))
        vec_wall.append(rate2 / cpp_rate)
        vec1_wall.append(rate1 / cpp_rate)
        vec_ceiling.append(rate2 / ceiling)
        walls = [t[0] for t in per_core.values()]
        if max(walls) / min(walls) < ALIKE:
            vec_alike.append(rate2 / cpp_rate)
        cores = "; ".join(f"core {cpu}: C++ BM_EnvStep {t[0]:.0f} ns, Python env.step {t[2]:.0f} ns"
                          for cpu, t in per_core.items())
        print(f"[{r}] {cores}; VectorEnv({ENVS}) 2 threads {rate2:,.0f} steps/s "
              f"({cpu2:.0f} cpu ns/step), 1 thread {rate1:,.0f} steps/s ({cpu1:.0f}); "
              f"C++ on the faster core {cpp_rate:,.0f} steps/s, {ENVS} envs in C++ on 2 threads "
              f"{ceiling:,.0f} steps/s")
    print(f"load average after: {os.getloadavg()}")
    print(f"Python env.step / C++ BM_EnvStep on the same core, worse core, wall: "
          f"{spread(step_wall)}   (target <= 3)")
    print(f"Python env.step / C++ BM_EnvStep on the same core, worse core, cpu:  {spread(step_cpu)}")
    print(f"VectorEnv({ENVS}) 2 threads / C++ rate of the faster core, wall: "
          f"{spread(vec_wall)}   (target >= 1.5)")
    alike = spread(vec_alike) if vec_alike else "none"
    print(f"  of those, the {len(vec_alike)} repetitions whose cores ran within "
          f"{100 * (ALIKE - 1):.0f} % of each other: {alike}")
    print(f"VectorEnv({ENVS}) 1 thread / C++ rate of the faster core, wall: {spread(vec1_wall)}")
    print(f"VectorEnv({ENVS}) 2 threads / BM_EnvStepInTurn/envs:{ENVS}/threads:2 (C++ alone), "
          f"wall: {spread(vec_ceiling)}")


if __name__ == "__main__":
    main()
