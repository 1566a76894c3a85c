# Evaluation scenario go_office_32_333 (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Make your way to office 32-333.
robot: {at: 32-330}
people: []
limits: {max_time: 60}
seed: 1003
