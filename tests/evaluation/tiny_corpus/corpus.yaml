# A three-scenario corpus for the `fgnl evaluate` tests (small house, short runs).
schema: factorgraph_nl/evaluation-corpus@1
scenarios:
- id: tiny_go_dining
  file: tiny_go_dining.yaml
  category: go
  verbs: [go]
  map: aws-small-house
  expected:
  - {verb: go, relation: to, landmark: the dining room}
- id: tiny_meet_guest
  file: tiny_meet_guest.yaml
  category: meet
  verbs: [meet]
  map: aws-small-house
  expected:
  - {verb: meet, relation: null, landmark: the guest}
- id: tiny_compound
  file: tiny_compound.yaml
  category: compound
  verbs: [go, go]
  map: aws-small-house
  expected:
  - {verb: go, relation: to, landmark: the kitchen}
  - {verb: go, relation: to, landmark: the bathroom}
