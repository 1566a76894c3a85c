# Evaluation scenario go_tuw_printer_room (go, tuw-freihaus-eg); see ../README.md.
schema: factorgraph_nl/scenario@1
map: tuw-freihaus-eg
places: ../tuw-freihaus-eg.places.yaml
command: Make your way over to the printer room.
robot: {at: robotics lab}
people:
- name: professor
  at: café
  behavior: {kind: walk_to, goal: robotics lab, speed: 0.7, delay: 5}
limits: {max_time: 110}
seed: 3003
