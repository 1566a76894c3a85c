# Evaluation scenario go_aws_dining_room (go, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Get yourself to the dining room.
robot: {at: study}
people: []
limits: {max_time: 60}
seed: 1008
