# 2026-12-18: MP-TEB with giving way (mpteb.give_way, the spot 3 m
# ahead, the best of experiments/development/give_way.yaml on development
# seeds 101-140) on the table's own seeds 1-10, in Table 1's setting, run
# once after the choice was made.  The other planners' rows on these seeds
# are Table 1's (paper/results/table1/runs.csv); MP-TEB without giving way
# is Table 1's mpteb row.  paper/README.md, "Giving way".
# Run: mpteb experiment experiments/development/give_way_table_seeds.yaml --out out/give_way_table_seeds --jobs 2
name: give_way_table_seeds
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: {first: 1, count: 10}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: give_way, params: {mpteb: {give_way: {enabled: true}}}}
