# The comparison benchmark (DESIGN §7): every method on the same 2000 test episodes of
# paper_test (5 static + 7 of 8 dynamic obstacles, random phases), episode i seeded 1000000 + i.
# Paths are relative to this file. Checkpoints are models/<profile>_<algo>.ckpt; a missing one
# is reported as skipped (models/README.md says how each was trained). A method may list one
# checkpoint per training seed (a pattern with {seed}; rates over all seeds, bootstrap
# intervals across them in summary.json, DESIGN §11), e.g. policy files of `uavnav export`:
#   - {name: hybrid/sac, checkpoint: "../models/seeds/hybrid_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/hybrid.yaml}
scenario: scenarios/paper_test.yaml
episodes: 2000
seed: 1000000
supervisor: supervisor.yaml
methods:
  # The paper's protocol in the reading chosen by the ablation of issue #11 (README "The paper's
  # protocol"): 0.5 s decisions over the 0.1 s physics step, R2 as a potential difference, the z
  # action as thrust against a constant sink. paper_literal/sac is the literal reading.
  - {name: paper/sac, checkpoint: ../models/paper_sac.ckpt, env: env/paper_readings/repeat5_difference_sink.yaml}
  - {name: paper/td3, checkpoint: ../models/paper_td3.ckpt, env: env/paper_readings/repeat5_difference_sink.yaml}
  - {name: paper/ddpg, checkpoint: ../models/paper_ddpg.ckpt, env: env/paper_readings/repeat5_difference_sink.yaml}
  - {name: paper_literal/sac, checkpoint: ../models/paper_literal_sac.ckpt, env: env/paper.yaml}
  - {name: hybrid/sac, checkpoint: "../models/seeds/hybrid_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/hybrid_extended27.yaml}
  - {name: hybrid/sac+supervisor, checkpoint: "../models/seeds/hybrid_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/hybrid_extended27.yaml, supervisor: true}
  - {name: hybrid/td3, checkpoint: ../models/hybrid_td3.ckpt, env: env/hybrid_extended27.yaml}
  - {name: hybrid/td3+supervisor, checkpoint: ../models/hybrid_td3.ckpt, env: env/hybrid_extended27.yaml, supervisor: true}
  # The generalist (issue #10): trained on procedural layouts only (configs/train/general_sac.yaml).
  - {name: general/sac, checkpoint: "../models/seeds/general_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/general_rays.yaml}
  - {name: general/sac+supervisor, checkpoint: "../models/seeds/general_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: env/general_rays.yaml, supervisor: true}
  - {name: hybrid/rrtstar_tracker, controller: rrtstar_tracker, env: env/hybrid.yaml}
  - {name: hybrid/potential_field, controller: potential_field, env: env/hybrid.yaml}
  - {name: hybrid/potential_field+supervisor, controller: potential_field, env: env/hybrid.yaml, supervisor: true}
  - {name: hybrid/straight, controller: straight, env: env/hybrid.yaml}
  - {name: hybrid/straight+supervisor, controller: straight, env: env/hybrid.yaml, supervisor: true}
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
