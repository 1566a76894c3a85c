# Evaluation scenario route_w2010_end_of_hall (route, willow-2010); see ../README.md.
# In the north corridor, the way on runs east-south-east to its far end.
schema: factorgraph_nl/scenario@1
map: willow-2010
places: willow-2010.places.yaml
command: Go to the end of the hall.
robot: {xy: [34.5, 52.6]}
people: []
limits: {max_time: 90}
seed: 2113
