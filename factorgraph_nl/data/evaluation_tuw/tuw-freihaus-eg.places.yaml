# Hand-labelled semantic map of the TU Wien Freihaus ground floor (the shipped map
# ../maps/tuw-freihaus-eg/tuw-freihaus-eg.yaml, metres), drawn by eye over the occupancy map
# (`fgnl map --map .../tuw-freihaus-eg.yaml --places THIS`) for the held-out evaluation corpus
# in this folder. Room uses are guesses read from the plan (cubicle rows are restrooms, the four
# one-cabin bays opening onto the hallway are lifts); the names are plausible, not TU Wien's.
# It lives here, not beside the map, on purpose: a NAME.places.yaml beside the map would be
# picked up by load_world("tuw-freihaus-eg") and change the landmark regions the learned-model
# demonstrations draw on their held-out test map (models/demonstrations/regions.py).
# Every polygon covers free floor inside its room's walls and stops short of its doorways.
schema: factorgraph_nl/places@1
places:
  # north-west: the large square room with one pillar in the middle
  - name: lecture hall
    aliases: [auditorium, lecture theatre, hs 1]
    polygon: [[-52.8, 31.3], [-40.2, 31.3], [-40.2, 43.6], [-52.8, 43.6]]
  # north-west corner room with the cut-off corner
  - name: seminar room
    aliases: [seminar room 1, classroom]
    polygon: [[-63.0, 45.4], [-54.6, 45.4], [-54.6, 53.4], [-61.5, 53.4], [-63.0, 51.8]]
  # north front, east of the seminar room, open at its south-west corner to the lecture hall
  - name: library
    aliases: [reading room]
    polygon: [[-52.8, 45.3], [-46.8, 45.3], [-46.8, 53.5], [-52.8, 53.5]]
  # south-west octagonal hall with two pillars
  - name: cafeteria
    aliases: [canteen, mensa, dining hall]
    polygon: [[-62.5, -4.5], [-56.5, -4.5], [-56.5, 7.5], [-62.5, 7.5]]
  # the open hall in the middle of the west half, round the small stair well
  - name: lobby
    aliases: [entrance hall, foyer, main hall]
    polygon: [[-30.0, 11.0], [-11.0, 11.0], [-11.0, 19.5], [-30.0, 19.5]]
  # the hallway in front of the four lift bays north of the lobby
  - name: elevators
    aliases: [elevator lobby, lifts, lift lobby]
    polygon: [[-24.8, 20.8], [-14.5, 20.8], [-14.5, 23.6], [-24.8, 23.6]]
  # west of the lobby, the room with the row of cubicles
  - name: "men's restroom"
    aliases: ["men's room", "gents", "men's toilet"]
    polygon: [[-33.0, 12.6], [-31.2, 12.6], [-31.2, 18.3], [-33.0, 18.3]]
  # east of the lobby, the mirrored room with cubicles
  - name: "women's restroom"
    aliases: ["women's room", "ladies' room", "ladies", "women's toilet"]
    polygon: [[-9.8, 12.5], [-8.0, 12.5], [-8.0, 18.7], [-9.8, 18.7]]
  # south of the west corridor, the second of the three large rooms
  - name: computer lab
    aliases: [pc lab, computer room]
    polygon: [[-27.4, -7.4], [-21.0, -7.4], [-21.0, 2.8], [-27.4, 2.8]]
  # a small office off the corridor south of the lobby
  - name: office 1.23
    aliases: [office 123, room 1.23]
    polygon: [[-29.4, 6.5], [-26.0, 6.5], [-26.0, 9.2], [-29.4, 9.2]]
  # north-east, the long room between two walls, with a door at each end
  - name: robotics lab
    aliases: [robot lab, lab]
    polygon: [[13.2, 30.7], [16.8, 30.7], [16.8, 37.9], [13.2, 37.9]]
  # south-east, the hall that ends in the round bay
  - name: café
    aliases: [cafe, coffee bar, student café]
    polygon: [[16.0, -1.5], [25.0, -1.5], [25.0, 4.3], [16.0, 4.3]]
  # south-east, the room with the shelves in its east wall
  - name: copy room
    aliases: [printer room, print room]
    polygon: [[4.8, -0.5], [10.5, -0.5], [10.5, 2.0], [4.8, 2.0]]
objects:
  - {class: lectern, xy: [-46.5, 42.8]}
  - {class: whiteboard, xy: [-58.0, 45.6]}
  - {class: bookshelf, xy: [-52.4, 49.0]}
  - {class: bookshelf, xy: [-47.2, 49.0]}
  - {class: table, xy: [-59.5, 1.5]}
  - {class: table, xy: [-58.0, 4.0]}
  - {class: reception desk, xy: [-24.0, 14.0]}
  - {class: elevator, name: elevator 1, xy: [-23.2, 23.5]}
  - {class: elevator, name: elevator 2, xy: [-20.7, 23.5]}
  - {class: elevator, name: elevator 3, xy: [-18.2, 23.5]}
  - {class: elevator, name: elevator 4, xy: [-15.8, 23.5]}
  - {class: sink, xy: [-31.5, 17.8]}
  - {class: sink, xy: [-8.3, 18.3]}
  - {class: computer, xy: [-26.8, -3.0]}
  - {class: computer, xy: [-21.6, -3.0]}
  - {class: desk, xy: [-27.8, 8.5]}
  - {class: robot arm, xy: [14.0, 34.0]}
  - {class: coffee machine, xy: [24.5, 3.8]}
  - {class: printer, xy: [10.0, 1.5]}
