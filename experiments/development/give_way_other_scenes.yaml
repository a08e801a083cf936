# 2026-12-18: does giving way (mpteb.give_way) change the scenarios
# beyond the paper?  MP-TEB with and without it, development seeds
# 101-120, Table 1's setting otherwise.  paper/README.md, "Giving way".
# Run: mpteb experiment experiments/development/give_way_other_scenes.yaml --out out/dev_give_way_other_scenes --jobs 2
name: give_way_other_scenes
scenarios: [crossing_90, overtaking, group_of_three, doorway, crowd_5, crowd_10]
planners: [mpteb]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: default, params: {}}
  - {name: give_way, params: {mpteb: {give_way: {enabled: true}}}}
