# The second step of the robust nominal optimisation (docs/optimize.md
# "Robust optimisation"): from the answer of optimize_robust.yaml
# (schedules/optimised_robust.yaml), 16 draws instead of 8 (the first 8
# the same: one seed), because an optimum of 8 draws fits those draws (7 of
# 8 struck, 46 of 100 in a noise study): a short CMA-ES round (σ0 2 %),
# then the pattern search.
#   golfdrive optimize scenarios/optimize_robust_refine.yaml --out results/robust_refine --threads 2
# Measured: 876 evaluations, 470 s on two threads (shared); robust cost
# -141.1 (start -123.7), 11 of 16 draws struck; nominal swing 102.8 mph,
# 269.5 yd; 48 and 56 of 100 noisy swings struck (seeds 1, 2), docs/noise.md.
name: optimize_robust_refine
description: Robust search around the robust optimum (16 draws of ±6 ms timing noise), default golfer, driver A1 (rigid), 4 in tee
task: optimize
seed: 1
golfer: golfers/default.yaml
club:
  name: thesis driver A1 (representative), rigid
  model: rigid
  length_in: 46
  butt_counterweight_g: 8
  head:
    loft_deg: 10.5
    mass_g: 204.35
schedule: schedules/optimised_robust.yaml
schedule_provenance: the robust optimum of optimize_robust.yaml
tee:
  length_in: 4
optimize:
  algorithm: cmaes
  local_stage: true
  max_evals: 900
  global_share: 0.2
  initial_step: 0.02
  explore_share: 0
  restarts: 1
  robustness:
    draws: 16
    timing_noise_ms: 6
    miss_penalty_yd: 100
    off_face_penalty_yd: 50
