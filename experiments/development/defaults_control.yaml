# 2026-12-22: the control for defaults.yaml.  MP-TEB's time weight
# is now its own, twice teb's default (mpteb.weight_optimaltime 2); here
# teb and hteb run at that weight too (weight_optimaltime 2; MP-TEB is not
# run: its rows at time weight 2 are seeds40.yaml's), on the same 40
# development seeds in Table 1's setting.
# paper/README.md, "New defaults".
# Run: mpteb experiment experiments/development/defaults_control.yaml --out out/dev_defaults_control --jobs 2
name: defaults_control
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [teb, hteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: ot2, params: {weight_optimaltime: 2}}
