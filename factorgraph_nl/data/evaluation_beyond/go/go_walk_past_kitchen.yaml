# Beyond-the-paper scenario go_walk_past_kitchen (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Walk past the kitchen."
robot: {at: lobby}
limits: {max_time: 90}
seed: 2016
