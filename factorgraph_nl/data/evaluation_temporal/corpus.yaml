# The temporal corpus index: commands with conditions ("wait until", "when you see", "come
# back") in conditions/, and route directions in routes/ (see README.md). Same format as
# ../evaluation/corpus.yaml; a gold SDC may carry a "condition" as `fgnl parse --json` prints
# it. "condition" among an entry's verbs marks a clause held back by its condition: the
# "at once" null robot, which ignores conditions, must fail it.
schema: factorgraph_nl/evaluation-corpus@1
scenarios:
# --- conditions (willow-2010, willow) -------------------------------------------------------
- id: cond_w10_wait_atrium_tom_conference
  file: conditions/cond_w10_wait_atrium_tom_conference.yaml
  category: compound
  verbs: [wait, bring, condition]
  map: willow-2010
  expected:
  - verb: wait
    relation: in
    landmark: the atrium
    condition:
      kind: until
      sdc: {figure: tom, verb: arrive, relation: null, landmark: null}
  - {verb: bring, relation: null, landmark: tom}
  - {verb: null, relation: to, landmark: the conference room}
- id: cond_w10_down_hall_kitchen
  file: conditions/cond_w10_down_hall_kitchen.yaml
  category: go
  verbs: [go]
  map: willow-2010
  expected:
  - verb: go
    relation: down
    landmark: the hall
    condition:
      kind: until
      sdc: {figure: you, verb: reach, relation: null, landmark: the kitchen}
- id: cond_w10_down_hall_kitchen_left
  file: conditions/cond_w10_down_hall_kitchen_left.yaml
  category: compound
  verbs: [go, go]
  map: willow-2010
  expected:
  - verb: go
    relation: down
    landmark: the hall
    condition:
      kind: until
      sdc: {figure: you, verb: reach, relation: null, landmark: the kitchen}
  - {verb: turn, relation: left, landmark: null}
- id: cond_w10_follow_visitor_stops_back
  file: conditions/cond_w10_follow_visitor_stops_back.yaml
  category: compound
  verbs: [follow, return]
  map: willow-2010
  expected:
  - verb: follow
    relation: null
    landmark: the visitor
    condition:
      kind: until
      sdc: {figure: she, verb: stop, relation: null, landmark: null}
      refers_to: the visitor
  - {verb: return, relation: null, landmark: null}
- id: cond_w10_see_nurse_follow
  file: conditions/cond_w10_see_nurse_follow.yaml
  category: follow
  verbs: [follow, condition]
  map: willow-2010
  expected:
  - verb: follow
    relation: null
    landmark: the nurse
    condition:
      kind: when
      sdc: {figure: you, verb: see, relation: null, landmark: the nurse}
- id: cond_w10_once_anna_kitchen_lounge
  file: conditions/cond_w10_once_anna_kitchen_lounge.yaml
  category: go
  verbs: [go, condition]
  map: willow-2010
  expected:
  - verb: go
    relation: to
    landmark: the lounge
    condition:
      kind: once
      sdc: {figure: anna, verb: arrive, relation: to, landmark: the kitchen}
- id: cond_w10_after_cleaner_copy_room
  file: conditions/cond_w10_after_cleaner_copy_room.yaml
  category: go
  verbs: [go, condition]
  map: willow-2010
  expected:
  - verb: go
    relation: to
    landmark: the copy room
    condition:
      kind: after
      sdc: {figure: the cleaner, verb: leave, relation: null, landmark: the copy room}
- id: cond_w10_stay_lounge_manager_follow
  file: conditions/cond_w10_stay_lounge_manager_follow.yaml
  category: compound
  verbs: [wait, follow, condition]
  map: willow-2010
  expected:
  - verb: stay
    relation: in
    landmark: the lounge
    condition:
      kind: until
      sdc: {figure: the manager, verb: start, relation: null, landmark: null}
  - {verb: follow, relation: null, landmark: the manager}
- id: cond_w10_when_student_lobby_bring
  file: conditions/cond_w10_when_student_lobby_bring.yaml
  category: bring
  verbs: [bring, condition]
  map: willow-2010
  expected:
  - verb: bring
    relation: null
    landmark: the student
    condition:
      kind: when
      sdc: {figure: the student, verb: arrive, relation: at, landmark: the lobby}
  - {verb: null, relation: to, landmark: the conference room}
- id: ret_w10_copy_room_back
  file: conditions/ret_w10_copy_room_back.yaml
  category: compound
  verbs: [go, return]
  map: willow-2010
  expected:
  - {verb: go, relation: to, landmark: the copy room}
  - {verb: return, relation: null, landmark: null}
