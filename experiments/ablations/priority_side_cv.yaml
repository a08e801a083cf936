# priority_side.yaml's two settings of the priority-side term with the
# other ablations' setting: constant-velocity predictions, ground-truth
# perception, people who react and scripted people (as reactive.yaml).
# Run: mpteb experiment experiments/ablations/priority_side_cv.yaml --out out/ablation_priority_cv
name: priority_side_cv
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90]
planners: [mpteb]
seeds: {first: 1, count: 10}
predictors: [cv]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: w2_r4_reactive, params: {mpteb: {priority_side: {weight: 2.0, range: 4.0}}}}
  - {name: w10_r6_reactive, params: {mpteb: {priority_side: {weight: 10.0, range: 6.0}}}}
  - {name: w2_r4_scripted, params: {mpteb: {priority_side: {weight: 2.0, range: 4.0}}}, scenario: {social_force: {react_to_robot: false}}}
  - {name: w10_r6_scripted, params: {mpteb: {priority_side: {weight: 10.0, range: 6.0}}}, scenario: {social_force: {react_to_robot: false}}}
