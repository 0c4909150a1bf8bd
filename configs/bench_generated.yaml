# The held-out generalization suite (issue #10, DESIGN §9): every method on the same 2000 test
# episodes of configs/scenarios/generated_test.yaml (200 procedural layouts x 10 episodes, a
# layout stream no training run flies), episode i seeded 1000000 + i. path / reference uses each
# layout's own RRT* reference. Run beside configs/bench.yaml by scripts/run and
# scripts/update_results (README "Results").
scenario: scenarios/generated_test.yaml
episodes: 2000
seed: 1000000
supervisor: supervisor.yaml
methods:
  - {name: general/sac, checkpoint: "../models/seeds/general_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/general_rays.yaml}
  - {name: general/sac+supervisor, checkpoint: "../models/seeds/general_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/general_rays.yaml, supervisor: true}
  - {name: paper/sac, checkpoint: ../models/paper_sac.ckpt, env: env/paper_readings/repeat5_difference_sink.yaml}
  - {name: hybrid/sac, checkpoint: "../models/seeds/hybrid_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/hybrid_extended27.yaml}
  - {name: hybrid/sac+supervisor, checkpoint: "../models/seeds/hybrid_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/hybrid_extended27.yaml, supervisor: true}
  - {name: hybrid/rrtstar_tracker, controller: rrtstar_tracker, env: env/hybrid.yaml}
  - {name: hybrid/potential_field, controller: potential_field, env: env/hybrid.yaml}
  - {name: hybrid/potential_field+supervisor, controller: potential_field, env: env/hybrid.yaml, supervisor: true}
  # The navigator (issue #22): one policy for any start, goal and area (configs/train/navigator_sac.yaml),
  # and the baselines in its env (navigator_env/*: the same decision interval and action limits).
  - {name: navigator/sac, checkpoint: "../models/seeds/navigator_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/navigator.yaml}
  - {name: navigator/sac+supervisor, checkpoint: "../models/seeds/navigator_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/navigator.yaml, supervisor: true}
  # The robust navigator (issue #24): the navigator's recipe with disturbances drawn per episode
  # (configs/train/navigator_robust.yaml), here in the perfect simulator.
  - {name: navigator_robust/sac, checkpoint: "../models/seeds/navigator_robust_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/navigator.yaml}
  - {name: navigator_robust/sac+supervisor, checkpoint: "../models/seeds/navigator_robust_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/navigator.yaml, supervisor: true}
  - {name: navigator_env/rrtstar_tracker, controller: rrtstar_tracker, env: env/navigator.yaml}
  - {name: navigator_env/rrtstar_tracker+supervisor, controller: rrtstar_tracker, env: env/navigator.yaml, supervisor: true}
  - {name: navigator_env/potential_field, controller: potential_field, env: env/navigator.yaml}
  - {name: navigator_env/potential_field+supervisor, controller: potential_field, env: env/navigator.yaml, supervisor: true}
