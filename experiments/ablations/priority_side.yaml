# How strongly MP-TEB keeps right: the priority-side term's weight and
# range (eq. 7; the paper gives neither).  `w2_r4` is the default (weight 2,
# 4 m), `w10_r6` the best of a development grid on seeds 101-110 (weights
# 2, 5, 10 x ranges 4, 6 m, Table 1's setting), here on the table's seeds
# in Table 1's setting (Social GAN 20VP-20 zara1, 3 samples, simulated
# perception) on the paper's four scenarios and four of ours.
# Run: mpteb experiment experiments/ablations/priority_side.yaml --out out/ablation_priority
name: priority_side
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90, overtaking, group_of_three, crowd_10]
planners: [mpteb]
seeds: {first: 1, count: 10}
predictors: [sgan]
perceptions: [sim]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: w2_r4, params: {mpteb: {priority_side: {weight: 2.0, range: 4.0}}}}
  - {name: w10_r6, params: {mpteb: {priority_side: {weight: 10.0, range: 6.0}}}}
