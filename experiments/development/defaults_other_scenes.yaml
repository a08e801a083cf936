# 2026-12-22: MP-TEB's new defaults (defaults.yaml) beyond the
# paper's four scenes, against the defaults before them
# (`before`), on development seeds 101-120 in Table 1's setting.
# paper/README.md, "New defaults".
# Run: mpteb experiment experiments/development/defaults_other_scenes.yaml --out out/dev_defaults_other_scenes --jobs 2
name: defaults_other_scenes
scenarios: [crossing_90, overtaking, group_of_three, doorway, crowd_5, crowd_10]
planners: [mpteb]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - name: before
    params: {mpteb: {give_way: {enabled: false}, evasion: {enabled: false}, selection: {clear_of_predictions: false}, priority_side: {margin_within_walls: false}, predicted_human: {weight: 50, constant_velocity_sample: {enabled: false}}, weight_optimaltime: 1}}
  - {name: default, params: {}}
