# Development runs for MP-TEB's constant-velocity sample (mpteb.
# predicted_human.constant_velocity_sample: the share of the predicted-human terms' weight
# given to the person's constant-velocity future beside Social GAN's
# samples), a hedge against the predictor's bias in multi_persons
# (paper/README.md, "Why" point 5), in Table 1's setting on development
# seeds 101-110, which no table or ablation uses.
# Run: mpteb experiment experiments/development/cv_sample.yaml --out out/dev_cv_sample
name: cv_sample
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: {first: 101, count: 10}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: cv0, params: {mpteb: {predicted_human: {constant_velocity_sample: {enabled: false}}}}}
  - {name: cv0.25, params: {mpteb: {predicted_human: {constant_velocity_sample: {enabled: true, share: 0.25}}}}}
  - {name: cv0.5, params: {mpteb: {predicted_human: {constant_velocity_sample: {enabled: true, share: 0.5}}}}}
