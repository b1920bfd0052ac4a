# The nominal optimisation (thesis Sec. 3.5): the default golfer with
# driver A1 length-scaled to 46 in (Sec. 5.1; 8 g butt counterweight, D3)
# as a rigid body on a 4 in tee, from Table 4.4's schedule. A continuation
# on the shoulder torque (docs/optimize.md "Continuation"): the search
# starts on a weaker golfer (T_s 115 N.m), whose exploration finds swings
# that strike the ball and whose full-cost rounds pull them inside the
# ranges of motion, then follows the optimum as T_s rises to the golfer's
# own 160 N.m (Table 3.1). 20,480 evaluations (the shares are the steps'
# budgets, 4,800 / 2,880 / 1,920 / 1,920 / 1,920 / 3,840 / 3,200): 15.6 min
# on two threads, giving schedules/optimised_nominal.yaml (107.3 mph,
# 283.3 yd; its header has every step). The experiments of
# scenarios/experiments/ start from that answer (optimize_from_nominal.yaml).
#   golfdrive optimize scenarios/optimize_nominal.yaml --out results/optimize --threads 2
name: optimize_nominal
description: Swing-timing optimisation, default golfer, driver A1 (rigid), 4 in tee
task: optimize
seed: 3                          # docs/optimize.md: the seed decides which basin step 1 explores
golfer: golfers/default.yaml
club:
  name: thesis driver A1 (representative), rigid
  model: rigid
  length_in: 46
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
  max_evals: 20480
  explore_rounds: 1
  continuation:
    - {shoulder_total_Nm: 115, share: 0.234375, explore_share: 0.3, restarts: 2, global_share: 0.9}
    - {shoulder_total_Nm: 115, share: 0.140625, explore_share: 0, restarts: 1, global_share: 0.4, initial_step: 0.05}
    - {shoulder_total_Nm: 125, share: 0.09375, explore_share: 0, restarts: 1, global_share: 0.4, initial_step: 0.03}
    - {shoulder_total_Nm: 135, share: 0.09375, explore_share: 0, restarts: 1, global_share: 0.4, initial_step: 0.03}
    - {shoulder_total_Nm: 145, share: 0.09375, explore_share: 0, restarts: 1, global_share: 0.4, initial_step: 0.03}
    - {share: 0.1875, explore_share: 0, restarts: 1, global_share: 0.6, initial_step: 0.05}
    - {share: 0.15625, explore_share: 0, restarts: 1, global_share: 0.3, initial_step: 0.02}
