# Ground-truth people against the simulated RGB-D + LiDAR pipeline
# (detection, fusion, tracking), for TEB and MP-TEB.
# Run: mpteb experiment experiments/ablations/perception.yaml --out out/ablation_perception
name: perception
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90, crowd_10]
planners: [teb, mpteb]
seeds: {first: 1, count: 10}
predictors: [cv]
perceptions: [gt, sim]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
