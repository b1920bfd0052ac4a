# Optimised nominal schedule -- PROVISIONAL: it does NOT meet the elite targets.
# Command: golfdrive optimize --out DIR --threads 1 --seed 1 --max-evals 1500
#          --ignore-range-of-motion   (nominal setup: default golfer, driver A1
#          length-scaled to 46 in, rigid club, 4 in tee = 3.5 in above the ground)
# CMA-ES (1118 evaluations) + pattern search (345), 1463 evaluations, 377 s wall,
# 2026-12-13. The range-of-motion branch of the cost was OFF: with it on (the
# thesis's cost), no schedule in 1459 evaluations cleared the joint ranges
# (docs/optimize.md). Result of this schedule: segment-intersection and ground
# free, struck in the ball window at 1.037 s: clubhead 60.8 mph, ball 86.3 mph,
# launch 18.5 deg, carry 86.4 yd, offline 25.7 yd; beyond the joint ranges:
# lead wrist +0.62, trail forearm 0.65, torso 0.33, trail wrist 0.33,
# trail elbow 0.13 rad.
pelvis_bs_off_s: 0.587059
pelvis_ds_off_s: 1.076900
torso_bs_off_s: 0.765043
torso_ds_off_s: 1.076244
shoulder_bs_off_s: 0.610926
shoulder_ds_on_s: 0.951545
shoulder_ds_off_s: 0.984071
elbow_bs_on_s: 0.287817
elbow_bs_off_s: 0.292093
elbow_ds_on_s: 0.679771
elbow_ds_off_s: 1.003723
forearm_bs_on_s: 0.043101
forearm_bs_off_s: 0.552821
forearm_ds_on_s: 1.017712
forearm_ds_off_s: 1.079020
wrist_bs_on_s: 0.063769
wrist_bs_off_s: 0.480476
wrist_ds_on_s: 0.876631
wrist_ds_off_s: 1.318822
lead_ratio_bs: 1.094437
lead_ratio_ds: 0.755798
trail_ratio_bs: 0.790350
trail_ratio_ds: 0.999940
pelvis_mfg_on_s: 0.871653
pelvis_mfg_off_s: 1.133125
