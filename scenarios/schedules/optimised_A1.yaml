# Optimised schedule of the flexible driver A1 (clubs/A1.yaml: 45.75 in, 8 g butt counterweight; thesis Sec. 5.2, Table 5.5): the default golfer
# on the nominal 4 in tee, found by
#   golfdrive sweep scenarios/experiments/driver_optimum.yaml --out DIR --threads 2
# (variant A1: optimize_from_nominal.yaml's search around the rigid
# nominal optimum, seed 1, 2 threads): 2,989 evaluations in 240 s.
# Result under the full cost: feasible; centre-face impact imposed in the
# ball window: clubhead 107.5 mph, attack 15.7, path 1.8, face
# 1.1 deg; ball 158.7 mph, launch 20.6 deg, backspin 2120 rpm,
# sidespin -199 rpm; carry 281.6 yd, offline -5.4 yd. (Thesis Table 5.5, A1: 108.2 mph, 13.4 / 6.8 / 3.1 deg, 159.3 mph, 19.7 deg, 2110 / -357 rpm, 281 yd, 0.5 yd left.)
pelvis_bs_off_s: 0.818381
pelvis_ds_off_s: 1.055896
torso_bs_off_s: 0.845486
torso_ds_off_s: 1.320000
shoulder_bs_off_s: 0.845944
shoulder_ds_on_s: 0.947233
shoulder_ds_off_s: 1.301800
elbow_bs_on_s: 0.273661
elbow_bs_off_s: 0.905492
elbow_ds_on_s: 0.663735
elbow_ds_off_s: 1.071905
forearm_bs_on_s: 0.094996
forearm_bs_off_s: 0.653684
forearm_ds_on_s: 1.023258
forearm_ds_off_s: 1.228054
wrist_bs_on_s: 0.194427
wrist_bs_off_s: 0.226388
wrist_ds_on_s: 0.925554
wrist_ds_off_s: 0.944297
lead_ratio_bs: 0.941908
lead_ratio_ds: 1.200000
trail_ratio_bs: 1.165902
trail_ratio_ds: 1.200000
pelvis_mfg_on_s: 0.473923
pelvis_mfg_off_s: 1.022847
