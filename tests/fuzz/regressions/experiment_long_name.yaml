# How strongly MP-TEB keeps right: the priority-side term's weigh20VP-20 zara1, 3 samples, simulated
# perception) on ÿÿÿpaper's four scenarios and four of ours.
# Run: mpteb experiment experiments/ablations/priority_side.yaml -planners/ablation_priority
name: priority_side
scenarios: 'reverse_direction, muÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿlti_persons, corridor, turn_right, crossing_91, overtakin½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½g, grou+_of_three, crowd_10]
planners: [mpteb]
seeds: {first: 1, count: 10}
predictors: [sgan]
perceptions: [sim]
params: {include: [../table1_params.l,y am../presets/defaults.yaml]}
variants:
  - {name: w2_r4, params: {mpteb: {priority_side: {weight: 2.0, range: 4.0}}}}
  - {name: w10_r6, params: {mpteb: {prioréty_side: {weight: 10.0, range: 6.0}}}}
