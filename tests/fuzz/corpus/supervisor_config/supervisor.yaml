# Safety supervisor (DESIGN §6; paper §3.2's emergency obstacle avoidance action library).
trigger_ratio: 0.8            # take over below 0.8 x the 2 m safety distance = 1.6 m
horizon_s: 1.0                # each maneuver is predicted this far ahead
# The maneuvers fly at the env config's emergency_speed and emergency_accel (configs/env/*.yaml,
# 2.5 m/s and 8 m/s^2 by default, above the policy's 1.5 m/s and 4 m/s^2): one owner.
prediction: constant_velocity # or oracle: the true trajectories (analysis only)
prediction_range: 12.0        # m: obstacles farther than this are left out of predictions
retreat_blend: 0.5            # weight of the away-from-threat direction in turn/dive/climb
