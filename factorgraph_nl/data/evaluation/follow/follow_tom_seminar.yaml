# Evaluation scenario follow_tom_seminar (follow, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Keep following Tom to the seminar room.
robot: {at: lounge}
people:
- name: tom
  xy: [20.34, 37.83]  # 2 m ahead on his route, not on the robot
  behavior: {kind: walk_to, goal: seminar room, speed: 0.8, delay: 3}
limits: {max_time: 90}
seed: 1105
