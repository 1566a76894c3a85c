# The beyond-the-paper corpus index: relations, verbs and situations the paper's corpus
# does not test (see README.md). Same format as ../evaluation/corpus.yaml.
schema: factorgraph_nl/evaluation-corpus@1
scenarios:
- id: go_walk_past_kitchen
  file: go/go_walk_past_kitchen.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: past, landmark: the kitchen}
- id: go_leave_kitchen
  file: go/go_leave_kitchen.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: out of, landmark: the kitchen}
- id: go_away_from_kitchen
  file: go/go_away_from_kitchen.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: away from, landmark: the kitchen}
- id: go_out_of_lounge
  file: go/go_out_of_lounge.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: out of, landmark: the lounge}
- id: go_past_copy_room_to_cubicles
  file: go/go_past_copy_room_to_cubicles.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: past, landmark: the copy room}
  - {verb: null, relation: to, landmark: the cubicles}
- id: go_through_kitchen_to_lobby
  file: go/go_through_kitchen_to_lobby.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: through, landmark: the kitchen}
  - {verb: null, relation: to, landmark: the lobby}
- id: go_towards_lounge
  file: go/go_towards_lounge.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: towards, landmark: the lounge}
- id: go_move_away_from_elevators
  file: go/go_move_away_from_elevators.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: away from, landmark: the elevators}
- id: follow_sam_into_kitchen
  file: follow/follow_sam_into_kitchen.yaml
  category: follow
  verbs: [follow]
  map: aws-small-house
  expected:
  - {verb: follow, relation: null, landmark: sam}
  - {verb: null, relation: into, landmark: the kitchen}
- id: follow_kim_elevators
  file: follow/follow_kim_elevators.yaml
  category: follow
  verbs: [follow]
  map: willow
  expected:
  - {verb: follow, relation: null, landmark: kim}
  - {verb: null, relation: to, landmark: the elevators}
- id: meet_go_meet_sam_study
  file: meet/meet_go_meet_sam_study.yaml
  category: meet
  verbs: [meet]
  map: aws-small-house
  expected:
  - {verb: meet, relation: null, landmark: sam}
  - {verb: null, relation: in, landmark: the study}
- id: meet_kim_at_kitchen
  file: meet/meet_kim_at_kitchen.yaml
  category: meet
  verbs: [meet]
  map: willow
  expected:
  - {verb: meet, relation: null, landmark: kim}
  - {verb: null, relation: at, landmark: the kitchen}
- id: avoid_stay_away_from_sam
  file: avoid/avoid_stay_away_from_sam.yaml
  category: avoid
  verbs: [avoid]
  map: aws-small-house
  expected:
  - {verb: avoid, relation: null, landmark: sam}
- id: avoid_kim_while_going_lounge
  file: avoid/avoid_kim_while_going_lounge.yaml
  category: avoid
  verbs: [avoid]
  map: willow
  expected:
  - {verb: avoid, relation: null, landmark: kim}
  - {verb: null, relation: to, landmark: the lounge}
- id: bring_escort_sam_bathroom
  file: bring/bring_escort_sam_bathroom.yaml
  category: bring
  verbs: [bring]
  map: aws-small-house
  expected:
  - {verb: bring, relation: null, landmark: sam}
  - {verb: null, relation: to, landmark: the bathroom}
- id: bring_take_kim_copy_room
  file: bring/bring_take_kim_copy_room.yaml
  category: bring
  verbs: [bring]
  map: willow
  expected:
  - {verb: bring, relation: null, landmark: kim}
  - {verb: null, relation: to, landmark: the copy room}
- id: compound_dining_then_meet_sam_bedroom
  file: compound/compound_dining_then_meet_sam_bedroom.yaml
  category: compound
  verbs: [go, meet]
  map: aws-small-house
  expected:
  - {verb: go, relation: to, landmark: the dining room}
  - {verb: meet, relation: null, landmark: sam}
  - {verb: null, relation: in, landmark: the bedroom}
- id: compound_bring_kim_kitchen_then_lounge
  file: compound/compound_bring_kim_kitchen_then_lounge.yaml
  category: compound
  verbs: [bring, go]
  map: willow
  expected:
  - {verb: bring, relation: null, landmark: kim}
  - {verb: null, relation: to, landmark: the kitchen}
  - {verb: go, relation: to, landmark: the lounge}
