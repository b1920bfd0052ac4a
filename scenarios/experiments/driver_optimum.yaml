# Thesis Sec. 5.2, the optimal drives of drivers A1 and A2 (Table 5.5),
# the start of the timing-noise study: each driver's activation timings
# optimised for carry (Sec. 3.5.1 cost) with its flexible shaft (the
# clubs/ files: A1 45.75 in with an 8 g butt counterweight, A2 1 in
# shorter without it), on the nominal 4 in tee. Each variant is optimised
# by optimize_from_nominal.yaml's search around the rigid nominal optimum
# (3,000 evaluations; docs/sweep.md says why not from Table 4.4). Its
# schedule.yaml is what scenarios/schedules/optimised_A1.yaml and
# optimised_A2.yaml hold, which the noise studies
# timing_noise_A1.yaml / timing_noise_A2.yaml swing.
#   golfdrive sweep scenarios/experiments/driver_optimum.yaml --out results/driver_optimum --threads 2
#
# Published numbers: Table 5.5. Signs follow conventions.md: the thesis's
# "R" is +, its "L" is − (azimuth = club_path_deg, θ_hor =
# launch_direction_deg).
name: driver_optimum
description: Optimised drives with the flexible drivers A1 and A2 (thesis Sec. 5.2, Table 5.5)
task: sweep
base: ../optimize_from_nominal.yaml
thesis_source: thesis Table 5.5
variants:
  - name: A1
    set: {club: clubs/A1.yaml}
    thesis:  # Table 5.5, Driver A1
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
  - name: A2
    set: {club: clubs/A2.yaml}
    thesis:  # Table 5.5, Driver A2
      clubhead_speed_mph: 106.1
      attack_angle_deg: 12.9
      club_path_deg: 5.7
      face_angle_deg: 2.6
      ball_speed_mph: 156.5
      launch_angle_deg: 18.6
      launch_direction_deg: 3.0
      backspin_rpm: 1940
      sidespin_rpm: -269
      carry_yd: 277
      offline_yd: -0.7
