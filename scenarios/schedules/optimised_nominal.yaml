# Optimised nominal schedule -- does NOT yet meet the elite targets
# (issue "optimal control": 104-114 mph, 265-295 yd).
# Nominal setup (thesis Sec. 5.1): default golfer, driver A1 length-scaled to
# 46 in, rigid club, 4 in tee (3.5 in above the ground); Table 3.3 address
# posture (golfer/address.cpp). Two stages, both `golfdrive optimize`
# (CMA-ES then pattern search), 2026-12-13:
#   A: from Table 4.4, seed 3, 1495 evaluations, --ignore-range-of-motion
#      --ignore-segment-intersections (diagnostic, to find the basin of
#      swings that strike the ball at speed): 76.9 mph, carry 170 yd;
#   B: from A's best, the thesis's full cost (Sec. 3.5.3), seed 5, 3981
#      evaluations, 673 s wall on one thread.
# Result under the thesis's cost: FEASIBLE (every joint inside its range of
# motion, no segment intersection, no ground contact), struck in the ball
# window at 1.128 s: clubhead 82.7 mph, ball 115.4 mph, launch 10.2 deg,
# backspin 3386 rpm, carry 141.8 yd, offline 18.2 yd left.
pelvis_bs_off_s: 0.736046
pelvis_ds_off_s: 1.067095
torso_bs_off_s: 0.792170
torso_ds_off_s: 0.999632
shoulder_bs_off_s: 0.827311
shoulder_ds_on_s: 0.846727
shoulder_ds_off_s: 1.135354
elbow_bs_on_s: 0.454751
elbow_bs_off_s: 0.461857
elbow_ds_on_s: 1.041464
elbow_ds_off_s: 1.070360
forearm_bs_on_s: 0.072433
forearm_bs_off_s: 0.203845
forearm_ds_on_s: 0.891962
forearm_ds_off_s: 1.009886
wrist_bs_on_s: 0.186016
wrist_bs_off_s: 0.315705
wrist_ds_on_s: 1.139462
wrist_ds_off_s: 1.143058
lead_ratio_bs: 1.141661
lead_ratio_ds: 0.759872
trail_ratio_bs: 1.060395
trail_ratio_ds: 0.983729
pelvis_mfg_on_s: 0.754833
pelvis_mfg_off_s: 0.959654
