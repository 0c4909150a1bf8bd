# The held-out dense-traffic suite (issue #32, DESIGN §14): every method on the same 2000 test
# episodes of configs/scenarios/traffic_test.yaml (each episode its own layout: a mission
# anywhere in its area, 40-150 m, crossed by 20-40 moving obstacles per 100 m of it at up to
# 2.5 m/s - crossing and head-on flows, circling traffic, groups that move together - beside a
# few static obstacles), a stream no training run flies; episode i seeded 1000000 + i; path /
# reference uses each layout's own RRT* reference in the method's envelope; episodes.csv
# carries each episode's difficulty (scripts/plot_results --by-difficulty).
# Like for like: the navigator and the navigator_env/* baselines fly the same env
# (configs/env/navigator.yaml); the classic baselines appear with the supervisor too.
scenario: scenarios/traffic_test.yaml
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
