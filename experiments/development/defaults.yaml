# 2026-12-22: how MP-TEB's defaults were chosen.  The options added from
# 2026-12-18 to 2026-12-22 (give_way, selection.clear_of_predictions,
# priority_side.margin_within_walls, predicted_human.weight 100,
# predicted_human.constant_velocity_sample 0.5), each measured alone before and none
# adopted, and a time weight for MP-TEB of its own (then a factor of teb's,
# now mpteb.weight_optimaltime: 1 is teb's default, 2 twice it), in
# combination, on the 40 development
# seeds in Table 1's setting.  The criterion was the issue's goal, against
# the planners of the same seeds' seeds40.yaml (teb, DWA at their
# defaults): the largest minimum distance in all four scenes, every run a
# success, no slower than teb in three.  The variants are written against
# the defaults chosen here (the last but one is them); `before` is the
# defaults before them (experiments/presets/paper_eq8.yaml).
# paper/README.md, "New defaults".
# The control at one time weight for every planner is defaults_control.yaml.
# Run: mpteb experiment experiments/development/defaults.yaml --out out/dev_defaults --jobs 2
name: defaults
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - name: before
    params: {mpteb: {give_way: {enabled: false}, selection: {clear_of_predictions: false}, priority_side: {margin_within_walls: false}, predicted_human: {weight: 50, constant_velocity_sample: {enabled: false}}, weight_optimaltime: 1}}
  - name: gs
    params: {mpteb: {priority_side: {margin_within_walls: false}, predicted_human: {weight: 50, constant_velocity_sample: {enabled: false}}, weight_optimaltime: 1}}
  - name: gs_walls
    params: {mpteb: {predicted_human: {weight: 50, constant_velocity_sample: {enabled: false}}, weight_optimaltime: 1}}
  - name: gs_walls_m12
    params: {mpteb: {priority_side: {margin: 1.2}, predicted_human: {weight: 50, constant_velocity_sample: {enabled: false}}, weight_optimaltime: 1}}
  - name: gs_walls_m12_w100
    params: {mpteb: {priority_side: {margin: 1.2}, predicted_human: {constant_velocity_sample: {enabled: false}}, weight_optimaltime: 1}}
  - name: gs_walls_ot2
    params: {mpteb: {predicted_human: {weight: 50, constant_velocity_sample: {enabled: false}}}}
  - name: gs_ot2
    params: {mpteb: {priority_side: {margin_within_walls: false}, predicted_human: {weight: 50, constant_velocity_sample: {enabled: false}}}}
  - name: gs_walls_ot2_w100
    params: {mpteb: {predicted_human: {constant_velocity_sample: {enabled: false}}}}
  - name: gs_walls_ot2_cv05
    params: {mpteb: {predicted_human: {weight: 50}}}
  - name: gs_walls_ot2_w100_cv05
    params: {}
  - name: gs_walls_ot3_w100_cv05
    params: {mpteb: {weight_optimaltime: 3}}
