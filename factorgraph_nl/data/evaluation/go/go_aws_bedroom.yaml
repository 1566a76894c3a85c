# Evaluation scenario go_aws_bedroom (go, aws-small-house); see ../README.md.
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Go into the bedroom, please.
robot: {at: living room}
people: []
limits: {max_time: 60}
seed: 1007
