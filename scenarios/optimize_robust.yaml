# The robust nominal optimisation, an extension of the thesis's Sec. 3.5
# (it optimised the one unperturbed swing): the setup of
# optimize_from_nominal.yaml (default golfer, driver A1 at 46 in as a rigid
# body, 4 in tee), started from the nominal optimum
# (schedules/optimised_nominal.yaml), with each candidate scored by its
# mean drive cost over 8 timing-noise draws of ±6 ms (the thesis's noise,
# Sec. 5.2) on the nominal swing's tee: a missed draw costs +100 yd, an
# off-face one +50 yd, a struck one Eq. 3.16 (docs/optimize.md "Robust
# optimisation", scenarios/drive/robust_cost.h). The same 8 draws (seed 1)
# for every candidate. A CMA-ES round of 3 % steps on half the budget (the
# robust optimum of a brittle swing lies farther than the 1 % of
# optimize_from_nominal.yaml), then the pattern search.
#   golfdrive optimize scenarios/optimize_robust.yaml --out results/robust --threads 2
# Measured: 1,599 evaluations, 983 s on two threads shared with other runs;
# robust cost -199.7 (start -133.0); the answer is schedules/optimised_robust.yaml.
# It fits its 8 draws: 46-56 of 100 noisy swings strike the face (the
# brittle optimum 42-54), docs/noise.md "Robust against brittle".
name: optimize_robust
description: Robust search around the nominal optimum (8 draws of ±6 ms timing noise), default golfer, driver A1 (rigid), 4 in tee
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
schedule: schedules/optimised_nominal.yaml
schedule_provenance: the nominal optimum (optimize_nominal.yaml's answer)
tee:
  length_in: 4
optimize:
  algorithm: cmaes
  local_stage: true
  max_evals: 1600
  global_share: 0.5
  initial_step: 0.03
  explore_share: 0
  restarts: 1
  robustness:
    draws: 8
    timing_noise_ms: 6
    miss_penalty_yd: 100
    off_face_penalty_yd: 50
