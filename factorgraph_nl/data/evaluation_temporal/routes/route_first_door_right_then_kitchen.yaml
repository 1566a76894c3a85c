# Evaluation scenario route_first_door_right_then_kitchen (route + go, willow); see ../README.md.
# South end of the east hallway, facing north along it: the first opening on the right is
# the copy room's; then on to the kitchen.
schema: factorgraph_nl/scenario@1
map: willow
command: Take the first door on your right, then go to the kitchen.
robot: {xy: [44.5, 7.5]}
people: []
limits: {max_time: 90}
seed: 2105
