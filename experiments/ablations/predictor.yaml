# Which prediction does MP-TEB need?  Constant velocity, the released Social
# GAN (needs a build with libtorch) and the ground-truth oracle.
# Run: mpteb experiment experiments/ablations/predictor.yaml --out out/ablation_predictor
name: predictor
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90, crowd_10]
planners: [mpteb]
seeds: {first: 1, count: 10}
predictors: [cv, sgan, oracle]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
