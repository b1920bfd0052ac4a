# Optimised schedule of the flexible driver A2 (clubs/A2.yaml: 44.75 in,
# no butt counterweight; thesis Sec. 5.2, Table 5.5): the default golfer
# on the nominal 4 in tee, found by
#   golfdrive sweep scenarios/experiments/driver_optimum.yaml --out DIR --threads 2
# (variant A2: optimize_from_nominal.yaml's search around the rigid
# nominal optimum, seed 1, 2 threads): 2,973 evaluations in 284 s.
# Result under the full cost: feasible; centre-face impact imposed in the
# ball window: clubhead 106.9 mph, attack 13.8, path 3.0, face
# 1.9 deg; ball 157.6 mph, launch 19.1 deg, backspin 2217 rpm,
# sidespin -275 rpm; carry 276.6 yd, offline -4.3 yd. (Thesis Table 5.5,
# A2: 106.1 mph, 12.9 / 5.7 / 2.6 deg, 156.5 mph, 18.6 deg, 1940 / -269
# rpm, 277 yd, 0.7 yd left.)
pelvis_bs_off_s: 0.823609
pelvis_ds_off_s: 1.066636
torso_bs_off_s: 0.854818
torso_ds_off_s: 1.313711
shoulder_bs_off_s: 0.862933
shoulder_ds_on_s: 0.946913
shoulder_ds_off_s: 1.313300
elbow_bs_on_s: 0.334195
elbow_bs_off_s: 0.790254
elbow_ds_on_s: 0.674639
elbow_ds_off_s: 1.041301
forearm_bs_on_s: 0.093244
forearm_bs_off_s: 0.627827
forearm_ds_on_s: 0.997268
forearm_ds_off_s: 1.249618
wrist_bs_on_s: 0.202833
wrist_bs_off_s: 0.207381
wrist_ds_on_s: 0.933660
wrist_ds_off_s: 0.940996
lead_ratio_bs: 0.884249
lead_ratio_ds: 1.200000
trail_ratio_bs: 1.168526
trail_ratio_ds: 1.200000
pelvis_mfg_on_s: 0.446472
pelvis_mfg_off_s: 1.031773
