# Thesis Sec. 5.3, "Effect of wind on optimal launch conditions": still air,
# a 10 mph headwind (−X) and a 10 mph tailwind (+X), driver A1, the
# activation timings and the tee height optimised together (the optimize
# section's optimize_tee_length: a 1.5-4 in tee, the ball's bottom 1-3.5
# in above the ground) for carry under the Sec. 3.5.1 cost. Each
# variant is optimised by optimize_from_nominal.yaml's search around the
# nominal optimum (3,000 evaluations, about 3 min on two threads;
# docs/sweep.md says why not from Table 4.4).
#   golfdrive sweep scenarios/experiments/wind.yaml --out results/wind --threads 2
#
# Driver A1 at 46 in: the thesis's no-wind column (Tables 5.7-5.8) equals
# its 46 in drive of Tables 5.1-5.2. 10 mph = 4.4704 m/s (the scenario's
# wind is in m/s, global frame).
#
# Published numbers: Table 5.7 (clubhead deliveries), Table 5.8 (launch and
# landing), Table 5.9 (teed ball position and tee height). Signs follow
# conventions.md: the thesis's "R" is +, its "L" is − (azimuth =
# club_path_deg, θ_hor = launch_direction_deg). Table 5.9's "tee height"
# of 3.4/4.0/3.0 in reaches 4.0 in, the whole tee the rules allow, so it is
# read as the tee's length (tee_length_in: the ball's bottom plus the 0.5 in
# in the ground). Its ball position is in the global frame, origin below the
# pelvis at address (conventions.md, as in the thesis).
name: wind
description: Optimised drives in still air, a 10 mph headwind and a 10 mph tailwind, tee height optimised (thesis Sec. 5.3)
task: sweep
base: ../optimize_from_nominal.yaml
thesis_source: thesis Tables 5.7-5.9
variants:
  - name: no_wind
    set: {club.length_in: 46, optimize.optimize_tee_length: true}
    thesis:  # Tables 5.7-5.9, Nominal (No Wind)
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
      ball_x_m: 0.185
      ball_z_m: 1.119
      tee_length_in: 3.4
  - name: headwind_10mph
    set: {club.length_in: 46, optimize.optimize_tee_length: true, weather: {wind_mps: [-4.4704, 0, 0]}}
    thesis:  # Tables 5.7-5.9, 10 mph Head
      clubhead_speed_mph: 107.4
      attack_angle_deg: 13.5
      club_path_deg: 8.0
      face_angle_deg: 4.2
      ball_speed_mph: 158.4
      launch_angle_deg: 18.8
      launch_direction_deg: 5.2
      backspin_rpm: 1810
      sidespin_rpm: -391
      carry_yd: 260
      offline_yd: -0.9
      ball_x_m: 0.157
      ball_z_m: 1.135
      tee_length_in: 4.0
  - name: tailwind_10mph
    set: {club.length_in: 46, optimize.optimize_tee_length: true, weather: {wind_mps: [4.4704, 0, 0]}}
    thesis:  # Tables 5.7-5.9, 10 mph Tail
      clubhead_speed_mph: 108.4
      attack_angle_deg: 11.0
      club_path_deg: 6.8
      face_angle_deg: 3.2
      ball_speed_mph: 158.9
      launch_angle_deg: 18.4
      launch_direction_deg: 4.2
      backspin_rpm: 2440
      sidespin_rpm: -379
      carry_yd: 296
      offline_yd: 3.6
      ball_x_m: 0.140
      ball_z_m: 1.135
      tee_length_in: 3.0
