# Evaluation scenario follow_man_robot_lab (follow, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Follow the man to the robot lab.
robot: {at: central hallway}
people:
- name: man
  xy: [31.56, 22.58]  # 2 m ahead on his route, not on the robot
  behavior: {kind: walk_to, goal: robot lab, speed: 0.8, delay: 3}
limits: {max_time: 90}
seed: 1104
