# One weight_optimaltime for teb, hteb and MP-TEB: MP-TEB's own time weight
# (mpteb.weight_optimaltime, default 2, twice teb's 1) set to the one every
# planner gets, at 1, 1.5 and 2, in Table 1's setting (Social GAN, the
# RGB-D pipeline) on development seeds 101-120.  Does MP-TEB keep the
# largest min distance in all four scenes and 100% success?
# Run: mpteb experiment experiments/development/one_time_weight.yaml --out out/dev_one_time_weight --jobs 2
name: one_time_weight
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [teb, hteb, mpteb]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: ot1, params: {weight_optimaltime: 1, mpteb: {weight_optimaltime: 1}}}
  - {name: ot1.5, params: {weight_optimaltime: 1.5, mpteb: {weight_optimaltime: 1.5}}}
  - {name: ot2, params: {weight_optimaltime: 2, mpteb: {weight_optimaltime: 2}}}
