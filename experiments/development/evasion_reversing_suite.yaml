# Should MP-TEB also evade while it reverses (mpteb.evasion.while_reversing)?
# The reverse limit (0.2 m/s) is slower than people walk, and a robot that
# backs away from a recorded person is walked into all the same.  The
# development suite for MP-TEB with the option; the suite's rows are the
# comparison.  paper/notes/evasion.md reads it.
# Run: mpteb experiment experiments/development/evasion_reversing_suite.yaml --out out/dev_evasion_reversing_suite --jobs 2 --no-episode-files
name: evasion_reversing_suite
scenarios: [corridor, crossing_90, crowd_5, crowd_10, crowd_20, doorway, group_of_three,
            multi_persons, overtaking, reverse_direction, turn_right,
            replay/eth_140, replay/eth_300, replay/eth_350, replay/eth_420, replay/hotel_380, replay/hotel_420, replay/hotel_500, replay/hotel_630, replay/univ_0, replay/univ_130, replay/univ_students003_10, replay/univ_students003_80, replay/zara1_0, replay/zara1_120, replay/zara1_210, replay/zara1_250, replay/zara2_20, replay/zara2_200, replay/zara2_280, replay/zara2_370]
planners: [mpteb]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [gt]
params: {include: [../table1_params.yaml], mpteb: {evasion: {while_reversing: true}}}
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
