# The evaluation corpus index: one entry per scenario (see README.md).
schema: factorgraph_nl/evaluation-corpus@1
scenarios:
- id: go_copy_room
  file: go/go_copy_room.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: to, landmark: the copy room}
- id: go_library
  file: go/go_library.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: to, landmark: the library}
- id: go_seminar_room
  file: go/go_seminar_room.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: into, landmark: the seminar room}
- id: go_office_32_333
  file: go/go_office_32_333.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: to, landmark: office 32-333}
- id: go_down_hall_elevators
  file: go/go_down_hall_elevators.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: down, landmark: the hall}
  - {verb: null, relation: to, landmark: the elevators}
- id: go_towards_robot_lab
  file: go/go_towards_robot_lab.yaml
  category: go
  verbs: [go]
  map: willow
  expected:
  - {verb: go, relation: towards, landmark: the robot lab}
- id: go_aws_bathroom
  file: go/go_aws_bathroom.yaml
  category: go
  verbs: [go]
  map: aws-small-house
  expected:
  - {verb: go, relation: to, landmark: the bathroom}
- id: go_aws_bedroom
  file: go/go_aws_bedroom.yaml
  category: go
  verbs: [go]
  map: aws-small-house
  expected:
  - {verb: go, relation: into, landmark: the bedroom}
- id: go_aws_dining_room
  file: go/go_aws_dining_room.yaml
  category: go
  verbs: [go]
  map: aws-small-house
  expected:
  - {verb: go, relation: to, landmark: the dining room}
- id: go_aws_family_room
  file: go/go_aws_family_room.yaml
  category: go
  verbs: [go]
  map: aws-small-house
  expected:
  - {verb: go, relation: to, landmark: the family room}
- id: follow_nurse_lounge
  file: follow/follow_nurse_lounge.yaml
  category: follow
  verbs: [follow]
  map: willow
  expected:
  - {verb: follow, relation: null, landmark: the nurse}
  - {verb: null, relation: to, landmark: the lounge}
- id: follow_maria_copy_room
  file: follow/follow_maria_copy_room.yaml
  category: follow
  verbs: [follow]
  map: willow
  expected:
  - {verb: follow, relation: null, landmark: maria}
  - {verb: null, relation: into, landmark: the copy room}
- id: follow_doctor_go_after
  file: follow/follow_doctor_go_after.yaml
  category: follow
  verbs: [follow]
  map: willow
  expected:
  - {verb: follow, relation: null, landmark: the doctor}
- id: follow_visitor
  file: follow/follow_visitor.yaml
  category: follow
  verbs: [follow]
  map: willow
  expected:
  - {verb: follow, relation: null, landmark: the visitor}
- id: follow_man_robot_lab
  file: follow/follow_man_robot_lab.yaml
  category: follow
  verbs: [follow]
  map: willow
  expected:
  - {verb: follow, relation: null, landmark: the man}
  - {verb: null, relation: to, landmark: the robot lab}
- id: follow_tom_seminar
  file: follow/follow_tom_seminar.yaml
  category: follow
  verbs: [follow]
  map: willow
  expected:
  - {verb: follow, relation: null, landmark: tom}
  - {verb: null, relation: to, landmark: the seminar room}
- id: follow_aws_nurse_bedroom
  file: follow/follow_aws_nurse_bedroom.yaml
  category: follow
  verbs: [follow]
  map: aws-small-house
  expected:
  - {verb: follow, relation: null, landmark: the nurse}
  - {verb: null, relation: into, landmark: the bedroom}
- id: follow_aws_ann_bathroom
  file: follow/follow_aws_ann_bathroom.yaml
  category: follow
  verbs: [follow]
  map: aws-small-house
  expected:
  - {verb: follow, relation: null, landmark: ann}
  - {verb: null, relation: to, landmark: the bathroom}
- id: follow_aws_guest_study
  file: follow/follow_aws_guest_study.yaml
  category: follow
  verbs: [follow]
  map: aws-small-house
  expected:
  - {verb: follow, relation: null, landmark: the guest}
  - {verb: null, relation: to, landmark: the study}
