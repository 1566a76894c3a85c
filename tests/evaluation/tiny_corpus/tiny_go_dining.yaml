schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Go to the dining room.
robot: {at: living room}
limits: {max_time: 20}
seed: 1
