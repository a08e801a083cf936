# Giving way at a bottleneck: MP-TEB in the open with a narrow place (a
# doorway) between it and an oncoming person waits to the side, 1 m short
# of the mouth, until the person has come through (planners/give_way.h).
# Before, giving way needed the passage narrow all the way from the robot
# to the person, and in `doorway` MP-TEB reached 10% with social-force
# people in the development suite (teb 55%, hteb 65%), backing away along
# the doorway's axis in front of the person.  MP-TEB on every scripted
# scenario with both people models, the suite's seeds 101-120 and
# parameters, so that each row pairs with the suite's.
# Run: mpteb experiment experiments/development/give_way_bottleneck.yaml --out out/dev_give_way_bottleneck --jobs 2 --no-episode-files
name: give_way_bottleneck
scenarios: [corridor, crossing_90, crowd_5, crowd_10, crowd_20, doorway, group_of_three,
            multi_persons, overtaking, reverse_direction, turn_right]
planners: [mpteb]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [gt]
params: ../table1_params.yaml
variants:
  - name: social_force
    scenario: {people_model: social_force}
  - name: orca
    scenario: {people_model: orca}
