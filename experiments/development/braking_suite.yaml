# Can MP-TEB keep from moving into people it cannot brake short of?  The
# development suite for MP-TEB with mpteb.braking (planners/braking_check.h):
# the first command scaled down until, held for a control period and then
# braked at acc_lim_x, it never takes the robot toward a person (walking on
# at most at their velocity, maybe stopping) closer than contact + 0.1 m.
# The suite's rows are the comparison, paired by scenario, variant and seed.
# Run: mpteb experiment experiments/development/braking_suite.yaml --out out/dev_braking_suite --jobs 2 --no-episode-files
name: braking_suite
scenarios: [corridor, crossing_90, crowd_5, crowd_10, crowd_20, doorway, group_of_three,
            multi_persons, overtaking, reverse_direction, turn_right,
            replay/eth_140, replay/eth_300, replay/eth_350, replay/eth_420, replay/hotel_380, replay/hotel_420, replay/hotel_500, replay/hotel_630, replay/univ_0, replay/univ_130, replay/univ_students003_10, replay/univ_students003_80, replay/zara1_0, replay/zara1_120, replay/zara1_210, replay/zara1_250, replay/zara2_20, replay/zara2_200, replay/zara2_280, replay/zara2_370]
planners: [mpteb]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [gt]
params: {include: [../table1_params.yaml], mpteb: {braking: {enabled: true, margin: 0.1}}}
variants:
  - name: social_force
    scenario: {people_model: social_force}
    scenarios: [corridor, crossing_90, crowd_5, crowd_10, crowd_20, doorway, group_of_three,
                multi_persons, overtaking, reverse_direction, turn_right]
  - name: orca
    scenario: {people_model: orca}
    scenarios: [corridor, crossing_90, crowd_5, crowd_10, crowd_20, doorway, group_of_three,
                multi_persons, overtaking, reverse_direction, turn_right]
  - name: replay
    scenarios: [replay/eth_140, replay/eth_300, replay/eth_350, replay/eth_420, replay/hotel_380, replay/hotel_420, replay/hotel_500, replay/hotel_630, replay/univ_0, replay/univ_130, replay/univ_students003_10, replay/univ_students003_80, replay/zara1_0, replay/zara1_120, replay/zara1_210, replay/zara1_250, replay/zara2_20, replay/zara2_200, replay/zara2_280, replay/zara2_370]
