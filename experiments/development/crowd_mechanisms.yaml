# Which of MP-TEB's mechanisms costs it the crowds?  MP-TEB with every
# default reached the goal in 6 of 20 of these episodes where teb reached
# 13 (crowds with social-force people and recorded crowds, Social GAN,
# ground-truth tracks, development seeds 101-104).  Each variant changes
# one thing: a term off, all terms off, the teb base, the people's range,
# horizon and samples, the constant-velocity sample, the time weight, the
# forward-drive weight, no reversing.  paper/notes/crowds.md reads it.
# Run: mpteb experiment experiments/development/crowd_mechanisms.yaml --out out/dev_crowd_mechanisms --jobs 2 --no-episode-files
name: crowd_mechanisms
scenarios: [crowd_10, crowd_20, replay/zara1_210, replay/univ_130, replay/zara2_200]
planners: [teb, hteb, mpteb]
seeds: {first: 101, count: 4}
predictors: [sgan]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: default, planners: [teb, hteb, mpteb]}
  - {name: no_priority_side, planners: [mpteb], params: {mpteb: {priority_side: {enabled: false}}}}
  - {name: no_predicted_human, planners: [mpteb], params: {mpteb: {predicted_human: {enabled: false}}}}
  - {name: no_human_like, planners: [mpteb], params: {mpteb: {human_like: {enabled: false}}}}
  - {name: no_terms, planners: [mpteb], params: {mpteb: {human_like: {enabled: false}, predicted_human: {enabled: false}, priority_side: {enabled: false}}}}
  - {name: no_terms_teb_base, planners: [mpteb], params: {mpteb: {base_planner: teb, human_like: {enabled: false}, predicted_human: {enabled: false}, priority_side: {enabled: false}}}}
  - {name: teb_base, planners: [mpteb], params: {mpteb: {base_planner: teb}}}
  - {name: no_give_way, planners: [mpteb], params: {mpteb: {give_way: {enabled: false}}}}
  - {name: selection_not_clear, planners: [mpteb], params: {mpteb: {selection: {clear_of_predictions: false}}}}
  - {name: optimaltime_1, planners: [mpteb], params: {mpteb: {weight_optimaltime: 1}}}
  - {name: horizon_3s, planners: [mpteb], params: {mpteb: {people: {horizon: 3}}}}
  - {name: range_3m, planners: [mpteb], params: {mpteb: {people: {range: 3}}}}
  - {name: one_sample, planners: [mpteb], params: {mpteb: {people: {samples_per_person: 1}}}}
  - {name: no_cv_sample, planners: [mpteb], params: {mpteb: {predicted_human: {constant_velocity_sample: {enabled: false}}}}}
  - {name: forward_10, planners: [mpteb], params: {weight_kinematics_forward_drive: 10}}
  - {name: forward_1000, planners: [mpteb], params: {weight_kinematics_forward_drive: 1000}}
  - {name: no_reversing, planners: [mpteb], params: {max_vel_x_backwards: 0.01}}
