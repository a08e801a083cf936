# 2026-12-18: teb's time term (weight_optimaltime, teb's default 1,
# Table 1's value) at 2, 3 and 5 for the three TEB planners, in Table 1's
# setting on 40 development seeds (101-140); the weight-1 rows are
# seeds40.yaml's.  Found while tracing the corridor: the robots that fail
# there wait in the person's way, and a band that pays more for time
# waits less.  The weight is every planner's teb parameter, fixed before
# the comparison, so this is a finding about the setting, not a change of
# it (paper/README.md, "Why" point 2).  MP-TEB has its own time weight
# since 2026-12-22 (mpteb.weight_optimaltime, default 2): the
# variants set it to teb's, as these runs had it.
# Run: mpteb experiment experiments/development/time_weight.yaml --out out/dev_time_weight --jobs 2
name: time_weight
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [teb, hteb, mpteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: ot2, params: {weight_optimaltime: 2, mpteb: {weight_optimaltime: 2}}}
  - {name: ot3, params: {weight_optimaltime: 3, mpteb: {weight_optimaltime: 3}}}
  - {name: ot5, params: {weight_optimaltime: 5, mpteb: {weight_optimaltime: 5}}}
