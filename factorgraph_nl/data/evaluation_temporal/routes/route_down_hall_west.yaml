# Evaluation scenario route_down_hall_west (route, willow); see ../README.md.
# North end of the west hallway: down the hall is south, along it.
schema: factorgraph_nl/scenario@1
map: willow
command: Go down the hall.
robot: {xy: [7.3, 44.0]}
people: []
limits: {max_time: 60}
seed: 2104
