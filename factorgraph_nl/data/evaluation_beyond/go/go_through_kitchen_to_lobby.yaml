# Beyond-the-paper scenario go_through_kitchen_to_lobby (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Go through the kitchen to the lobby."
robot: {at: cubicles}
limits: {max_time: 90}
seed: 2014
