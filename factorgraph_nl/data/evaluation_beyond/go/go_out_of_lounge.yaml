# Beyond-the-paper scenario go_out_of_lounge (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Go out of the lounge."
robot: {at: lounge}
limits: {max_time: 90}
seed: 2012
