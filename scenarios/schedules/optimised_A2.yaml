# Optimised schedule of the flexible driver A2 (clubs/A2.yaml: 44.75 in, no butt counterweight; thesis Sec. 5.2, Table 5.5): the default golfer
# on the nominal 4 in tee, found by
#   golfdrive sweep scenarios/experiments/driver_optimum.yaml --out DIR --threads 2
# (variant A2: optimize_from_nominal.yaml's search around the rigid
# nominal optimum, seed 1, 2 threads): 2,998 evaluations in 220 s.
# Result under the full cost: feasible; centre-face impact imposed in the
# ball window: clubhead 106.6 mph, attack 13.6, path 2.5, face
# 1.7 deg; ball 156.9 mph, launch 19.5 deg, backspin 2388 rpm,
# sidespin -202 rpm; carry 273.4 yd, offline -1.5 yd. (Thesis Table 5.5, A2: 106.1 mph, 12.9 / 5.7 / 2.6 deg, 156.5 mph, 18.6 deg, 1940 / -269 rpm, 277 yd, 0.7 yd left.)
pelvis_bs_off_s: 0.810372
pelvis_ds_off_s: 1.048402
torso_bs_off_s: 0.825127
torso_ds_off_s: 1.309316
shoulder_bs_off_s: 0.833439
shoulder_ds_on_s: 0.938142
shoulder_ds_off_s: 1.320000
elbow_bs_on_s: 0.282731
elbow_bs_off_s: 0.871550
elbow_ds_on_s: 0.670933
elbow_ds_off_s: 1.053349
forearm_bs_on_s: 0.095439
forearm_bs_off_s: 0.651617
forearm_ds_on_s: 1.005034
forearm_ds_off_s: 1.180341
wrist_bs_on_s: 0.200731
wrist_bs_off_s: 0.226571
wrist_ds_on_s: 0.918901
wrist_ds_off_s: 0.937390
lead_ratio_bs: 0.954216
lead_ratio_ds: 1.200000
trail_ratio_bs: 1.200000
trail_ratio_ds: 1.200000
pelvis_mfg_on_s: 0.484377
pelvis_mfg_off_s: 1.009783
