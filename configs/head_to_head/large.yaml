# Head-to-head on large_test (issue #32: the README's first results table, scripts/head_to_head):
# 0.5–1 km maps, 500–5000 static and 50–500 moving obstacles, 200 m – 1 km missions, the time budget following the mission.
# Every method with the supervisor (configs/supervisor.yaml) and in the same env
# (configs/env/navigator_large.yaml), each deciding on the same perceived state; the navigator pooled over its
# 5 shipped seeds; episode i seeded 1000000 + i, held out from every training stream.
scenario: ../scenarios/large_test.yaml
episodes: 2000
seed: 1000000
supervisor: ../supervisor.yaml
methods:
  - {name: navigator/sac+supervisor, checkpoint: "../../models/seeds/navigator_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: ../env/navigator_large.yaml, supervisor: true}
  # Route guidance (hybrid/guided_controller.h): the same policies flying the look-ahead point of
  # an RRT* route on the static map, replanned when progress stalls.
  - {name: navigator_guided/sac+supervisor, checkpoint: "../../models/seeds/navigator_sac_seed{seed}.policy", seeds: [1, 2, 3, 4, 5], env: ../env/navigator_large.yaml, supervisor: true, guided: true}
  - {name: navigator_env/rrtstar_tracker+supervisor, controller: rrtstar_tracker, env: ../env/navigator_large.yaml, supervisor: true}
  - {name: navigator_env/potential_field+supervisor, controller: potential_field, env: ../env/navigator_large.yaml, supervisor: true}
