# Evaluation scenario bring_take_guest_32_331 (bring, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Take the guest to room 32-331.
robot: {at: 32-333}
people:
- name: guest
  at: west hallway
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 1400
