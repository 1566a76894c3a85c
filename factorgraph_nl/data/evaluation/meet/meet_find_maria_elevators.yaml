# Evaluation scenario meet_find_maria_elevators (meet, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Find Maria by the elevators.
robot: {at: cubicles}
people:
- name: maria
  at: elevators
  behavior: {kind: stay}
limits: {max_time: 90}
seed: 1200
