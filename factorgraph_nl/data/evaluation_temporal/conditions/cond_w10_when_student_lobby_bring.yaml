# Temporal corpus scenario cond_w10_when_student_lobby_bring (when, willow-2010): the student walks from the kitchen to the lobby; see ../README.md.
schema: factorgraph_nl/scenario@1
map: ../../maps/willow-2010/willow-2010.yaml
places: willow-2010.places.yaml
command: When the student arrives at the lobby, bring him to the conference room.
robot: {at: conference room}
people:
- name: student
  at: kitchen
  behavior: {kind: walk_to, goal: lobby, speed: 0.9, delay: 0, when_reached: follow_robot}
limits: {max_time: 260}
seed: 7108
