# 2026-12-22: the stronger clearances of give_way_multi.yaml (with
# giving way), which each cost multi_persons one collision of 40 (a person
# walking into a robot stopped by the check of its first poses), now with
# mpteb.selection.clear_of_predictions, which takes the next band clear of
# the predictions instead of stopping; the 40 development seeds in Table
# 1's setting, all four paper scenes.
# Run: mpteb experiment experiments/development/select_clear_multi.yaml --out out/dev_select_clear_multi --jobs 2
name: select_clear_multi
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: w100, params: {mpteb: {give_way: {enabled: true}, selection: {clear_of_predictions: true}, predicted_human: {weight: 100}}}}
  - {name: w100_cv0.5, params: {mpteb: {give_way: {enabled: true}, selection: {clear_of_predictions: true}, predicted_human: {weight: 100, constant_velocity_sample: {enabled: true, share: 0.5}}}}}
