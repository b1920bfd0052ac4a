# The nominal optimisation (thesis Sec. 3.5, issue "optimal control"): the
# default golfer with driver A1 (45.75 in, 8 g butt counterweight, D3) as a
# rigid body on a 4 in tee; the start point is Table 4.4.
#   golfdrive optimize scenarios/optimize_nominal.yaml --out results/optimize --threads 2
name: optimize_nominal
description: Swing-timing optimisation, default golfer, driver A1 (rigid), 4 in tee
task: optimize
seed: 1
golfer: golfers/default.yaml
club:
  name: thesis driver A1 (representative), rigid
  model: rigid
  length_in: 45.75
  butt_counterweight_g: 8
  head:
    loft_deg: 10.5
    mass_g: 204.35
schedule: schedules/table_4_4.yaml
schedule_provenance: start point of the search (thesis Table 4.4)
tee:
  length_in: 4
optimize:
  algorithm: cmaes
  local_stage: true
  max_evals: 4000
