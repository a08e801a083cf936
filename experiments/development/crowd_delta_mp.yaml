# crowd_mechanisms (paper/notes/crowds.md) with all of MP-TEB's social terms
# weakened together by eq. 8's delta_mp: is it how strong the terms are
# together that costs MP-TEB the crowds?
# Run: mpteb experiment experiments/development/crowd_delta_mp.yaml --out out/dev_crowd_delta_mp --jobs 2 --no-episode-files
name: crowd_delta_mp
scenarios: [crowd_10, crowd_20, replay/zara1_210, replay/univ_130, replay/zara2_200]
planners: [mpteb]
seeds: {first: 101, count: 4}
predictors: [sgan]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: delta_0.3, params: {mpteb: {delta_mp: 0.3}}}
  - {name: delta_0.1, params: {mpteb: {delta_mp: 0.1}}}
