# The development suite: every scenario of experiments/scenarios/ (the
# scripted ones with both people models, the recorded-crowd replays once:
# their people are the recording's), six planners, development seeds
# 101-120 (Table 1 keeps seeds 1-10), ground-truth tracks, Social GAN.
# Defaults of the planners are chosen on this suite.
# Count: mpteb experiment experiments/development/suite.yaml --count
# Run:   mpteb experiment experiments/development/suite.yaml --out out/suite --jobs 2 --no-episode-files
name: suite
scenarios: [corridor, crossing_90, crowd_5, crowd_10, crowd_20, doorway, group_of_three,
            multi_persons, overtaking, reverse_direction, turn_right,
            replay/eth_140, replay/eth_300, replay/eth_350, replay/eth_420, replay/hotel_380, replay/hotel_420, replay/hotel_500, replay/hotel_630, replay/univ_0, replay/univ_130, replay/univ_students003_10, replay/univ_students003_80, replay/zara1_0, replay/zara1_120, replay/zara1_210, replay/zara1_250, replay/zara2_20, replay/zara2_200, replay/zara2_280, replay/zara2_370]
planners: [dwa, teb, hteb, mpteb, orca, sf]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [gt]
params: ../table1_params.yaml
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
