# Evaluation scenario route_second_door_left_west (route, willow); see ../README.md.
# Near the north end of the west hallway, the way on runs south: on the left (east) side
# the first opening is office 32-333's, the second 32-335's.
schema: factorgraph_nl/scenario@1
map: willow
command: Take the second door on your left.
robot: {xy: [7.3, 42.5]}
people: []
limits: {max_time: 60}
seed: 2102
