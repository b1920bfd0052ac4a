# The nominal drive: the README's first command runs this scenario (it is
# compiled into golfdrive). The thesis's default golfer (Sec. 3.1.1) swings
# driver A1 (Table 4.2, here as one rigid body) at a ball on a 4 in tee, in
# still air at sea level. Everything is inline so the embedded copy needs
# no other file.
#
# Schedule provenance: scenarios/schedules/optimised_nominal.yaml (its
# header gives the search): golfdrive optimize scenarios/optimize_nominal.yaml,
# from Table 4.4 under the thesis's full Sec. 3.5 cost, feasible, 107.3 mph
# and 283.3 yd carry. The tee offsets put the ball where the optimiser
# imposed its centre-face impact (Sec. 3.5.3's ball window), as
# `golfdrive window` reports:
#   t = 1.1734 s, clubhead 107.2 mph: ball_x_offset_mm 207.8, ball_z_offset_mm -106.3
name: nominal_drive
description: Default golfer, driver A1 at 46 in (rigid), 4 in tee; optimised schedule
task: simulate
seed: 1
golfer:
  height_cm: 174
  mass_kg: 73
  head_neck_on_torso: true
  torso_forward_tilt_deg: 35
  torso_side_tilt_deg: 10
  pelvis_stiffness_N_per_m: 3000
  pelvis_damping_Ns_per_m: 800
  pelvis_force_N: 600
  shoulder_torque_split: vector   # the default (docs/golfer.md)
  address:
    elbow_target_deg: -20
    max_shoulder_adjust_mm: 30
    pelvis_height_min: 0.40
    pelvis_height_max: 0.55
club:
  name: thesis driver A1 (representative), rigid
  model: rigid
  length_in: 46                    # Sec. 5.1: A1 length-scaled to 46 in (Table 4.2: 45.75)
  grip_mass_g: 50
  grip_length_in: 10.5
  butt_counterweight_g: 8          # thesis Sec. 4.1.3
  shaft:
    length_in: 46.0
    butt_trim_in: 0
    mass_per_length_gpm: [63.0, -16.0, 0, 0]
    ei_nm2: [88.0, -90.0, 26.0, 0]
    gj_nm2: [40.0, -22.0, 0, 0]
    outer_diameter_mm: [15.5, -5.6, 0, 0]
    bending_damping_ratio: 0.02
    torsion_damping_ratio: 0.02
  head:
    name: driver A head, 10.5 deg (representative)
    loft_deg: 10.5                 # Table 4.2
    mass_g: 204.35                 # chosen for swingweight D3
schedule:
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
schedule_provenance: golfdrive optimize, thesis Sec. 3.5 cost (scenarios/schedules/optimised_nominal.yaml)
tee:
  length_in: 4
  ball_x_offset_mm: 207.8
  ball_z_offset_mm: -106.3
impact:
  model: petersen_mcphee_adjusted
swing:
  duration_s: 1.2
  integrator: rk_merson
  accuracy: 1.0e-4
  loop_tolerance_m: 1.0e-7
  sample_interval_ms: 2
  stop_at_impact: false
weather:
  air_density_kgm3: 1.225
  wind_mps: [0, 0, 0]
flight:
  aero_model: thesis
  relative_tolerance: 1.0e-7
  absolute_tolerance: 1.0e-7
  sample_interval_s: 0.01
outputs:
  swing_csv: true
  flight_csv: true
  replay: true
  plots: true
