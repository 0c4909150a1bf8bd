#!/usr/bin/env python3
"""A random agent on uavnav.UavNavEnv, the Gymnasium way, then the same with VectorEnv.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_agent.py
"""
import collections

import numpy as np

import uavnav

# The training scenario (5 of 8 moving obstacles per episode), configs/env/hybrid.yaml.
env = uavnav.UavNavEnv()
env.action_space.seed(0)
obs, info = env.reset(seed=0)  # then reset() continues with episodes 1, 2, ...
outcomes = collections.Counter()
for episode in range(5):
    total, done = 0.0, False
    while not done:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        done = terminated or truncated
    stats = info["episode"]
    outcomes[stats["outcome"]] += 1
    print(f"episode {stats['seed']}: {stats['outcome']} after {stats['steps']} steps, "
          f"return {total:.1f}, min clearance {stats['min_clearance']:.2f} m")
    obs, info = env.reset()
print(dict(outcomes))

# 16 envs stepped in C++ on every core; finished envs reset on the following step.
venv = uavnav.VectorEnv(16)
obs, infos = venv.reset(seed=100)
rng = np.random.default_rng(0)
ended = 0
for step in range(1000):
    obs, rewards, terminated, truncated, infos = venv.step(rng.uniform(-1, 1, (16, 3)))
    if "_episode" in infos:
        ended += int(infos["_episode"].sum())
print(f"VectorEnv(16): {ended} episodes ended in 1000 steps ({venv.threads} threads)")
