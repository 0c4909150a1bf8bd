# No obstacles: the paper's start and goal in an empty 60 x 60 x 30 m world. A sanity check for
# training (configs/train/hybrid_sac_empty.yaml): the MDP without the obstacle problem.
name: empty
bounds: {min: [0, 0, 0], max: [60, 60, 30]}
min_altitude: 0.5
start: [10, 10, 5]
goal: [50, 50, 10]
