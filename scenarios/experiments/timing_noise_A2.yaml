# Thesis Sec. 5.2, "Swing Timing Variation", driver A2 (Table 4.2: driver
# A1's head, shaft and grip, 1 in shorter, without A1's 8 g butt
# counterweight): the optimised swing swung 100 more times with every
# activation timing moved by uniform noise of ±6 ms, the ball fixed where
# the optimal swing struck it.
#   golfdrive noise scenarios/experiments/timing_noise_A2.yaml --out results/timing_noise_A2 --threads 2
# Its twin is timing_noise_A1.yaml; the golfer, tee and noise are the same.
#
# Schedule: ../schedules/optimised_A2.yaml, this driver's own optimum (thesis
# Table 5.5; experiments/driver_optimum.yaml: a search around the rigid
# nominal optimum with this flexible club), by reference.
# Tee: the 4 in tee with the ball where that swing's centre-face impact
# sits in the thesis's ball window with this club (`golfdrive window` on a
# simulate copy of this file: ball offsets 189.2 / -59.5 mm). Find them
# again when the schedule changes.
#
# Published numbers (signs of conventions.md: the thesis's R is +, L is −).
# Table 5.5, the optimal drive, driver A2: clubhead_speed_mph 106.1,
#   attack_angle_deg 12.9, club_path_deg 5.7, face_angle_deg 2.6;
#   ball_speed_mph 156.5, launch_angle_deg 18.6, launch_direction_deg 3.0,
#   backspin_rpm 1940, sidespin_rpm -269, carry_yd 277, offline_yd -0.7.
# Table 5.6, mean ± SD of the 100 noisy swings, driver A2:
#   clubhead_speed_mph 106.0 ± 0.7    attack_angle_deg 12.9 ± 0.9
#   club_path_deg 5.8 ± 0.7           face_angle_deg 2.5 ± 1.2
#   ball_speed_mph 154.2 ± 3.0        launch_angle_deg 18.8 ± 1.4
#   launch_direction_deg 3.8 ± 1.7    backspin_rpm 1920 ± 508
#   sidespin_rpm -300 ± 468           carry_yd 265.6 ± 13.1
#   offline_yd 1.2 ± 17.7             abs_offline_yd 15.0 ± 9.4
# Sec. 5.2 text: strike distance from the face centre 13.3 ± 9.1 mm
#   (strike_distance_mm); the mis-hits spread from high toe to low heel
#   (Fig. 5.3; summary.json strike_pattern).
name: timing_noise_A2
description: Driver A2, its optimised schedule, 100 swings with ±6 ms timing noise (thesis Sec. 5.2)
task: noise
seed: 1
golfer: ../golfers/default.yaml
club: ../clubs/A2.yaml
schedule: ../schedules/optimised_A2.yaml
schedule_provenance: golfdrive sweep scenarios/experiments/driver_optimum.yaml, variant A2 (thesis Sec. 3.5 cost)
tee:
  length_in: 4
  ball_x_offset_mm: 189.2          # golfdrive window, this schedule and club
  ball_z_offset_mm: -59.5          # golfdrive window, this schedule and club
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
  sample_interval_s: 0.01
noise:
  swings: 100                      # thesis Sec. 5.2
  timing_halfwidth_ms: 6           # thesis Sec. 5.2
  seed: 1
