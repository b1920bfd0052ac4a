# Optimised nominal schedule -- feasible under the thesis's cost, but NOT
# the elite drive of issue "optimal control" (104-114 mph, 265-295 yd).
# Nominal setup (thesis Sec. 5.1): default golfer, driver A1 length-scaled to
# 46 in, rigid club, 4 in tee (3.5 in above the ground); Table 3.3 address
# posture (golfer/address.cpp). A chain of `golfdrive optimize` runs, each
# started from the previous one's schedule (2026-12-13; docs/optimize.md):
#   A: from Table 4.4, seed 3, 1495 evaluations, --ignore-range-of-motion
#      --ignore-segment-intersections: 76.9 mph, 170 yd (not feasible);
#   B: the thesis's full cost (Sec. 3.5.3), seed 5, 3981 evaluations:
#      feasible, 82.7 mph, 142 yd;
#   C: full cost, seed 7, 5970 evaluations: 91.1 mph, 230 yd;
#   D: full cost, seed 11, explore_share 0, restarts 2, initial_step 0.05,
#      6000 evaluations (263 s wall on 2 threads).
# 17,446 evaluations in all. Result under the full cost: feasible (every
# joint inside its range of motion, no segment intersection, no ground
# contact), centre-face impact imposed in the ball window at 1.152 s:
# clubhead 91.7 mph, ball 135.5 mph (smash 1.48), launch 19.7 deg up,
# backspin 1663 rpm, sidespin -86 rpm, carry 232.2 yd, offline 4.1 yd left.
pelvis_bs_off_s: 0.818651
pelvis_ds_off_s: 1.068238
torso_bs_off_s: 0.815232
torso_ds_off_s: 1.206538
shoulder_bs_off_s: 0.822108
shoulder_ds_on_s: 0.867213
shoulder_ds_off_s: 1.163887
elbow_bs_on_s: 0.676663
elbow_bs_off_s: 0.883172
elbow_ds_on_s: 1.022754
elbow_ds_off_s: 1.096219
forearm_bs_on_s: 0.080444
forearm_bs_off_s: 0.184982
forearm_ds_on_s: 0.977670
forearm_ds_off_s: 1.280352
wrist_bs_on_s: 0.202281
wrist_bs_off_s: 0.430185
wrist_ds_on_s: 0.879616
wrist_ds_off_s: 0.907213
lead_ratio_bs: 0.870393
lead_ratio_ds: 0.688554
trail_ratio_bs: 1.017677
trail_ratio_ds: 0.960738
pelvis_mfg_on_s: 0.530735
pelvis_mfg_off_s: 0.585490
