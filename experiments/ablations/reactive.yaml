# People who react to the robot (the social force model's default) against
# scripted people who walk their routes as if it were not there.
# Run: mpteb experiment experiments/ablations/reactive.yaml --out out/ablation_reactive
name: reactive
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90]
planners: [dwa, teb, hteb, mpteb]
seeds: {first: 1, count: 10}
predictors: [cv]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: reactive}
  - {name: scripted, scenario: {social_force: {react_to_robot: false}}}
