# 2026-12-22: mpteb.selection.clear_of_predictions off and on in the
# two smaller crowds on 40 more development seeds, 121-160 (see
# select_clear.yaml; select_clear_other_scenes.yaml has seeds 101-120).
# Run: mpteb experiment experiments/development/select_clear_crowds.yaml --out out/dev_select_clear_crowds --jobs 2
name: select_clear_crowds
scenarios: [crowd_5, crowd_10]
planners: [mpteb]
seeds: {first: 121, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: "off", params: {mpteb: {selection: {clear_of_predictions: false}}}}
  - {name: "on", params: {mpteb: {selection: {clear_of_predictions: true}}}}
