# MP-TEB's homotopy classes around each person where the robot would meet
# them (mpteb.class_search.meeting_points 6 s) or where they are now (0, the
# default), with the other ablations' setting: constant-velocity
# predictions, ground-truth perception, people who react to the robot and
# scripted people who do not (as reactive.yaml).  Its `now` cells are
# reactive.yaml's mpteb cells.
# Run: mpteb experiment experiments/ablations/meeting_points_cv.yaml --out out/ablation_meeting_cv
name: meeting_points_cv
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90]
planners: [mpteb]
seeds: {first: 1, count: 10}
predictors: [cv]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: meeting_reactive, params: {mpteb: {class_search: {meeting_points: {enabled: true, horizon: 6.0}}}}}
  - {name: now_reactive, params: {mpteb: {class_search: {meeting_points: {enabled: false}}}}}
  - {name: meeting_scripted, params: {mpteb: {class_search: {meeting_points: {enabled: true, horizon: 6.0}}}}, scenario: {social_force: {react_to_robot: false}}}
  - {name: now_scripted, params: {mpteb: {class_search: {meeting_points: {enabled: false}}}}, scenario: {social_force: {react_to_robot: false}}}
