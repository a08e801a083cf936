# 2026-12-22: mpteb.selection.clear_of_predictions on Table 1's own
# seeds 1-10, alone and with giving way (see select_clear.yaml; the key is
# off in Table 1, whose rows are the "off" cells here).
# Run: mpteb experiment experiments/development/select_clear_table_seeds.yaml --out out/dev_select_clear_table_seeds --jobs 2
name: select_clear_table_seeds
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: {first: 1, count: 10}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: "on", params: {mpteb: {selection: {clear_of_predictions: true}}}}
  - {name: give_way_on, params: {mpteb: {give_way: {enabled: true}, selection: {clear_of_predictions: true}}}}
