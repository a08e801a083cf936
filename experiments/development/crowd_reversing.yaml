# Does MP-TEB reverse in crowds because reversing is cheap?  The priority
# side (eq. 7) is left out on band poses that reverse (while_reversing
# false, the default), so in a crowd a band that backs away pays no
# priority side for the oncoming people and one that drives on does.  In
# the development suite MP-TEB reversed 15-26 s per crowd episode (teb 2-9 s).
# This run turns the term on for reversing poses too, in crowds of both
# people models and three recorded crowds, development seeds 101-104,
# Social GAN, ground-truth tracks.
# Run: mpteb experiment experiments/development/crowd_reversing.yaml --out out/dev_crowd_reversing --jobs 2 --no-episode-files
name: crowd_reversing
scenarios: [crowd_5, crowd_10, crowd_20, replay/zara1_210, replay/univ_130, replay/zara2_200]
planners: [mpteb]
seeds: {first: 101, count: 4}
predictors: [sgan]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: sf, scenarios: [crowd_5, crowd_10, crowd_20]}
  - {name: sf_reversing_too, scenarios: [crowd_5, crowd_10, crowd_20], params: {mpteb: {priority_side: {while_reversing: true}}}}
  - {name: orca, scenarios: [crowd_5, crowd_10, crowd_20], scenario: {people_model: orca}}
  - {name: orca_reversing_too, scenarios: [crowd_5, crowd_10, crowd_20], scenario: {people_model: orca}, params: {mpteb: {priority_side: {while_reversing: true}}}}
  - {name: replay, scenarios: [replay/zara1_210, replay/univ_130, replay/zara2_200]}
  - {name: replay_reversing_too, scenarios: [replay/zara1_210, replay/univ_130, replay/zara2_200], params: {mpteb: {priority_side: {while_reversing: true}}}}
