# MP-TEB's clearance from predictions weighted less the farther ahead they
# are (predicted_human.time_decay, exp(-t / tau)), in the crowd_mechanisms
# episodes (crowds and recorded crowds, development seeds 101-104).
# Run: mpteb experiment experiments/development/time_decay.yaml --out out/dev_time_decay --jobs 2 --no-episode-files
name: time_decay
scenarios: [crowd_10, crowd_20, replay/zara1_210, replay/univ_130, replay/zara2_200]
planners: [mpteb]
seeds: {first: 101, count: 4}
predictors: [sgan]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: decay_1s, params: {mpteb: {predicted_human: {time_decay: 1}}}}
  - {name: decay_2s, params: {mpteb: {predicted_human: {time_decay: 2}}}}
  - {name: decay_4s, params: {mpteb: {predicted_human: {time_decay: 4}}}}
