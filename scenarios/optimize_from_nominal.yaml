# A variant's optimisation for the what-if experiments of
# scenarios/experiments/ (thesis Chapter 5): the setup of
# optimize_nominal.yaml (default golfer, driver A1 at 46 in as a rigid
# body, 4 in tee), started from the nominal optimum
# (schedules/optimised_nominal.yaml) with a short search around it: a CMA-ES
# round of small steps (σ0 = 1 % of each range) on 10 % of the budget, then
# the pattern search of Sec. 3.5.4. 3,000 evaluations, 2.5-3 min on two
# threads. A sweep variant changes the club, tee or wind and this search
# finds that setup's optimum of the same golfer's swing (docs/sweep.md
# "Why a search from the nominal optimum": a full optimisation from
# Table 4.4 per variant lands in whichever basin its seed explores, so the
# comparison would measure the basin, not the variant).
#   golfdrive optimize scenarios/optimize_from_nominal.yaml --out results/from_nominal --threads 2
name: optimize_from_nominal
description: Search around the nominal optimum, default golfer, driver A1 (rigid), 4 in tee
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
  max_evals: 3000
  global_share: 0.1
  initial_step: 0.01
  explore_share: 0
  restarts: 1
