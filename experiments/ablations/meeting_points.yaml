# Where MP-TEB's homotopy classes go around a person: where the robot would
# meet them (mpteb.class_search.meeting_points 6 s, an option since 2026-12-17) or where they are now (0, the default), in Table 1's setting
# (simulated perception, Social GAN 20VP-20 zara1, 3 samples) on the
# paper's four scenarios and four of ours.  The option looked good on
# development seeds 101-106; this file runs the table's seeds 1-10
# (meeting_points_cv.yaml: the other ablations' setting).
# Run: mpteb experiment experiments/ablations/meeting_points.yaml --out out/ablation_meeting
name: meeting_points
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90, overtaking, group_of_three, crowd_10]
planners: [mpteb]
seeds: {first: 1, count: 10}
predictors: [sgan]
perceptions: [sim]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: meeting, params: {mpteb: {class_search: {meeting_points: {enabled: true, horizon: 6.0}}}}}
  - {name: now, params: {mpteb: {class_search: {meeting_points: {enabled: false}}}}}
