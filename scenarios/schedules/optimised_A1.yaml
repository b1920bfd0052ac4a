# Optimised schedule of the flexible driver A1 (clubs/A1.yaml: 45.75 in,
# 8 g butt counterweight; thesis Sec. 5.2, Table 5.5): the default golfer
# on the nominal 4 in tee, found by
#   golfdrive sweep scenarios/experiments/driver_optimum.yaml --out DIR --threads 2
# (variant A1: optimize_from_nominal.yaml's search around the rigid
# nominal optimum, seed 1, 2 threads): 2,972 evaluations in 252 s.
# Result under the full cost: feasible; centre-face impact imposed in the
# ball window: clubhead 106.7 mph, attack 16.5, path 4.7, face
# 3.4 deg; ball 157.9 mph, launch 19.9 deg, backspin 1676 rpm,
# sidespin -338 rpm; carry 283.9 yd, offline -2.4 yd. (Thesis Table 5.5,
# A1: 108.2 mph, 13.4 / 6.8 / 3.1 deg, 159.3 mph, 19.7 deg, 2110 / -357
# rpm, 281 yd, 0.5 yd left.)
pelvis_bs_off_s: 0.821727
pelvis_ds_off_s: 1.058803
torso_bs_off_s: 0.856815
torso_ds_off_s: 1.284274
shoulder_bs_off_s: 0.857156
shoulder_ds_on_s: 0.952678
shoulder_ds_off_s: 1.305608
elbow_bs_on_s: 0.371673
elbow_bs_off_s: 0.807036
elbow_ds_on_s: 0.691153
elbow_ds_off_s: 1.033792
forearm_bs_on_s: 0.087819
forearm_bs_off_s: 0.527947
forearm_ds_on_s: 1.007739
forearm_ds_off_s: 1.184446
wrist_bs_on_s: 0.214317
wrist_bs_off_s: 0.243028
wrist_ds_on_s: 0.927210
wrist_ds_off_s: 0.937724
lead_ratio_bs: 0.869317
lead_ratio_ds: 1.200000
trail_ratio_bs: 1.158146
trail_ratio_ds: 1.200000
pelvis_mfg_on_s: 0.461784
pelvis_mfg_off_s: 1.022930
