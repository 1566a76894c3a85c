# Evaluation scenario route_second_door_right (route, willow); see ../README.md.
# From the south end of the east hallway, facing north along it: the first opening on the
# right is the copy room's, the second office 32-345's.
schema: factorgraph_nl/scenario@1
map: willow
command: Take the second door on your right.
robot: {xy: [44.5, 7.5]}
people: []
limits: {max_time: 60}
seed: 2101
