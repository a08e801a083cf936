# Development grid for MP-TEB's priority-side term (eq. 7): weights 2, 5, 10
# by ranges 4 and 6 m, in Table 1's setting (Social GAN 20VP-20 zara1, 3
# samples, simulated perception) on development seeds 101-110, which no
# table or ablation uses.  On 2026-12-17 the priority side's
# default (w10_r6) was chosen from this grid; paper/README.md tells how.
# Run: mpteb experiment experiments/development/priority_grid.yaml --out out/dev_priority
name: priority_grid
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90, overtaking]
planners: [mpteb]
seeds: {first: 101, count: 10}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: w2_r4, params: {mpteb: {priority_side: {weight: 2.0, range: 4.0}}}}
  - {name: w5_r4, params: {mpteb: {priority_side: {weight: 5.0, range: 4.0}}}}
  - {name: w10_r4, params: {mpteb: {priority_side: {weight: 10.0, range: 4.0}}}}
  - {name: w2_r6, params: {mpteb: {priority_side: {weight: 2.0, range: 6.0}}}}
  - {name: w5_r6, params: {mpteb: {priority_side: {weight: 5.0, range: 6.0}}}}
  - {name: w10_r6, params: {mpteb: {priority_side: {weight: 10.0, range: 6.0}}}}
