# Development runs for delta_mp (eq. 8: the scale of every social term) in
# Table 1's setting (Social GAN, simulated perception), beside the
# ablation's sweep with constant-velocity predictions and ground truth
# (experiments/ablations/delta_mp.yaml), on development seeds 101-110,
# which no table or ablation uses.  The question: is the trade the
# predicted-human weight showed (human_weight.yaml: more distance in
# multi_persons, fewer corridor successes) the same for all social terms
# together?
# Run: mpteb experiment experiments/development/delta_mp_sgan.yaml --out out/dev_delta_mp_sgan --jobs 2
name: delta_mp_sgan
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: {first: 101, count: 10}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: delta_0.5, params: {mpteb: {delta_mp: 0.5}}}
  - {name: delta_0.75, params: {mpteb: {delta_mp: 0.75}}}
  - {name: delta_1, params: {mpteb: {delta_mp: 1.0}}}
  - {name: delta_1.5, params: {mpteb: {delta_mp: 1.5}}}
