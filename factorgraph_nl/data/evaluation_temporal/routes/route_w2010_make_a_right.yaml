# Evaluation scenario route_w2010_make_a_right (route, willow-2010); see ../README.md.
# In the north corridor, east of the north room's branch, the way on runs east-south-east;
# ahead a branch leads off to the right (south).
schema: factorgraph_nl/scenario@1
map: willow-2010
places: willow-2010.places.yaml
command: Make a right.
robot: {xy: [34.5, 52.6]}
people: []
limits: {max_time: 60}
seed: 2111
