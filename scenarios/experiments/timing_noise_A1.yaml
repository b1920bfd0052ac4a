# Thesis Sec. 5.2, "Swing Timing Variation", driver A1: the optimised swing
# swung 100 more times with every activation timing moved by uniform noise
# of ±6 ms ("the largest tested that would ensure all swings still made
# contact"), the ball fixed where the optimal swing struck it.
#   golfdrive noise scenarios/experiments/timing_noise_A1.yaml --out results/timing_noise_A1 --threads 2
# Its twin timing_noise_A2.yaml swings driver A2 (1 in shorter, no 8 g butt
# counterweight) with its own optimum and tee.
#
# Schedule: ../schedules/optimised_A1.yaml, this driver's own optimum (thesis
# Table 5.5; experiments/driver_optimum.yaml: a search around the rigid
# nominal optimum with this flexible club), by reference.
# Tee: the 4 in tee with the ball where that swing's centre-face impact
# sits in the thesis's ball window with this club (`golfdrive window` on a
# simulate copy of this file: ball offsets 259.5 / -102.2 mm). Find them
# again when the schedule changes.
#
# Published numbers (signs of conventions.md: the thesis's R is +, L is −).
# Table 5.5, the optimal drive, driver A1: clubhead_speed_mph 108.2,
#   attack_angle_deg 13.4, club_path_deg 6.8, face_angle_deg 3.1;
#   ball_speed_mph 159.3, launch_angle_deg 19.7, launch_direction_deg 4.1,
#   backspin_rpm 2110, sidespin_rpm -357, carry_yd 281, offline_yd -0.5.
# Table 5.6, mean ± SD of the 100 noisy swings, driver A1:
#   clubhead_speed_mph 108.1 ± 0.8    attack_angle_deg 13.6 ± 0.9
#   club_path_deg 6.9 ± 0.6           face_angle_deg 3.0 ± 1.3
#   ball_speed_mph 156.7 ± 3.4        launch_angle_deg 19.8 ± 1.5
#   launch_direction_deg 4.3 ± 1.6    backspin_rpm 2065 ± 555
#   sidespin_rpm -429 ± 452           carry_yd 270.0 ± 12.5
#   offline_yd -4.2 ± 18.2            abs_offline_yd 16.0 ± 9.4
# Sec. 5.2 text: strike distance from the face centre 14.0 ± 9.1 mm
#   (strike_distance_mm); the mis-hits spread from high toe to low heel
#   (Fig. 5.3; summary.json strike_pattern).
name: timing_noise_A1
description: Driver A1, its optimised schedule, 100 swings with ±6 ms timing noise (thesis Sec. 5.2)
task: noise
seed: 1
golfer: ../golfers/default.yaml
club: ../clubs/A1.yaml
schedule: ../schedules/optimised_A1.yaml
schedule_provenance: golfdrive sweep scenarios/experiments/driver_optimum.yaml, variant A1 (thesis Sec. 3.5 cost)
tee:
  length_in: 4
  ball_x_offset_mm: 259.5          # golfdrive window, this schedule and club
  ball_z_offset_mm: -102.2          # golfdrive window, this schedule and club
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
