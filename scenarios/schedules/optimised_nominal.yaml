# Optimised nominal schedule: the elite drive of the thesis's nominal setup
# (Sec. 5.1): default golfer (`vector` shoulder split), driver A1
# length-scaled to 46 in, rigid club, 4 in tee (3.5 in above the ground);
# Table 3.3 address posture (golfer/address.cpp). Found from Table 4.4 under
# the thesis's full Sec. 3.5 cost (ranges of motion, segment intersections
# and ground checked from takeaway to impact) by one command,
#   golfdrive optimize scenarios/optimize_nominal.yaml --out DIR --threads 2
# a continuation on the shoulder torque T_s (docs/optimize.md
# "Continuation"; seed 3, 2 threads), each step started from the previous
# step's best:
#   1. T_s 115 N.m, 4,800 evaluations (exploration, two full-cost rounds,
#      pattern search): 4,797, 339 s, still 1 joint past its range
#   2. T_s 115, 2,880: 2,875, 186 s: feasible, 72.2 mph, 155.9 yd
#   3. T_s 125, 1,920: 1,888, 110 s: 89.2 mph, 207.6 yd
#   4. T_s 135, 1,920: 1,898, 125 s: 94.7 mph, 233.2 yd
#   5. T_s 145, 1,920: 1,901, 109 s: 99.0 mph, 252.4 yd
#   6. T_s 160 (Table 3.1), 5,760: 5,755, 321 s: 105.1 mph, 275.3 yd
#   7. T_s 160, 4,800: 4,787, 284 s: 106.9 mph, 282.9 yd
# 23,901 evaluations, 1,475 s (24.6 min) on two threads; within 1 yd of
# the best after 22,789. Run again a session later: this file byte for
# byte, in 1,286 s (21.4 min). Result under the full cost: feasible; centre-face
# impact imposed in the ball window at 1.1763 s: clubhead 106.9 mph, attack
# 15.2, path 4.6, face 3.5 deg; ball 158.2 mph (smash 1.48), launch 18.8 deg
# up, backspin 1706 rpm, sidespin -297 rpm; carry 282.9 yd, offline 1.7 yd
# right. (Thesis Table 5.5, A1: 108.2 mph, 13.4 / 6.8 / 3.1 deg, 159.3 mph,
# 19.7 deg, 2110 / -357 rpm, 281 yd, 0.5 yd left.)
pelvis_bs_off_s: 0.837734
pelvis_ds_off_s: 1.058652
torso_bs_off_s: 0.847253
torso_ds_off_s: 1.289077
shoulder_bs_off_s: 0.863947
shoulder_ds_on_s: 0.932386
shoulder_ds_off_s: 1.310242
elbow_bs_on_s: 0.297171
elbow_bs_off_s: 0.742384
elbow_ds_on_s: 0.686123
elbow_ds_off_s: 1.029759
forearm_bs_on_s: 0.087769
forearm_bs_off_s: 0.637104
forearm_ds_on_s: 0.998764
forearm_ds_off_s: 1.233220
wrist_bs_on_s: 0.198850
wrist_bs_off_s: 0.228569
wrist_ds_on_s: 0.935873
wrist_ds_off_s: 0.950372
lead_ratio_bs: 0.911965
lead_ratio_ds: 1.200000
trail_ratio_bs: 1.144306
trail_ratio_ds: 1.200000
pelvis_mfg_on_s: 0.484316
pelvis_mfg_off_s: 0.971700
