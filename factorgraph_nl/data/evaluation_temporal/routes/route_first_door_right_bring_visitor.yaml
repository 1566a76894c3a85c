# Evaluation scenario route_first_door_right_bring_visitor (route + bring, willow); see ../README.md.
# The visitor waits in the copy room, the first door on the right up the east hallway; the
# robot goes in and brings them to the lobby.
schema: factorgraph_nl/scenario@1
map: willow
command: Take the first door on your right, then bring the visitor to the lobby.
robot: {xy: [44.5, 7.5]}
people:
- name: visitor
  at: [47.2, 10.8]
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 150}
seed: 2108
