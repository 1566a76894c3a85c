# Evaluation scenario route_first_door_right_meet_nurse (route + meet, willow); see ../README.md.
# The nurse stands in the east hallway, past the copy room (the first door on the right).
schema: factorgraph_nl/scenario@1
map: willow
command: Take the first door on your right and meet the nurse.
robot: {xy: [44.5, 7.5]}
people:
- name: nurse
  at: [44.0, 17.0]
  behavior: {kind: stay}
limits: {max_time: 90}
seed: 2109