- id: cond_w10_meet_paul_before_leaves
  file: conditions/cond_w10_meet_paul_before_leaves.yaml
  category: meet
  verbs: [meet]
  map: willow-2010
  expected:
  - verb: meet
    relation: null
    landmark: paul
    condition:
      kind: before
      sdc: {figure: he, verb: leave, relation: null, landmark: null}
      refers_to: paul
  - {verb: null, relation: in, landmark: the kitchen}
- id: cond_willow_wait_elevators_tom_lounge
  file: conditions/cond_willow_wait_elevators_tom_lounge.yaml
  category: compound
  verbs: [wait, bring, condition]
  map: willow
  expected:
  - verb: wait
    relation: at
    landmark: the elevators
    condition:
      kind: until
      sdc: {figure: tom, verb: arrive, relation: null, landmark: null}
  - {verb: bring, relation: null, landmark: tom}
  - {verb: null, relation: to, landmark: the lounge}
- id: cond_willow_see_nurse_follow
  file: conditions/cond_willow_see_nurse_follow.yaml
  category: follow
  verbs: [follow, condition]
  map: willow
  expected:
  - verb: follow
    relation: null
    landmark: the nurse
    condition:
      kind: when
      sdc: {figure: you, verb: see, relation: null, landmark: the nurse}
- id: cond_willow_follow_maria_stops_back
  file: conditions/cond_willow_follow_maria_stops_back.yaml
  category: compound
  verbs: [follow, return]
  map: willow
  expected:
  - verb: follow
    relation: null
    landmark: maria
    condition:
      kind: until
      sdc: {figure: she, verb: stop, relation: null, landmark: null}
      refers_to: maria
  - {verb: return, relation: null, landmark: null}
- id: cond_willow_soon_bob_kitchen
  file: conditions/cond_willow_soon_bob_kitchen.yaml
  category: bring
  verbs: [bring, condition]
  map: willow
  expected:
  - verb: bring
    relation: null
    landmark: bob
    condition:
      kind: as soon as
      sdc: {figure: bob, verb: arrive, relation: null, landmark: null}
  - {verb: null, relation: to, landmark: the kitchen}
- id: cond_willow_lounge_see_alice_follow
  file: conditions/cond_willow_lounge_see_alice_follow.yaml
  category: compound
  verbs: [wait, follow, condition]
  map: willow
  expected:
  - verb: wait
    relation: in
    landmark: the lounge
    condition:
      kind: until
      sdc: {figure: you, verb: see, relation: null, landmark: alice}
  - {verb: follow, relation: null, landmark: alice}
- id: cond_willow_after_man_kitchen
  file: conditions/cond_willow_after_man_kitchen.yaml
  category: go
  verbs: [go, condition]
  map: willow
  expected:
  - verb: go
    relation: to
    landmark: the kitchen
    condition:
      kind: after
      sdc: {figure: the man, verb: leave, relation: null, landmark: the kitchen}
- id: cond_willow_when_sam_copy_room_lobby
  file: conditions/cond_willow_when_sam_copy_room_lobby.yaml
  category: go
  verbs: [go, condition]
  map: willow
  expected:
  - verb: go
    relation: to
    landmark: the lobby
    condition:
      kind: when
      sdc: {figure: sam, verb: arrive, relation: null, landmark: the copy room}
- id: cond_willow_kitchen_wait_ben
  file: conditions/cond_willow_kitchen_wait_ben.yaml
  category: compound
  verbs: [go, wait]
  map: willow
  expected:
  - {verb: go, relation: to, landmark: the kitchen}
  - verb: wait
    relation: null
    landmark: null
    condition:
      kind: until
      sdc: {figure: ben, verb: arrive, relation: null, landmark: null}
- id: cond_willow_once_guard_lobby_follow
  file: conditions/cond_willow_once_guard_lobby_follow.yaml
  category: follow
  verbs: [follow, condition]
  map: willow
  expected:
  - verb: follow
    relation: null
    landmark: the guard
    condition:
      kind: once
      sdc: {figure: the guard, verb: leave, relation: null, landmark: the lobby}
- id: ret_willow_copy_room_return
  file: conditions/ret_willow_copy_room_return.yaml
  category: compound
  verbs: [go, return]
  map: willow
  expected:
  - {verb: go, relation: to, landmark: the copy room}
  - {verb: return, relation: null, landmark: null}
# --- end of conditions ----------------------------------------------------------------------
# --- routes (willow, willow-2010) ---------------------------------------------------------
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