- id: follow_aws_man
  file: follow/follow_aws_man.yaml
  category: follow
  verbs: [follow]
  map: aws-small-house
  expected:
  - {verb: follow, relation: null, landmark: the man}
- id: meet_find_maria_elevators
  file: meet/meet_find_maria_elevators.yaml
  category: meet
  verbs: [meet]
  map: willow
  expected:
  - {verb: meet, relation: null, landmark: maria}
  - {verb: null, relation: by, landmark: the elevators}
- id: meet_visitor_lobby
  file: meet/meet_visitor_lobby.yaml
  category: meet
  verbs: [meet]
  map: willow
  expected:
  - {verb: meet, relation: null, landmark: the visitor}
  - {verb: null, relation: in, landmark: the lobby}
- id: meet_tom_conference
  file: meet/meet_tom_conference.yaml
  category: meet
  verbs: [meet]
  map: willow
  expected:
  - {verb: meet, relation: null, landmark: tom}
  - {verb: null, relation: at, landmark: the conference room}
- id: meet_me_lounge
  file: meet/meet_me_lounge.yaml
  category: meet
  verbs: [meet]
  map: willow
  expected:
  - {verb: meet, relation: null, landmark: me}
  - {verb: null, relation: in, landmark: the lounge}
- id: meet_doctor
  file: meet/meet_doctor.yaml
  category: meet
  verbs: [meet]
  map: willow
  expected:
  - {verb: meet, relation: null, landmark: the doctor}
- id: meet_nurse_copy_room
  file: meet/meet_nurse_copy_room.yaml
  category: meet
  verbs: [meet]
  map: willow
  expected:
  - {verb: meet, relation: null, landmark: the nurse}
  - {verb: null, relation: near, landmark: the copy room}
- id: meet_aws_ann_dining
  file: meet/meet_aws_ann_dining.yaml
  category: meet
  verbs: [meet]
  map: aws-small-house
  expected:
  - {verb: meet, relation: null, landmark: ann}
  - {verb: null, relation: in, landmark: the dining room}
- id: meet_aws_guest
  file: meet/meet_aws_guest.yaml
  category: meet
  verbs: [meet]
  map: aws-small-house
  expected:
  - {verb: meet, relation: null, landmark: the guest}
- id: meet_aws_me_kitchen
  file: meet/meet_aws_me_kitchen.yaml
  category: meet
  verbs: [meet]
  map: aws-small-house
  expected:
  - {verb: meet, relation: null, landmark: me}
  - {verb: null, relation: in, landmark: the kitchen}
- id: meet_aws_nurse_bedroom
  file: meet/meet_aws_nurse_bedroom.yaml
  category: meet
  verbs: [meet]
  map: aws-small-house
  expected:
  - {verb: meet, relation: null, landmark: the nurse}
  - {verb: null, relation: at, landmark: the bedroom}
- id: avoid_keep_clear_kitchen
  file: avoid/avoid_keep_clear_kitchen.yaml
  category: avoid
  verbs: [avoid]
  map: willow
  expected:
  - {verb: avoid, relation: null, landmark: the visitor}
  - {verb: null, relation: to, landmark: the kitchen}
- id: avoid_nurse
  file: avoid/avoid_nurse.yaml
  category: avoid
  verbs: [avoid]
  map: willow
  expected:
  - {verb: avoid, relation: null, landmark: the nurse}
- id: avoid_stay_away_tom
  file: avoid/avoid_stay_away_tom.yaml
  category: avoid
  verbs: [avoid]
  map: willow
  expected:
  - {verb: avoid, relation: null, landmark: tom}
- id: avoid_man_east
  file: avoid/avoid_man_east.yaml
  category: avoid
  verbs: [avoid]
  map: willow
  expected:
  - {verb: avoid, relation: null, landmark: the man}
