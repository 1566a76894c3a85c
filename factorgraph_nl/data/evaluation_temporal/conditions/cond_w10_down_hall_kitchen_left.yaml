# Temporal corpus scenario cond_w10_down_hall_kitchen_left (until, then a turn; willow-2010): from the foot of the corridor that runs north-east into the kitchen, up it, and left at the first junction inside the kitchen; see ../README.md.
schema: factorgraph_nl/scenario@1
map: ../../maps/willow-2010/willow-2010.yaml
places: willow-2010.places.yaml
command: Go down the hall until you reach the kitchen, then turn left.
robot: {xy: [31.8, 26.5]}
people: []
limits: {max_time: 120}
seed: 7110
