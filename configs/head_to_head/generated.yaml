# Head-to-head on generated_test (issue #32: the README's first results table, scripts/head_to_head):
# procedural layouts around the paper's mission, a layout stream no training run flies.
# Every method with the supervisor (configs/supervisor.yaml) and in the same env
# (configs/env/navigator.yaml), each deciding on the same perceived state; the navigator pooled over its
# 5 shipped seeds; episode i seeded 1000000 + i, held out from every training stream.
scenario: ../scenarios/generated_test.yaml
episodes: 2000
seed: 1000000
supervisor: ../supervisor.yaml
methods:
  - {name: navigator/sac+supervisor, checkpoint: "../../models/seeds/navigator_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: ../env/navigator.yaml, supervisor: true}
  # Route guidance (hybrid/guided_controller.h): the same policies flying the look-ahead point of
  # an RRT* route on the static map, replanned when progress stalls.
  - {name: navigator_guided/sac+supervisor, checkpoint: "../../models/seeds/navigator_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: ../env/navigator.yaml, supervisor: true, guided: true}
  - {name: navigator_env/rrtstar_tracker+supervisor, controller: rrtstar_tracker, env: ../env/navigator.yaml, supervisor: true}
  - {name: navigator_env/potential_field+supervisor, controller: potential_field, env: ../env/navigator.yaml, supervisor: true}
