# Development runs for the weight of MP-TEB's predicted-human clearance
# (mpteb.predicted_human.weight, default 50 as teb's dynamic obstacles, and
# predicted_human.weight_inflation, default 0.5).  The terms of one pose
# and person add up to the expected cost over Social GAN's three samples,
# each at a third of the weight, while hteb weighs its one constant-velocity
# obstacle per person at the full 50: the hypothesis under test is that
# this is why MP-TEB passes nearer than hteb in multi_persons
# (paper/README.md, "Why" point 5).  w150_i1.5 is every sample at the full
# weight; 70 and 85 were added after the first run.  Table 1's setting on
# development seeds 101-110, which no table or ablation uses.
# Run: mpteb experiment experiments/development/human_weight.yaml --out out/dev_human_weight --jobs 2
name: human_weight
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb, hteb]
seeds: {first: 101, count: 10}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: w50_i0.5, params: {mpteb: {predicted_human: {weight: 50, weight_inflation: 0.5}}}}
  - {name: w70_i0.5, params: {mpteb: {predicted_human: {weight: 70, weight_inflation: 0.5}}}}
  - {name: w85_i0.5, params: {mpteb: {predicted_human: {weight: 85, weight_inflation: 0.5}}}}
  - {name: w100_i0.5, params: {mpteb: {predicted_human: {weight: 100, weight_inflation: 0.5}}}}
  - {name: w150_i0.5, params: {mpteb: {predicted_human: {weight: 150, weight_inflation: 0.5}}}}
  - {name: w150_i1.5, params: {mpteb: {predicted_human: {weight: 150, weight_inflation: 1.5}}}}
