# 2026-12-22: mpteb.priority_side.margin_within_walls.  Traced in
# turn_right's slowest development seeds: the priority side asks for 0.8 m
# between the oncoming person and the robot across its heading, a 2.4 m
# arm with teb's 0.5 m from the walls leaves 0.5-0.8 m, and the band waits
# until the person is out of the arm.  With the key the margin is limited
# to the room the walls leave beside the person.  MP-TEB with the key off
# and on, alone and with giving way, on the 40 development seeds in Table
# 1's setting.
# Run: mpteb experiment experiments/development/priority_walls.yaml --out out/dev_priority_walls --jobs 2
name: priority_walls
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: "off", params: {}}
  - {name: "on", params: {mpteb: {priority_side: {margin_within_walls: true}}}}
  - {name: give_way_off, params: {mpteb: {give_way: {enabled: true}}}}
  - {name: give_way_on, params: {mpteb: {give_way: {enabled: true}, priority_side: {margin_within_walls: true}}}}
