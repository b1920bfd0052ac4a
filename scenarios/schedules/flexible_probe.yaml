# A flexible-club probe schedule (docs/shaft.md, "The flexible shaft in the
# golfer's hands"): the best swing two searches with the shaft-range ranking
# reached on the flexible club, from the nominal optimum
# (schedules/optimised_nominal.yaml): 1,467 evaluations (CMA-ES sigma0 3 %,
# then the pattern search) and 2,971 more (sigma0 6 %, 60 % global, two
# restarts), seed 1, the nominal setup with the default shaft profile
# (clubs/driver_default.yaml's, 85 -> 20 N m^2). Under the full cost there:
# 104.1 mph, carry 251.5 yd, 25.7 yd right, the shaft at 1.034 of the modal
# element's valid range. Swung with driver A1's profile (88 - 90x + 26x^2)
# it uses 1.13 of the range (takeaway lead 151 mm at 0.172 s, downswing lag
# 154 mm at 1.138 s): the start of docs/shaft.md's timing scans. Not an
# in-range swing: kept to reproduce those measurements.
pelvis_bs_off_s: 0.853388
pelvis_ds_off_s: 1.029149
torso_bs_off_s: 0.835794
torso_ds_off_s: 1.292896
shoulder_bs_off_s: 0.880477
shoulder_ds_on_s: 0.984815
shoulder_ds_off_s: 1.274263
elbow_bs_on_s: 0.376351
elbow_bs_off_s: 0.788794
elbow_ds_on_s: 0.698480
elbow_ds_off_s: 1.050656
forearm_bs_on_s: 0.074813
forearm_bs_off_s: 0.600549
forearm_ds_on_s: 1.040126
forearm_ds_off_s: 1.233296
wrist_bs_on_s: 0.199341
wrist_bs_off_s: 0.234309
wrist_ds_on_s: 0.953878
wrist_ds_off_s: 0.980979
lead_ratio_bs: 1.175611
lead_ratio_ds: 1.177915
trail_ratio_bs: 1.200000
trail_ratio_ds: 1.200000
pelvis_mfg_on_s: 0.573944
pelvis_mfg_off_s: 1.094404
