# MP-TEB without each social edge of eq. 8 in turn (edges: {<name>:
# {enabled: false}}), and with the personal-space term (off by default),
# against the full planner, on the paper's four scenarios and two of ours.
# Run: mpteb experiment experiments/ablations/social_edges.yaml --out out/ablation_edges
name: social_edges
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90, crowd_10]
planners: [mpteb]
seeds: {first: 1, count: 10}
predictors: [cv]
perceptions: [gt]
params: ../table1_params.yaml
variants:
  - {name: full}
  - {name: no_human_like, params: {edges: {human_like: {enabled: false}}}}
  - {name: no_predicted_human, params: {edges: {predicted_human: {enabled: false}}}}
  - {name: no_priority_side, params: {edges: {priority_side: {enabled: false}}}}
  - {name: with_personal_space, params: {mpteb: {weight_personal_space: 1.0}}}  # off by default
