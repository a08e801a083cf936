# 2026-12-22: mpteb.selection.clear_of_predictions off and on beyond
# the paper's scenes (see select_clear.yaml), development seeds 101-120.
# Run: mpteb experiment experiments/development/select_clear_other_scenes.yaml --out out/dev_select_clear_other_scenes --jobs 2
name: select_clear_other_scenes
scenarios: [crossing_90, overtaking, group_of_three, doorway, crowd_5, crowd_10]
planners: [mpteb]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: "off", params: {mpteb: {selection: {clear_of_predictions: false}}}}
  - {name: "on", params: {mpteb: {selection: {clear_of_predictions: true}}}}
