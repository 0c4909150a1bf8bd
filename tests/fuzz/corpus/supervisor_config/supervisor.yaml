# Safety supervisor (DESIGN §6; paper §3.2's emergency obstacle avoidance action library).
trigger_ratio: 0.8            # take over below 0.8 x the 2 m safety distance = 1.6 m
horizon_s: 1.0                # each maneuver is predicted this far ahead
emergency_speed: 2.5          # m/s, above the policy's 1.5 m/s ("thrust reinforcement")
emergency_accel: 8.0          # m/s^2, above the policy's 4 m/s^2
prediction: constant_velocity # or oracle: the true trajectories (analysis only)
prediction_range: 12.0        # m: obstacles farther than this are left out of predictions
retreat_blend: 0.5            # weight of the away-from-threat direction in turn/dive/climb