- id: avoid_steer_clear_doctor
  file: avoid/avoid_steer_clear_doctor.yaml
  category: avoid
  verbs: [avoid]
  map: willow
  expected:
  - {verb: avoid, relation: null, landmark: the doctor}
- id: avoid_maria_copy_room
  file: avoid/avoid_maria_copy_room.yaml
  category: avoid
  verbs: [avoid]
  map: willow
  expected:
  - {verb: avoid, relation: null, landmark: maria}
  - {verb: null, relation: to, landmark: the copy room}
- id: avoid_aws_guest
  file: avoid/avoid_aws_guest.yaml
  category: avoid
  verbs: [avoid]
  map: aws-small-house
  expected:
  - {verb: avoid, relation: null, landmark: the guest}
- id: avoid_aws_keep_away_ann
  file: avoid/avoid_aws_keep_away_ann.yaml
  category: avoid
  verbs: [avoid]
  map: aws-small-house
  expected:
  - {verb: avoid, relation: null, landmark: ann}
- id: avoid_aws_man
  file: avoid/avoid_aws_man.yaml
  category: avoid
  verbs: [avoid]
  map: aws-small-house
  expected:
  - {verb: avoid, relation: null, landmark: the man}
- id: avoid_aws_try_bob
  file: avoid/avoid_aws_try_bob.yaml
  category: avoid
  verbs: [avoid]
  map: aws-small-house
  expected:
  - {verb: avoid, relation: null, landmark: bob}
- id: bring_take_guest_32_331
  file: bring/bring_take_guest_32_331.yaml
  category: bring
  verbs: [bring]
  map: willow
  expected:
  - {verb: bring, relation: null, landmark: the guest}
  - {verb: null, relation: to, landmark: room 32-331}
- id: bring_maria_kitchen
  file: bring/bring_maria_kitchen.yaml
  category: bring
  verbs: [bring]
  map: willow
  expected:
  - {verb: bring, relation: null, landmark: maria}
  - {verb: null, relation: to, landmark: the kitchen}
- id: bring_nurse_library
  file: bring/bring_nurse_library.yaml
  category: bring
  verbs: [bring]
  map: willow
  expected:
  - {verb: bring, relation: null, landmark: the nurse}
  - {verb: null, relation: to, landmark: the library}
- id: bring_escort_visitor_elevators
  file: bring/bring_escort_visitor_elevators.yaml
  category: bring
  verbs: [bring]
  map: willow
  expected:
  - {verb: bring, relation: null, landmark: the visitor}
  - {verb: null, relation: to, landmark: the elevators}
- id: bring_lead_tom_lounge
  file: bring/bring_lead_tom_lounge.yaml
  category: bring
  verbs: [bring]
  map: willow
  expected:
  - {verb: bring, relation: null, landmark: tom}
  - {verb: null, relation: to, landmark: the lounge}
