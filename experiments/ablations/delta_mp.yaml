# The scale of every social term (eq. 8's delta_mp, > 0).  MP-TEB without
# its terms (mpteb: {terms: []}) hands the people to TEB as constant-
# velocity obstacles (planners/mpteb_planner.h), i.e. it is the hteb planner.
# Run: mpteb experiment experiments/ablations/delta_mp.yaml --out out/ablation_delta_mp
name: delta_mp
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: {first: 1, count: 10}
predictors: [cv]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: delta_0.25, params: {mpteb: {delta_mp: 0.25}}}
  - {name: delta_0.5, params: {mpteb: {delta_mp: 0.5}}}
  - {name: delta_1, params: {mpteb: {delta_mp: 1.0}}}
  - {name: delta_2, params: {mpteb: {delta_mp: 2.0}}}
  - {name: delta_4, params: {mpteb: {delta_mp: 4.0}}}
