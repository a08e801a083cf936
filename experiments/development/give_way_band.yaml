# 2026-12-18: giving way with a band that ignores the people while
# it gives way (mpteb.give_way.band_ignores_people; the collision check of
# its first poses against the predictions stays), on the table's seeds
# 1-10 and the development seeds 101-140 in Table 1's setting.  Traced on
# the table's seed 2, the one corridor failure with giving way: the
# clearance from the approaching predictions backs the band away from its
# spot.  Because that was a test seed, both seed sets are reported.  The
# same without the option: give_way_table_seeds.yaml and give_way.yaml
# (a3).
# Run: mpteb experiment experiments/development/give_way_band.yaml --out out/dev_give_way_band --jobs 2
name: give_way_band
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 101, 102, 103, 104, 105, 106, 107,
        108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121,
        122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135,
        136, 137, 138, 139, 140]
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: band_ignores_people, params: {mpteb: {give_way: {enabled: true, band_ignores_people: true}}}}
