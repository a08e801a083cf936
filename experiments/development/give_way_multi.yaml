# 2026-12-18: with giving way taking care of the corridor, can the
# clearance from Social GAN's samples be made stronger (what closed the
# multi_persons gap on 2026-12-17 but cost the corridor its
# successes)?  40 development seeds (101-140) in Table 1's setting,
# multi_persons and corridor, every variant with mpteb.give_way:
#   w100             predicted_human.weight 100 (50 in Table 1)
#   cv0.5            half the clearance weight on a constant-velocity
#                    sample beside Social GAN's (predicted_human.constant_velocity_sample)
#   w100_cv0.5       both: the constant-velocity sample then weighs 50, as
#                    hteb's one constant-velocity obstacle per person
#   w150_cv0.33      every sample and the constant-velocity one at 50
#   no_human_like    without eq. 5's term
#   priority_range8  the priority side from 8 m instead of 6
# MP-TEB with giving way alone (and without) on these seeds: give_way.yaml
# (a3) and seeds40.yaml; hteb: seeds40.yaml.
# Run: mpteb experiment experiments/development/give_way_multi.yaml --out out/dev_give_way_multi --jobs 2
name: give_way_multi
scenarios: [multi_persons, corridor]
planners: [mpteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: w100, params: {mpteb: {give_way: {enabled: true}, predicted_human: {weight: 100}}}}
  - {name: cv0.5, params: {mpteb: {give_way: {enabled: true}, predicted_human: {constant_velocity_sample: {enabled: true, share: 0.5}}}}}
  - {name: w100_cv0.5, params: {mpteb: {give_way: {enabled: true}, predicted_human: {weight: 100, constant_velocity_sample: {enabled: true, share: 0.5}}}}}
  - {name: w150_cv0.33, params: {mpteb: {give_way: {enabled: true}, predicted_human: {weight: 150, constant_velocity_sample: {enabled: true, share: 0.3333}}}}}
  - {name: no_human_like, params: {mpteb: {give_way: {enabled: true}}, edges: {human_like: {enabled: false}}}}
  - {name: priority_range8, params: {mpteb: {give_way: {enabled: true}, priority_side: {range: 8}}}}
