# The nominal optimisation (thesis Sec. 3.5, issue "optimal control"): the
# default golfer with driver A1 length-scaled to 46 in (Sec. 5.1; 8 g butt
# counterweight, D3) as a rigid body on a 4 in tee. The start point is the
# optimised nominal schedule (a run never answers worse than its start,
# docs/optimize.md); the experiments of scenarios/experiments/ re-optimise
# each variant from it. 14,000 evaluations: about 16 min on two threads.
#   golfdrive optimize scenarios/optimize_nominal.yaml --out results/optimize --threads 2
name: optimize_nominal
description: Swing-timing optimisation, default golfer, driver A1 (rigid), 4 in tee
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
schedule_provenance: start point of the search (the optimised nominal schedule)
tee:
  length_in: 4
optimize:
  algorithm: cmaes
  local_stage: true
  max_evals: 14000
