# Development runs for a margin against Social GAN's bias in multi_persons
# (paper/README.md, "Why" point 5: its samples put the oncoming person
# 0.10-0.16 m further from the robot than they walk): MP-TEB's
# predicted_human.min_distance 0.5 m (the default) against 0.65 and 0.8 m, in Table 1's
# setting on development seeds 101-110, which no table or ablation uses.
# Run: mpteb experiment experiments/development/human_margin.yaml --out out/dev_margin
name: human_margin
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: {first: 101, count: 10}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: d0.5, params: {mpteb: {predicted_human: {min_distance: 0.5}, give_way: {passing_distance: 0.5}}}}
  - {name: d0.65, params: {mpteb: {predicted_human: {min_distance: 0.65}, give_way: {passing_distance: 0.65}}}}
  - {name: d0.8, params: {mpteb: {predicted_human: {min_distance: 0.8}, give_way: {passing_distance: 0.8}}}}
