# Beyond-the-paper scenario go_move_away_from_elevators (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Move away from the elevators."
robot: {at: north hallway}
limits: {max_time: 90}
seed: 2011
