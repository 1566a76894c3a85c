# Evaluation scenario follow_tuw_keep_following_professor (follow, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Keep following the professor.
robot: {xy: [13.5, 1.0]}
people:
- name: professor
  at: café
  behavior: {kind: walk_to, goal: robotics lab, speed: 0.7, delay: 2}
limits: {max_time: 120}
seed: 3102
