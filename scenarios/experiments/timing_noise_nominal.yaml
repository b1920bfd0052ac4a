# The timing-noise study of the brittle nominal optimum, the baseline of the
# robust optimisation (docs/noise.md "Robust against brittle"): the setup of
# optimize_from_nominal.yaml and optimize_robust.yaml (default golfer,
# driver A1 at 46 in as a rigid body, 4 in tee) with the nominal optimum
# (schedules/optimised_nominal.yaml), 100 swings of ±6 ms (thesis Sec. 5.2).
#   golfdrive noise scenarios/experiments/timing_noise_nominal.yaml --out results/noise_nominal --threads 2
# Tee: where that swing's centre-face impact sits in the ball window with
# this club (`golfdrive window` on a simulate copy of this file).
name: timing_noise_nominal
description: The brittle nominal optimum (rigid A1, 46 in), 100 swings with ±6 ms timing noise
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
schedule: ../schedules/optimised_nominal.yaml
schedule_provenance: the nominal optimum (optimize_nominal.yaml's answer, thesis Sec. 3.5 cost)
tee:
  length_in: 4
  ball_x_offset_mm: 210.2          # golfdrive window, this schedule and club
  ball_z_offset_mm: -106.7         # golfdrive window, this schedule and club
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
