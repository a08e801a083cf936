# The final check of one_time_weight.yaml on Table 1's seeds 1-10: the
# default rows (teb and hteb at weight_optimaltime 1, MP-TEB at its own 2)
# equal paper/results/table1/ run by run; ot1 gives every planner 1.
# Run: mpteb experiment experiments/development/one_time_weight_table_seeds.yaml --out out/dev_one_time_weight_table_seeds --jobs 2
name: one_time_weight_table_seeds
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [teb, hteb, mpteb]
seeds: {first: 1, count: 10}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: default}
  - {name: ot1, params: {weight_optimaltime: 1, mpteb: {weight_optimaltime: 1}}}
