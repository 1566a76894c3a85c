# Evaluation scenario route_first_door_right_west (route, willow); see ../README.md.
# North end of the west hallway, the way on runs south: the first opening on the right
# (west) side is office 32-330's.
schema: factorgraph_nl/scenario@1
map: willow
command: Please take the first door on the right.
robot: {xy: [7.3, 43.6]}
people: []
limits: {max_time: 60}
seed: 2103
