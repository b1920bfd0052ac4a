# The thesis's Table 4.4 schedule on this model's golfer with driver A1 and
# a 4 in tee. Table 4.4 belongs to the thesis's own joint definitions: here
# the clubhead passes the ball's plane about half a metre inside it (see
# docs/golfer.md), so this scenario shows how a run reports a miss.
name: drive_table_4_4
description: Table 4.4 schedule, driver A1, 4 in tee (the clubhead misses the ball)
task: simulate
seed: 1
golfer: golfers/default.yaml
club: clubs/A1.yaml
schedule: schedules/table_4_4.yaml
schedule_provenance: thesis Table 4.4 (McNally-style optimised schedule of the thesis's model)
tee:
  length_in: 4
impact:
  model: petersen_mcphee_adjusted
swing:
  duration_s: 1.2
  accuracy: 1.0e-4
  sample_interval_ms: 2
  stop_at_impact: false
weather:
  air_density_kgm3: 1.225
  wind_mps: [0, 0, 0]
flight:
  sample_interval_s: 0.01
