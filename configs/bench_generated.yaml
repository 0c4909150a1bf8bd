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
