# Temporal corpus scenario cond_w10_follow_visitor_stops_back (until, willow-2010): the visitor walks from the lobby to the kitchen; see ../README.md.
schema: factorgraph_nl/scenario@1
map: ../../maps/willow-2010/willow-2010.yaml
places: willow-2010.places.yaml
command: Follow the visitor until she stops, then come back.
robot: {at: hallway}
people:
- name: visitor
  at: lobby
  behavior: {kind: walk_to, goal: kitchen, speed: 0.7, delay: 3}
limits: {max_time: 200}
seed: 7103
