# The thesis's default golfer (Sec. 3.1.1): a 174 cm, 73 kg right-handed
# male, with a 45.75 in rigid driver. Every key is optional; the values
# here are the code's defaults. The tee is not the golfer's: a scenario's
# tee.length_in or golfdrive swing --tee-length-in sets it.
height_cm: 174
mass_kg: 73
head_neck_on_torso: true
torso_forward_tilt_deg: 35
torso_side_tilt_deg: 10
pelvis_stiffness_N_per_m: 3000
pelvis_damping_Ns_per_m: 800
pelvis_force_N: 600
shoulder_torque_split: vector     # T_s the torque vector's magnitude (docs/golfer.md); or sum (Eq. 3.3 as printed)
address:
  ball_x_mm: 100
  elbow_target_deg: -20
  max_shoulder_adjust_mm: 30
  pelvis_height_min: 0.40
  pelvis_height_max: 0.55
club:
  model: rigid
  length_in: 45.75
  shaft_mass_g: 62
  grip_mass_g: 50
  hand_spacing_mm: 60
swing:
  duration_s: 1.2
  integrator: rk_merson
  accuracy: 1.0e-4
  loop_tolerance_m: 1.0e-7
  sample_interval_ms: 2
