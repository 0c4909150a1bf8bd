# The held-out missions suite (issue #22, DESIGN §9 "Missions and areas"): every method on the
# same 2000 test episodes of configs/scenarios/missions_test.yaml (200 layouts x 10 episodes:
# each its own area, 40-160 m across and 20-50 m high, its own start and goal anywhere in it,
# climbing or descending, 15 m to 200 m apart, obstacles per 100 m of mission), a layout stream
# no training run flies; episode i seeded 1000000 + i; path / reference uses each layout's own
# RRT* reference in the method's envelope.
# Like for like: the navigator and the navigator_env/* baselines fly the same env
# (configs/env/navigator.yaml: 0.5 s decisions over 0.1 s physics, |vx|, |vy| <= 1.5 m/s,
# vz in [-0.75, 0.75] m/s); general/* flies its own env (general_rays.yaml, the same decision
# interval and action limits). The RRT* tracker reuses its path between decisions (issue #23:
# under 1 ms a decision) and flies every episode, as every other method.
scenario: scenarios/missions_test.yaml
episodes: 2000
seed: 1000000
supervisor: supervisor.yaml
methods:
  - {name: navigator/sac, checkpoint: "../models/seeds/navigator_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/navigator.yaml}
  - {name: navigator/sac+supervisor, checkpoint: "../models/seeds/navigator_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/navigator.yaml, supervisor: true}
  # The robust navigator (issue #24): the navigator's recipe with disturbances drawn per episode
  # (configs/train/navigator_robust.yaml), here in the perfect simulator.
  - {name: navigator_robust/sac, checkpoint: "../models/seeds/navigator_robust_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/navigator.yaml}
  - {name: navigator_robust/sac+supervisor, checkpoint: "../models/seeds/navigator_robust_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/navigator.yaml, supervisor: true}
  - {name: general/sac+supervisor, checkpoint: "../models/seeds/general_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/general_rays.yaml, supervisor: true}
  # The map navigator (issue #32 item 3, configs/train/navigator_maps.yaml): the navigator
  # trained further, guided, on maps_train + traffic_train + missions_train; flown guided as it
  # was trained (docs/training.md, "The map navigator").
  - {name: navigator_maps_guided/sac+supervisor, checkpoint: "../models/seeds/navigator_maps_sac_seed{seed}.policy", seeds: [1], env: env/navigator.yaml, supervisor: true, guided: true}
  - {name: navigator_env/rrtstar_tracker, controller: rrtstar_tracker, env: env/navigator.yaml}
  - {name: navigator_env/rrtstar_tracker+supervisor, controller: rrtstar_tracker, env: env/navigator.yaml, supervisor: true}
  - {name: navigator_env/potential_field, controller: potential_field, env: env/navigator.yaml}
  - {name: navigator_env/potential_field+supervisor, controller: potential_field, env: env/navigator.yaml, supervisor: true}
