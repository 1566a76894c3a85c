# The held-out building corpus index: 18 scenarios on tuw-freihaus-eg (see README.md).
# Same format as ../evaluation/corpus.yaml.
schema: factorgraph_nl/evaluation-corpus@1
scenarios:
- id: go_tuw_computer_lab
  file: go/go_tuw_computer_lab.yaml
  category: go
  verbs: [go]
  map: tuw-freihaus-eg
  expected:
  - {verb: go, relation: to, landmark: the computer lab}
- id: go_tuw_ladies_room
  file: go/go_tuw_ladies_room.yaml
  category: go
  verbs: [go]
  map: tuw-freihaus-eg
  expected:
  - {verb: go, relation: to, landmark: the ladies' room}
- id: go_tuw_printer_room
  file: go/go_tuw_printer_room.yaml
  category: go
  verbs: [go]
  map: tuw-freihaus-eg
  expected:
  - {verb: go, relation: to, landmark: the printer room}
- id: follow_tuw_student_library
  file: follow/follow_tuw_student_library.yaml
  category: follow
  verbs: [follow]
  map: tuw-freihaus-eg
  expected:
  - {verb: follow, relation: null, landmark: the student}
  - {verb: null, relation: to, landmark: the library}
- id: follow_tuw_keep_following_professor
  file: follow/follow_tuw_keep_following_professor.yaml
  category: follow
  verbs: [follow]
  map: tuw-freihaus-eg
  expected:
  - {verb: follow, relation: null, landmark: the professor}
- id: follow_tuw_trail_tutor_cafeteria
  file: follow/follow_tuw_trail_tutor_cafeteria.yaml
  category: follow
  verbs: [follow]
  map: tuw-freihaus-eg
  expected:
  - {verb: follow, relation: null, landmark: the tutor}
  - {verb: null, relation: to, landmark: the cafeteria}
- id: meet_tuw_me_lifts
  file: meet/meet_tuw_me_lifts.yaml
  category: meet
  verbs: [meet]
  map: tuw-freihaus-eg
  expected:
  - {verb: meet, relation: null, landmark: me}
  - {verb: null, relation: at, landmark: the lifts}
- id: meet_tuw_anna_lecture_hall
  file: meet/meet_tuw_anna_lecture_hall.yaml
  category: meet
  verbs: [meet]
  map: tuw-freihaus-eg
  expected:
  - {verb: meet, relation: null, landmark: anna}
  - {verb: null, relation: in, landmark: the lecture hall}
- id: meet_tuw_lukas_cafe
  file: meet/meet_tuw_lukas_cafe.yaml
  category: meet
  verbs: [meet]
  map: tuw-freihaus-eg
  expected:
  - {verb: meet, relation: null, landmark: lukas}
  - {verb: null, relation: in, landmark: the café}
- id: avoid_tuw_cleaner_hallway
  file: avoid/avoid_tuw_cleaner_hallway.yaml
  category: avoid
  verbs: [avoid]
  map: tuw-freihaus-eg
  expected:
  - {verb: avoid, relation: null, landmark: the cleaner}
- id: avoid_tuw_courier_lobby
  file: avoid/avoid_tuw_courier_lobby.yaml
  category: avoid
  verbs: [avoid]
  map: tuw-freihaus-eg
  expected:
  - {verb: avoid, relation: null, landmark: the courier}
- id: avoid_tuw_jonas_cafe
  file: avoid/avoid_tuw_jonas_cafe.yaml
  category: avoid
  verbs: [avoid]
  map: tuw-freihaus-eg
  expected:
  - {verb: avoid, relation: null, landmark: jonas}
  - {verb: null, relation: to, landmark: the café}
- id: bring_tuw_visitor_lecture_hall
  file: bring/bring_tuw_visitor_lecture_hall.yaml
  category: bring
  verbs: [bring]
  map: tuw-freihaus-eg
  expected:
  - {verb: bring, relation: null, landmark: the visitor}
  - {verb: null, relation: to, landmark: the lecture hall}
- id: bring_tuw_escort_new_student_lab
  file: bring/bring_tuw_escort_new_student_lab.yaml
  category: bring
  verbs: [bring]
  map: tuw-freihaus-eg
  expected:
  - {verb: bring, relation: null, landmark: the new student}
  - {verb: null, relation: to, landmark: the computer lab}
- id: bring_tuw_lead_professor_robotics
  file: bring/bring_tuw_lead_professor_robotics.yaml
  category: bring
  verbs: [bring]
  map: tuw-freihaus-eg
  expected:
  - {verb: bring, relation: null, landmark: the professor}
  - {verb: null, relation: to, landmark: the robotics lab}
- id: compound_tuw_follow_student_mens_room
  file: compound/compound_tuw_follow_student_mens_room.yaml
  category: compound
  verbs: [follow, go]
  map: tuw-freihaus-eg
  expected:
  - {verb: follow, relation: null, landmark: the student}
  - {verb: null, relation: to, landmark: the elevators}
  - {verb: go, relation: to, landmark: the men's room}
- id: compound_tuw_meet_paul_bring_cafe
  file: compound/compound_tuw_meet_paul_bring_cafe.yaml
  category: compound
  verbs: [meet, bring]
  map: tuw-freihaus-eg
  expected:
  - {verb: meet, relation: null, landmark: paul}
  - {verb: null, relation: at, landmark: the copy room}
  - {verb: bring, relation: null, landmark: paul}
  - {verb: null, relation: to, landmark: the café}
- id: compound_tuw_avoid_cleaner_lab
  file: compound/compound_tuw_avoid_cleaner_lab.yaml
  category: compound
  verbs: [avoid, go]
  map: tuw-freihaus-eg
  expected:
  - {verb: avoid, relation: null, landmark: the cleaner}
  - {verb: go, relation: to, landmark: the computer lab}
