# Evaluation scenario go_seminar_room (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Could you go into the seminar room?
robot: {at: lounge}
people: []
limits: {max_time: 60}
seed: 1002
