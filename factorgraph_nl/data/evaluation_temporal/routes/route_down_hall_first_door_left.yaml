# Evaluation scenario route_down_hall_first_door_left (route, willow); see ../README.md.
# North end of the west hallway: down the hall (south), then the first opening on the left:
# office 32-333's, 4.2 m down the hall. (First written as "ahead of where the hall clause
# ended (office 32-335's)": the planner's reading, not a person's; see ../README.md.)
schema: factorgraph_nl/scenario@1
map: willow
command: Go down the hall and take the first door on the left.
robot: {xy: [7.3, 45.0]}
people: []
limits: {max_time: 90}
seed: 2106
