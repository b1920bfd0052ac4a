# Reference swing: the thesis's Table 4.4 schedule, default golfer, driver A1 with its flexible shaft, 4 in tee.
# In this model the clubhead passes the ball half a metre inside (a miss;
# docs/golfer.md), so the record keeps the swing's time series: trunk and
# arm joints, clubhead speed, shaft deflections. The swing stops at 1.065 s,
# just past the ball plane (1.060 s): in this miss the undamped shaft has
# left the modal element's valid range from 0.98 s and whips far outside it
# in the follow-through.
# Regenerate deliberately with: golfdrive reference --update
name: reference_table_4_4_flexible
description: Table 4.4 schedule, flexible club, 4 in tee
task: simulate
seed: 1
golfer: ../../scenarios/golfers/default.yaml
club: ../../scenarios/clubs/A1.yaml
schedule: ../../scenarios/schedules/table_4_4.yaml
schedule_provenance: thesis Table 4.4
tee:
  length_in: 4
swing:
  duration_s: 1.065
  accuracy: 1.0e-4
  sample_interval_ms: 2
  stop_at_impact: false
flight:
  sample_interval_s: 0.01
