# Evaluation scenario avoid_tuw_cleaner_hallway (avoid, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Please keep your distance from the cleaner.
robot: {xy: [-38.0, 22.0]}
people:
- name: cleaner
  xy: [-22.0, 22.0]
  behavior: {kind: walk_to, goal: [-58.0, 22.0], speed: 0.7}
limits: {max_time: 50}
seed: 3301
