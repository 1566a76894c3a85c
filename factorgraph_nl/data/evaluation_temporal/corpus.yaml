# The temporal corpus index: conditions (conditions/) and routes (routes/); see README.md.
# Condition scenarios are listed first, route scenarios last.
schema: factorgraph_nl/evaluation-corpus@1
scenarios:
- id: route_second_door_right
  file: routes/route_second_door_right.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: take, relation: on your right, landmark: the second door}
- id: route_second_door_left_west
  file: routes/route_second_door_left_west.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: take, relation: on your left, landmark: the second door}
- id: route_first_door_right_west
  file: routes/route_first_door_right_west.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: take, relation: on your right, landmark: the first door}
- id: route_down_hall_west
  file: routes/route_down_hall_west.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: down, landmark: the hall}
- id: route_first_door_right_then_kitchen
  file: routes/route_first_door_right_then_kitchen.yaml
  category: compound
  verbs: [go, go]
  map: willow
  expected:
  - {verb: take, relation: on your right, landmark: the first door}
  - {verb: go, relation: to, landmark: the kitchen}
- id: route_down_hall_first_door_left
  file: routes/route_down_hall_first_door_left.yaml
  category: compound
  verbs: [go, go]
  map: willow
  expected:
  - {verb: go, relation: down, landmark: the hall}
  - {verb: take, relation: on your left, landmark: the first door}
- id: route_avoid_man_second_door_right
  file: routes/route_avoid_man_second_door_right.yaml
  category: compound
  verbs: [avoid, go]
  map: willow
  expected:
  - {verb: avoid, relation: null, landmark: the man}
  - {verb: take, relation: on your right, landmark: the second door}
- id: route_first_door_right_bring_visitor
  file: routes/route_first_door_right_bring_visitor.yaml
  category: compound
  verbs: [go, bring]
  map: willow
  expected:
  - {verb: take, relation: on your right, landmark: the first door}
  - {verb: bring, relation: null, landmark: the visitor}
  - {verb: null, relation: to, landmark: the lobby}
- id: route_first_door_right_meet_nurse
  file: routes/route_first_door_right_meet_nurse.yaml
  category: compound
  verbs: [go, meet]
  map: willow
  expected:
  - {verb: take, relation: on your right, landmark: the first door}
  - {verb: meet, relation: null, landmark: the nurse}
- id: route_w2010_turn_left
  file: routes/route_w2010_turn_left.yaml
  category: go
  verbs: [go]
  map: willow-2010
  expected:
  - {verb: turn, relation: left, landmark: null}
- id: route_w2010_make_a_right
  file: routes/route_w2010_make_a_right.yaml
  category: go
  verbs: [go]
  map: willow-2010
  expected:
  - {verb: take, relation: null, landmark: a right}
- id: route_w2010_first_door_right
  file: routes/route_w2010_first_door_right.yaml
  category: go
  verbs: [go]
  map: willow-2010
  expected:
  - {verb: take, relation: on your right, landmark: the first door}
- id: route_w2010_end_of_hall
  file: routes/route_w2010_end_of_hall.yaml
  category: go
  verbs: [go]
  map: willow-2010
  expected:
  - {verb: go, relation: to, landmark: the end of the hall}
- id: route_w2010_down_hall
  file: routes/route_w2010_down_hall.yaml
  category: go
  verbs: [go]
  map: willow-2010
  expected:
  - {verb: go, relation: down, landmark: the corridor}
- id: route_w2010_follow_then_turn_left
  file: routes/route_w2010_follow_then_turn_left.yaml
  category: compound
  verbs: [follow, go]
  map: willow-2010
  expected:
  - {verb: follow, relation: null, landmark: the man}
  - {verb: turn, relation: left, landmark: null}
- id: route_w2010_turn_left_then_room
  file: routes/route_w2010_turn_left_then_room.yaml
  category: compound
  verbs: [go, go, go]
  map: willow-2010
  expected:
  - {verb: go, relation: down, landmark: the hall}
  - {verb: turn, relation: left, landmark: null}
  - {verb: go, relation: into, landmark: the north room}
