# Robust nominal schedule: the optimum of the robust cost (docs/optimize.md
# "Robust optimisation", an extension of the thesis) in the nominal setup
# (default golfer, driver A1 at 46 in as a rigid body, 4 in tee), found by
#   golfdrive optimize scenarios/optimize_robust.yaml --out DIR --threads 2
# from the nominal optimum (schedules/optimised_nominal.yaml): 8 common
# timing-noise draws of ±6 ms per candidate (seed 1; a miss +100 yd, an
# off-face strike +50 yd), CMA-ES (σ0 3 %) on half of 1,600 evaluations,
# then the pattern search; 1,599 evaluations, 983 s on two threads shared
# with other runs. Robust cost −199.7 yd (7 of the 8 draws struck, mean
# carry 239.4 yd); the unperturbed swing 102.6 mph, carry 270.8 yd, 11.4 yd
# right, its hips raised 5.0 mm (Sec. 3.5.3 item 3). Noise study:
# experiments/timing_noise_robust.yaml, docs/noise.md.
pelvis_bs_off_s: 0.856656
pelvis_ds_off_s: 1.060496
torso_bs_off_s: 0.817821
torso_ds_off_s: 1.262942
shoulder_bs_off_s: 0.851220
shoulder_ds_on_s: 0.926790
shoulder_ds_off_s: 1.201354
elbow_bs_on_s: 0.270249
elbow_bs_off_s: 0.816909
elbow_ds_on_s: 0.681644
elbow_ds_off_s: 0.915244
forearm_bs_on_s: 0.081632
forearm_bs_off_s: 0.593935
forearm_ds_on_s: 0.989757
forearm_ds_off_s: 1.233928
wrist_bs_on_s: 0.186331
wrist_bs_off_s: 0.262385
wrist_ds_on_s: 0.911457
wrist_ds_off_s: 0.933154
lead_ratio_bs: 1.111728
lead_ratio_ds: 1.200000
trail_ratio_bs: 1.200000
trail_ratio_ds: 1.200000
pelvis_mfg_on_s: 0.434492
pelvis_mfg_off_s: 0.853637
