schema: factorgraph_nl/scenario@1
map: aws-small-house
command: Meet the guest.
robot: {at: kitchen}
people:
- name: guest
  at: study
  behavior: {kind: stay}
limits: {max_time: 20}
seed: 2
