# Evaluation scenario route_w2010_down_hall (route, willow-2010); see ../README.md.
# At the west end of the north corridor, which runs east-south-east from here.
schema: factorgraph_nl/scenario@1
map: willow-2010
places: willow-2010.places.yaml
command: Go down the corridor.
robot: {xy: [19.0, 55.0]}
people: []
limits: {max_time: 60}
seed: 2114