- id: bring_doctor_womens_restroom
  file: bring/bring_doctor_womens_restroom.yaml
  category: bring
  verbs: [bring]
  map: willow
  expected:
  - {verb: bring, relation: null, landmark: the doctor}
  - {verb: null, relation: to, landmark: the women's restroom}
- id: bring_aws_ann_kitchen
  file: bring/bring_aws_ann_kitchen.yaml
  category: bring
  verbs: [bring]
  map: aws-small-house
  expected:
  - {verb: bring, relation: null, landmark: ann}
  - {verb: null, relation: to, landmark: the kitchen}
- id: bring_aws_take_nurse_bathroom
  file: bring/bring_aws_take_nurse_bathroom.yaml
  category: bring
  verbs: [bring]
  map: aws-small-house
  expected:
  - {verb: bring, relation: null, landmark: the nurse}
  - {verb: null, relation: to, landmark: the bathroom}
- id: bring_aws_guest_study
  file: bring/bring_aws_guest_study.yaml
  category: bring
  verbs: [bring]
  map: aws-small-house
  expected:
  - {verb: bring, relation: null, landmark: the guest}
  - {verb: null, relation: into, landmark: the study}
- id: bring_aws_man_dining
  file: bring/bring_aws_man_dining.yaml
  category: bring
  verbs: [bring]
  map: aws-small-house
  expected:
  - {verb: bring, relation: null, landmark: the man}
  - {verb: null, relation: to, landmark: the dining room}
- id: compound_library_follow_doctor
  file: compound/compound_library_follow_doctor.yaml
  category: compound
  verbs: [go, follow]
  map: willow
  expected:
  - {verb: go, relation: to, landmark: the library}
  - {verb: follow, relation: null, landmark: the doctor}
  - {verb: null, relation: to, landmark: the east hallway}
- id: compound_follow_visitor_then_elevators
  file: compound/compound_follow_visitor_then_elevators.yaml
  category: compound
  verbs: [follow, go]
  map: willow
  expected:
  - {verb: follow, relation: null, landmark: the visitor}
  - {verb: null, relation: to, landmark: the conference room}
  - {verb: go, relation: to, landmark: the elevators}
- id: compound_meet_tom_bring_lounge
  file: compound/compound_meet_tom_bring_lounge.yaml
  category: compound
  verbs: [meet, bring]
  map: willow
  expected:
  - {verb: meet, relation: null, landmark: tom}
  - {verb: null, relation: in, landmark: the cubicles}
  - {verb: bring, relation: null, landmark: tom}
  - {verb: null, relation: to, landmark: the lounge}
- id: compound_copy_room_meet_maria
  file: compound/compound_copy_room_meet_maria.yaml
  category: compound
  verbs: [go, meet]
  map: willow
  expected:
  - {verb: go, relation: to, landmark: the copy room}
  - {verb: meet, relation: null, landmark: maria}
  - {verb: null, relation: in, landmark: the kitchen}
- id: compound_avoid_man_seminar
  file: compound/compound_avoid_man_seminar.yaml
  category: compound
  verbs: [avoid, go]
  map: willow
  expected:
  - {verb: avoid, relation: null, landmark: the man}
  - {verb: go, relation: to, landmark: the seminar room}
- id: compound_follow_nurse_towards_lab
  file: compound/compound_follow_nurse_towards_lab.yaml
  category: compound
  verbs: [follow, go]
  map: willow
  expected:
  - {verb: follow, relation: null, landmark: the nurse}
  - {verb: null, relation: to, landmark: the lounge}
  - {verb: go, relation: towards, landmark: the robot lab}
- id: compound_aws_kitchen_meet_ann
  file: compound/compound_aws_kitchen_meet_ann.yaml
  category: compound
  verbs: [go, meet]
  map: aws-small-house
  expected:
  - {verb: go, relation: to, landmark: the kitchen}
  - {verb: meet, relation: null, landmark: ann}
  - {verb: null, relation: in, landmark: the dining room}
- id: compound_aws_follow_guest_bathroom
  file: compound/compound_aws_follow_guest_bathroom.yaml
  category: compound
  verbs: [follow, go]
  map: aws-small-house
  expected:
  - {verb: follow, relation: null, landmark: the guest}
  - {verb: null, relation: to, landmark: the living room}
  - {verb: go, relation: into, landmark: the bathroom}
- id: compound_aws_bring_nurse_study
  file: compound/compound_aws_bring_nurse_study.yaml
  category: compound
  verbs: [bring, go]
  map: aws-small-house
  expected:
  - {verb: bring, relation: null, landmark: the nurse}
  - {verb: null, relation: to, landmark: the dining room}
  - {verb: go, relation: to, landmark: the study}
- id: compound_aws_meet_follow_me
  file: compound/compound_aws_meet_follow_me.yaml
  category: compound
  verbs: [meet, follow]
  map: aws-small-house
  expected:
  - {verb: meet, relation: null, landmark: me}
  - {verb: null, relation: in, landmark: the living room}
  - {verb: follow, relation: null, landmark: me}
  - {verb: null, relation: to, landmark: the kitchen}
