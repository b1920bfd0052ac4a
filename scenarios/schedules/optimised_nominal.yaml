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
#      pattern search): 4,797, 280 s, still 1 joint past its range
#   2. T_s 115, 2,880: 2,875, 128 s: feasible, 72.2 mph, 155.9 yd
#   3. T_s 125, 1,920: 1,888, 72 s: 89.2 mph, 207.6 yd
#   4. T_s 135, 1,920: 1,898, 72 s: 94.7 mph, 233.2 yd
#   5. T_s 145, 1,920: 1,901, 78 s: 99.0 mph, 252.4 yd
#   6. T_s 160 (Table 3.1), 3,840: 3,818, 170 s: 105.8 mph, 276.9 yd
#   7. T_s 160, 3,200: 3,175, 136 s: 107.3 mph, 283.3 yd
# 20,352 evaluations (881 of them from the pattern search's cache), 936 s
# (15.6 min) on two threads; within 1 yd of the best after 19,878.
# Result under the full cost: feasible; centre-face impact imposed in the
# ball window at 1.1733 s: clubhead 107.3 mph, attack 14.5, path 1.6,
# face 1.2 deg; ball 158.6 mph (smash 1.48), launch 18.5 deg up, backspin
# 1840 rpm, sidespin -167 rpm; carry 283.3 yd, offline 2.9 yd left.
# (Thesis Table 5.5, A1: 108.2 mph, 13.4 / 6.8 / 3.1 deg, 159.3 mph,
# 19.7 deg, 2110 / -357 rpm, 281 yd, 0.5 yd left.)
pelvis_bs_off_s: 0.830876
pelvis_ds_off_s: 1.051661
torso_bs_off_s: 0.840869
torso_ds_off_s: 1.317666
shoulder_bs_off_s: 0.861506
shoulder_ds_on_s: 0.928947
shoulder_ds_off_s: 1.317400
elbow_bs_on_s: 0.280136
elbow_bs_off_s: 0.813361
elbow_ds_on_s: 0.660123
elbow_ds_off_s: 1.032109
forearm_bs_on_s: 0.096072
forearm_bs_off_s: 0.641182
forearm_ds_on_s: 0.996941
forearm_ds_off_s: 1.230391
wrist_bs_on_s: 0.196893
wrist_bs_off_s: 0.225381
wrist_ds_on_s: 0.928048
wrist_ds_off_s: 0.946509
lead_ratio_bs: 0.953694
lead_ratio_ds: 1.200000
trail_ratio_bs: 1.175000
trail_ratio_ds: 1.200000
pelvis_mfg_on_s: 0.496489
pelvis_mfg_off_s: 0.983960
