# MP-TEB in crowds, traced: with every default, crowd_20 with ORCA people
# timed out in 4 of 4 development seeds (0 contacts, 26 s of 60 reversing),
# where teb took 37 s; switching single mechanisms off on those seeds
# (giving way, selection clear of predictions, the predicted-human weight,
# the human-like term, the time weight, the hteb base) changed little, the
# priority side most.  This run measures that on development seeds
# 101-110, both people models, ground-truth tracks and constant velocity.
# Run: mpteb experiment experiments/development/crowd_priority.yaml --out out/dev_crowd_priority --jobs 2
name: crowd_priority
scenarios: [crowd_10, crowd_20, doorway]
planners: [teb, mpteb]
seeds: {first: 101, count: 10}
predictors: [cv]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: sf, planners: [teb, mpteb]}
  - {name: sf_no_priority, planners: [mpteb], params: {mpteb: {priority_side: {enabled: false}}}}
  - {name: orca, planners: [teb, mpteb], scenario: {people_model: orca}}
  - {name: orca_no_priority, planners: [mpteb], scenario: {people_model: orca}, params: {mpteb: {priority_side: {enabled: false}}}}
