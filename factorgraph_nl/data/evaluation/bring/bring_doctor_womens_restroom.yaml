# Evaluation scenario bring_doctor_womens_restroom (bring, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: Bring the doctor to the women's restroom.
robot: {at: men's restroom}
people:
- name: doctor
  at: north hallway
  behavior: {kind: stay, when_reached: follow_robot}
limits: {max_time: 120}
seed: 1405
