# Evaluation scenario go_copy_room (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Head over to the copy room.
robot: {at: kitchen}
people: []
limits: {max_time: 60}
seed: 1000
