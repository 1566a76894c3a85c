# Evaluation scenario follow_tuw_trail_tutor_cafeteria (follow, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Could you trail the tutor to the cafeteria?
robot: {xy: [-32.0, 4.5]}
people:
- name: tutor
  xy: [-38.0, 4.5]
  behavior: {kind: walk_to, goal: cafeteria, speed: 0.7, delay: 2}
limits: {max_time: 120}
seed: 3103
