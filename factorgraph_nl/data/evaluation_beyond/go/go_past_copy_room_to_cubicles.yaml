# Beyond-the-paper scenario go_past_copy_room_to_cubicles (go, willow); see ../README.md.
schema: factorgraph_nl/scenario@1
map: willow
command: "Go past the copy room to the cubicles."
robot: {at: lobby}
limits: {max_time: 90}
seed: 2013
