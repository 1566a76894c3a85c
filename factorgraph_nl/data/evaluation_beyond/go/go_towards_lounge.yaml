# Beyond-the-paper scenario go_towards_lounge (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Go towards the lounge."
robot: {at: copy room}
limits: {max_time: 90}
seed: 2015
