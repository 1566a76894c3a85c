# Beyond-the-paper scenario go_leave_kitchen (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Leave the kitchen."
robot: {at: kitchen}
limits: {max_time: 90}
seed: 2010
