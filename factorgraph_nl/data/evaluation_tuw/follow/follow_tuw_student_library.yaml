# Evaluation scenario follow_tuw_student_library (follow, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Follow the student to the library.
robot: {xy: [-33.0, 22.0]}
people:
- name: student
  xy: [-40.0, 22.0]
  behavior: {kind: walk_to, goal: library, speed: 0.8, delay: 8}
limits: {max_time: 120}
seed: 3101
