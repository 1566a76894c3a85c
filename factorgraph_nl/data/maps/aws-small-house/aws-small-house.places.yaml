# Hand-labelled semantic map of the AWS RoboMaker Small House map (aws-small-house.yaml, metres),
# drawn by eye over the occupancy map (`fgnl map --map .../aws-small-house.yaml`). Room uses
# are read from the furniture footprints: the 2 m square in the west wing is a bed, the L in
# the middle a sofa, the table-and-chairs grid in the east wing a dining set beside a counter.
# Every polygon covers free floor inside the room's walls, and stops short of the doorways
# and junctions between rooms (a room's free point, where people walk to, is then inside).
schema: factorgraph_nl/places@1
places:
  # north-west wing, the bed against the north wall
  - name: bedroom
    aliases: [bed room, master bedroom]
    polygon: [[-9.2, -1.2], [-2.9, -1.2], [-2.9, 3.0], [-9.2, 3.0]]
  # south-west wing below the long partition, a round table
  - name: study
    aliases: [office, guest room]
    polygon: [[-9.2, -5.4], [-2.9, -5.4], [-2.9, -1.9], [-9.2, -1.9]]
  # the open floor east of the L-shaped sofa in the middle of the house
  - name: living room
    aliases: [lounge, sitting room, family room]
    polygon: [[1.6, -5.3], [4.2, -5.3], [4.2, 0.4], [1.6, 0.4]]
  # north room with the round table
  - name: dining room
    aliases: [dining area]
    polygon: [[-2.1, 1.2], [4.5, 1.2], [4.5, 5.4], [-2.1, 5.4]]
  # east wing, south half: counter and fridge on the east wall, below the table-and-chairs grid
  - name: kitchen
    aliases: [kitchenette]
    polygon: [[6.2, -1.5], [9.0, -1.5], [9.0, -0.1], [6.2, -0.1]]
  # south-east corner off the kitchen
  - name: bathroom
    aliases: [restroom, toilet, washroom]
    polygon: [[5.0, -5.4], [8.4, -5.4], [8.4, -2.7], [5.0, -2.7]]
objects:
  - {class: bed, xy: [-6.2, 0.0]}
  - {class: couch, xy: [-0.5, -3.6]}
  - {class: table, xy: [2.6, 4.3]}
  - {class: refrigerator, xy: [8.3, -0.9]}
  - {class: table, xy: [6.8, 1.2]}
  - {class: desk, xy: [-6.0, -4.4]}
