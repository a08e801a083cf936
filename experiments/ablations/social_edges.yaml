# MP-TEB without each social term of eq. 8 in turn (mpteb: {<term>:
# {enabled: false}}; without predicted_human the people are constant-
# velocity obstacles of TEB, eq. 6 as printed), and with the personal-space
# term (not in the default terms), against the full planner
# (presets/defaults.yaml), on the paper's four scenarios and two of ours.
# Run: mpteb experiment experiments/ablations/social_edges.yaml --out out/ablation_edges
name: social_edges
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90, crowd_10]
planners: [mpteb]
seeds: {first: 1, count: 10}
predictors: [cv]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: full}
  - {name: no_human_like, params: {mpteb: {human_like: {enabled: false}}}}
  - {name: no_predicted_human, params: {mpteb: {predicted_human: {enabled: false}}}}
  - {name: no_priority_side, params: {mpteb: {priority_side: {enabled: false}}}}
  - {name: with_personal_space, params: {mpteb: {terms: [human_like, predicted_human, priority_side, personal_space], personal_space: {weight: 1.0}}}}
