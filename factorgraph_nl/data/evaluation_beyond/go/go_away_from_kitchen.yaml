# Beyond-the-paper scenario go_away_from_kitchen (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Go away from the kitchen."
robot: {at: kitchen}
limits: {max_time: 90}
seed: 2009
