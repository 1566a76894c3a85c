# Evaluation scenario go_towards_robot_lab (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Move towards the robot lab.
robot: {at: central hallway}
people: []
limits: {max_time: 60}
seed: 1005
