# The timing-noise study of the robust nominal optimum
# (schedules/optimised_robust.yaml, the answer of optimize_robust.yaml;
# docs/noise.md "Robust against brittle"): the setup of
# timing_noise_nominal.yaml, 100 swings of ±6 ms (thesis Sec. 5.2).
#   golfdrive noise scenarios/experiments/timing_noise_robust.yaml --out results/noise_robust --threads 2
# Tee: the optimum's swing dips 5.03 mm into the ground, so the robust
# cost judged it with the hips raised by that much (Sec. 3.5.3 item 3). A
# drive has no hip raise; the same swing relative to its ball is the
# unraised one with the ball 5.03 mm lower, on a 3.8018 in tee (the
# ground under the flight 5 mm higher than the cost had it: < 0.01 yd of
# carry). Offsets: `golfdrive window` on a simulate copy of this file.
name: timing_noise_robust
description: The robust nominal optimum (rigid A1, 46 in), 100 swings with ±6 ms timing noise
task: noise
seed: 1
golfer: ../golfers/default.yaml
club:
  name: thesis driver A1 (representative), rigid
  model: rigid
  length_in: 46
  butt_counterweight_g: 8
  head:
    loft_deg: 10.5
    mass_g: 204.35
schedule: ../schedules/optimised_robust.yaml
schedule_provenance: golfdrive optimize scenarios/optimize_robust.yaml (the robust cost, docs/optimize.md)
tee:
  length_in: 3.8018                # 4 in less the 5.03 mm hip raise of the robust optimum (see above)
  ball_x_offset_mm: 130.4          # golfdrive window, this schedule and club
  ball_z_offset_mm: -123.9         # golfdrive window, this schedule and club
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
