schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Go to the kitchen, then go to the bathroom.
robot: {at: living room}
limits: {max_time: 25}
seed: 3
