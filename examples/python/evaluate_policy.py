#!/usr/bin/env python3
"""Evaluates the shipped hybrid SAC policy from Python, with and without the safety supervisor,
on the CLI's test episodes (seeds 1000000 + i), two ways: flying it step by step, and with
uavnav.evaluate (the library call behind `uavnav eval`). Both give the CLI's figures:

    build/apps/uavnav eval --checkpoint models/hybrid_sac.ckpt --episodes 50 --json

    PYTHONPATH=build/python /usr/bin/python3 examples/python/evaluate_policy.py [EPISODES]
"""
import sys

import uavnav

episodes = int(sys.argv[1]) if len(sys.argv) > 1 else 50
checkpoint = uavnav.data_path("models", "hybrid_sac.ckpt")
scenario = uavnav.data_path("configs", "scenarios", "paper_test.yaml")
policy = uavnav.load_policy(checkpoint)

for supervisor in (None, True):
    # checkpoint=: the env settings the policy was trained with (extended27 observation, ...).
    env = uavnav.UavNavEnv(scenario=scenario, checkpoint=checkpoint, supervisor=supervisor)
    outcomes, interventions, maneuvers = {}, 0, {}
    obs, info = env.reset(seed=1000000)
    for e in range(episodes):
        done = False
        while not done:
            obs, reward, terminated, truncated, info = env.step(policy.act(obs))
            if info["supervised"]:
                maneuvers[info["maneuver"]] = maneuvers.get(info["maneuver"], 0) + 1
            done = terminated or truncated
        outcomes[info["outcome"]] = outcomes.get(info["outcome"], 0) + 1
        interventions += info["episode"]["interventions"]
        obs, info = env.reset()
    name = "with the supervisor" if supervisor else "alone"
    rates = {k: f"{100 * v / episodes:.1f} %" for k, v in sorted(outcomes.items())}
    print(f"hybrid/sac {name}, {episodes} episodes: {rates}, {interventions} interventions, "
          f"supervised steps per maneuver {maneuvers}")

    result = uavnav.evaluate(checkpoint=checkpoint, episodes=episodes, supervisor=bool(supervisor),
                             reference=False)
    m = result["metrics"]
    print(f"  uavnav.evaluate ({result['method']}): success {100 * m['success_rate']:.1f} %, "
          f"collision {100 * m['collision_rate']:.1f} %, timeout {100 * m['timeout_rate']:.1f} %, "
          f"mean return {m['mean_return']:.1f}")
