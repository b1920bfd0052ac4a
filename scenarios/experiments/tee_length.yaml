# Thesis Sec. 5.1.2, "A reduction in allowable tee length": tees of 2, 3 and
# 4 in (0.5 in of each in the ground), the 46 in version of driver A1 from
# Sec. 5.1.1, the activation timings optimised for carry (Sec. 3.5.1 cost)
# on each tee. Each variant is optimised by optimize_from_nominal.yaml's
# search around the nominal optimum (3,000 evaluations, about 3 min on two
# threads; docs/sweep.md says why not from Table 4.4).
#   golfdrive sweep scenarios/experiments/tee_length.yaml --out results/tee_length --threads 2
#
# Published numbers: Table 5.3 (clubhead deliveries) and Table 5.4 (launch
# and landing). Signs follow conventions.md: the thesis's "R" is +, its
# "L" is − (azimuth = club_path_deg, θ_hor = launch_direction_deg).
name: tee_length
description: Optimised drives from 2, 3 and 4 in tees, driver A1 at 46 in (thesis Sec. 5.1.2)
task: sweep
base: ../optimize_from_nominal.yaml
thesis_source: thesis Tables 5.3-5.4
variants:
  - name: 2in
    set: {club.length_in: 46, tee.length_in: 2}
    thesis:  # Tables 5.3-5.4, 2.0 Inches
      clubhead_speed_mph: 102.3
      attack_angle_deg: 7.0
      club_path_deg: -0.2
      face_angle_deg: -1.8
      ball_speed_mph: 150.1
      launch_angle_deg: 14.6
      launch_direction_deg: -1.3
      backspin_rpm: 2420
      sidespin_rpm: 112
      carry_yd: 252
      offline_yd: -1.0
      tee_length_in: 2.0
  - name: 3in
    set: {club.length_in: 46, tee.length_in: 3}
    thesis:  # Tables 5.3-5.4, 3.0 Inches
      clubhead_speed_mph: 109.6
      attack_angle_deg: 10.2
      club_path_deg: 2.7
      face_angle_deg: -0.7
      ball_speed_mph: 160.7
      launch_angle_deg: 17.5
      launch_direction_deg: 0.2
      backspin_rpm: 2460
      sidespin_rpm: -334
      carry_yd: 278
      offline_yd: -16.4
      tee_length_in: 3.0
  - name: 4in
    set: {club.length_in: 46, tee.length_in: 4}
    thesis:  # Tables 5.3-5.4, 4.0 Inches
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
      tee_length_in: 4.0
