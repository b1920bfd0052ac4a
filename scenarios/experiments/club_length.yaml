# Thesis Sec. 5.1.1, "A reduction in allowable driver length": driver A1
# length-scaled to 44, 46 and 48 in, a 4 in tee (3.5 in above the ground),
# the activation timings optimised for carry (Sec. 3.5.1 cost) at each
# length. Here the club's length_in changes and each variant is optimised
# by optimize_from_nominal.yaml's search around the nominal optimum
# (3,000 evaluations, about 3 min on two threads; docs/sweep.md says why
# not from Table 4.4), wider than the base's (CMA-ES σ0 0.03 and 40 % of
# the budget, against 0.01 and 10 %): on a 48 in club the nominal swing
# is past the ranges of motion (110.5 mph, 62 yd right), and the base's
# narrow search stayed at the first feasible swing it found (107.4 mph,
# 281.7 yd, shorter than the 46 in's 284.5 yd; the wider search: 287 yd).
# The
# base's club has the default shaft profile (shaft/beam.h, 44 in raw); the
# 48 in club installs 45.5 in of shaft, so all three take the same profile
# on a 46 in raw shaft, cut to length at the tip (the rigid club's shaft
# mass is the profile's integral over the installed part from the butt).
#   golfdrive sweep scenarios/experiments/club_length.yaml --out results/club_length --threads 2
#
# Published numbers: Table 5.1 (clubhead deliveries) and Table 5.2 (launch
# and landing). Signs follow conventions.md: the thesis's "R" is +, its
# "L" is − (azimuth = club_path_deg, θ_hor = launch_direction_deg).
# Table 5.2's row labels are lost in the thesis text; its rows are read in
# the order of Tables 5.4 and 5.8 (v_b, θ_vert, θ_hor, ω_back, ω_side,
# carry, offline), which its 46 in column confirms: it equals their 4 in /
# no-wind column number for number.
name: club_length
description: Optimised drives with driver A1 at 44, 46 and 48 in (thesis Sec. 5.1.1)
task: sweep
base: ../optimize_from_nominal.yaml
thesis_source: thesis Tables 5.1-5.2
variants:
  - name: 44in
    set: {club.length_in: 44, club.shaft: {length_in: 46}, optimize.global_share: 0.4, optimize.initial_step: 0.03}
    thesis:  # Tables 5.1-5.2, 44 Inches
      clubhead_speed_mph: 105.1
      attack_angle_deg: 13.0
      club_path_deg: 8.2
      face_angle_deg: 4.3
      ball_speed_mph: 154.9
      launch_angle_deg: 19.1
      launch_direction_deg: 5.3
      backspin_rpm: 2000
      sidespin_rpm: -396
      carry_yd: 274
      offline_yd: 4.0
  - name: 46in
    set: {club.length_in: 46, club.shaft: {length_in: 46}, optimize.global_share: 0.4, optimize.initial_step: 0.03}
    thesis:  # Tables 5.1-5.2, 46 Inches
      clubhead_speed_mph: 108.2
      attack_angle_deg: 13.4
      club_path_deg: 6.8
      face_angle_deg: 3.1
      ball_speed_mph: 159.3
      launch_angle_deg: 19.7
      launch_direction_deg: 4.1
      backspin_rpm: 2110
      sidespin_rpm: -357
      carry_yd: 281
      offline_yd: -0.5
  - name: 48in
    set: {club.length_in: 48, club.shaft: {length_in: 46}, optimize.global_share: 0.4, optimize.initial_step: 0.03}
    thesis:  # Tables 5.1-5.2, 48 Inches
      clubhead_speed_mph: 110.3
      attack_angle_deg: 11.7
      club_path_deg: 5.8
      face_angle_deg: 2.5
      ball_speed_mph: 162.3
      launch_angle_deg: 18.0
      launch_direction_deg: 3.4
      backspin_rpm: 2160
      sidespin_rpm: -305
      carry_yd: 286
      offline_yd: -0.2
