# hteb's class screening (selection_screening_iterations /
# selection_screening_keep) against teb's full optimisation of every band,
# for hteb and for MP-TEB on its hteb base, with people who react to the
# robot and with scripted ones who do not.  k1keep2 is the default.
# Run: mpteb experiment experiments/ablations/screening.yaml --out out/ablation_screening
name: screening
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90]
planners: [hteb, mpteb]
seeds: {first: 1, count: 10}
predictors: [cv]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: full_reactive, params: {selection_screening_iterations: 0}}
  - {name: full_scripted, params: {selection_screening_iterations: 0}, scenario: {social_force: {react_to_robot: false}}}
  - {name: k1keep2_reactive, params: {selection_screening_iterations: 1, selection_screening_keep: 2}}
  - {name: k1keep2_scripted, params: {selection_screening_iterations: 1, selection_screening_keep: 2}, scenario: {social_force: {react_to_robot: false}}}
  - {name: k2keep2_reactive, params: {selection_screening_iterations: 2, selection_screening_keep: 2}}
  - {name: k2keep2_scripted, params: {selection_screening_iterations: 2, selection_screening_keep: 2}, scenario: {social_force: {react_to_robot: false}}}
