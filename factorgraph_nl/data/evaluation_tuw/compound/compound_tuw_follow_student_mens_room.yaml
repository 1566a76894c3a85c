# Evaluation scenario compound_tuw_follow_student_mens_room (compound, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Follow the student to the elevators and then go to the men's room.
robot: {at: lobby}
people:
- name: student
  at: women's restroom
  behavior: {kind: walk_to, goal: elevators, speed: 0.7, delay: 2}
limits: {max_time: 150}
seed: 3501
