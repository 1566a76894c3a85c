# Hand-labelled semantic map of the built-in Willow Garage map (willow.yaml, metres).
# Drawn over the occupancy map: every polygon covers the free floor of one room, inside its
# walls; every place holds floor the robot (radius 0.3 m) can reach from the roadmap, and
# every object sits on a free cell. Room names and numbers are invented for the commands.
schema: factorgraph_nl/places@1
places:
  # the room north of the lobby: an island (36-37.5, 12-14) and counters on the north wall
  - name: kitchen
    aliases: [break room, kitchenette]
    polygon: [[34.9, 10.1], [42.3, 10.1], [42.3, 16], [34.9, 16]]
  # the glass-fronted entrance on the south side (laser rays escape through the windows)
  - name: lobby
    aliases: [entrance, exit, front door, reception]
    polygon: [[35.3, 3.1], [42.3, 3.1], [42.3, 9.9], [35.3, 9.9]]
  # the alcove off the north hallway
  - name: elevators
    aliases: [elevator, elevator lobby]
    polygon: [[25.5, 52.5], [29.3, 52.5], [29.3, 55.8], [25.5, 55.8]]
  # the room north of the north hallway, chairs round a table
  - name: conference room
    aliases: [meeting room]
    polygon: [[37, 52.6], [41.2, 52.6], [41.2, 56.6], [37, 56.6]]
  # off the short hall at the east end of the north hallway
  - name: "men's restroom"
    aliases: ["men's room", "men's bathroom", restroom, bathroom]
    polygon: [[43.2, 49.9], [46.8, 49.9], [46.8, 52.1], [43.2, 52.1]]
  # south of the men's restroom, same short hall
  - name: "women's restroom"
    aliases: ["women's room", "ladies' room", "women's bathroom", toilet]
    polygon: [[43.1, 44], [47, 44], [47, 46.1], [43.1, 46.1]]
  # the wide corridor along the north side
  - name: north hallway
    aliases: [hall, hallway, main hallway, corridor]
    polygon: [[20, 50.5], [42.8, 50.5], [42.8, 52.1], [20, 52.1]]
  # the long north-south corridor on the west side
  - name: west hallway
    aliases: [west corridor]
    polygon: [[6.6, 13], [7.9, 13], [7.9, 45], [6.6, 45]]
  # the long north-south corridor in the middle
  - name: central hallway
    aliases: [central corridor]
    polygon: [[31.3, 14.5], [32.9, 14.5], [32.9, 34.5], [31.3, 34.5]]
  # the north-south corridor on the east side
  - name: east hallway
    aliases: [east corridor]
    polygon: [[43.1, 14.5], [44.3, 14.5], [44.3, 35.8], [43.1, 35.8]]
  # the open seating area south-west of the cubicles
  - name: lounge
    aliases: [sitting area]
    polygon: [[18.8, 36.8], [24.6, 36.8], [24.6, 41.8], [18.8, 41.8]]
  # the open-plan area south of the north hallway
  - name: cubicles
    aliases: [open office, workspace]
    polygon: [[25.8, 42.5], [31, 42.5], [31, 49.8], [25.8, 49.8]]
  # the large cluttered open area in the south-west
  - name: robot lab
    aliases: [lab]
    polygon: [[20, 9.7], [23.5, 9.7], [25.5, 13.8], [27.3, 13.8], [27.3, 21.8], [20, 21.8]]
  # the narrow room east of the kitchen
  - name: copy room
    aliases: [printer room, print room]
    polygon: [[45.3, 10], [49.5, 10], [49.5, 12], [45.3, 12]]
  # the room east of the east hallway with rows of shelves
  - name: library
    aliases: [reading room]
    polygon: [[44.7, 29.3], [47.9, 29.3], [47.9, 36.7], [44.7, 36.7]]
  # the large room east of the west offices
  - name: seminar room
    aliases: [training room]
    polygon: [[11.4, 26.7], [18.8, 26.7], [18.8, 34.4], [11.4, 34.4]]
  - name: "32-331"
    aliases: [room 32-331, office 32-331]
    polygon: [[8.5, 41.6], [10.6, 41.6], [10.6, 44.8], [8.5, 44.8]]
  - name: "32-333"
    aliases: [room 32-333, office 32-333]
    polygon: [[8.6, 38.4], [10.6, 38.4], [10.6, 40.8], [8.6, 40.8]]
  - name: "32-335"
    aliases: [room 32-335, office 32-335]
    polygon: [[8.6, 34.3], [10.6, 34.3], [10.6, 37.7], [8.6, 37.7]]
  - name: "32-330"
    aliases: [room 32-330, office 32-330]
    polygon: [[3.8, 38.4], [6.1, 38.4], [6.1, 40.9], [3.8, 40.9]]
  - name: "32-332"
    aliases: [room 32-332, office 32-332]
    polygon: [[4.4, 30.3], [6, 30.3], [6, 33.2], [4.4, 33.2]]
  - name: "32-341"
    aliases: [room 32-341, office 32-341]
    polygon: [[44.9, 25.4], [47.9, 25.4], [47.9, 28.4], [44.9, 28.4]]
  - name: "32-343"
    aliases: [room 32-343, office 32-343]
    polygon: [[45.1, 19.6], [47.9, 19.6], [47.9, 22.4], [45.1, 22.4]]
  - name: "32-345"
    aliases: [room 32-345, office 32-345]
    polygon: [[45.4, 15.7], [48.2, 15.7], [48.2, 18.7], [45.4, 18.7]]
  - name: "32-337"
    aliases: [room 32-337, office 32-337]
    polygon: [[44.9, 6.8], [49.3, 6.8], [49.3, 9.3], [44.9, 9.3]]
objects:
  # kitchen
  - {class: refrigerator, xy: [42.15, 15.05]}
  - {class: microwave, xy: [41.25, 15.05]}
  - {class: sink, xy: [39.75, 15.05]}
  - {class: coffee machine, xy: [35.25, 15.65]}
  - {class: table, xy: [36.85, 11.65]}
  # lobby
  - {class: couch, xy: [36.05, 3.65]}
  - {class: plant, xy: [41.75, 3.55]}
  # elevators
  - {class: elevator, xy: [26.05, 55.55]}
  - {class: elevator, xy: [29.05, 55.55]}
  # conference room
  - {class: projector, xy: [39.15, 56.25]}
  - {class: whiteboard, xy: [37.25, 55.05]}
  - {class: table, xy: [39.25, 53.25]}
  # men's restroom
  - {class: toilet, xy: [46.55, 51.75]}
  - {class: sink, xy: [43.65, 50.25]}
  # women's restroom
  - {class: toilet, xy: [46.65, 44.15]}
  - {class: sink, xy: [43.55, 45.75]}
  # lounge
  - {class: couch, xy: [19.35, 41.35]}
  - {class: couch, xy: [23.85, 37.15]}
  - {class: tv, xy: [21.55, 41.55]}
  - {class: vending machine, xy: [24.15, 41.35]}
  # north hallway
  - {class: water fountain, xy: [33.05, 51.65]}
  # copy room
  - {class: printer, xy: [48.85, 11.55]}
  - {class: copier, xy: [45.75, 10.45]}
  # offices: one desk each (and a plant in 32-331)
  - {class: desk, xy: [9.55, 44.25]}
  - {class: plant, xy: [8.95, 42.05]}
  - {class: desk, xy: [10.35, 40.45]}
  - {class: desk, xy: [10.35, 37.35]}
  - {class: desk, xy: [4.05, 40.65]}
  - {class: desk, xy: [4.75, 32.95]}
  - {class: desk, xy: [47.65, 28.15]}
  - {class: desk, xy: [47.55, 22.15]}
  - {class: desk, xy: [47.55, 18.35]}
  - {class: desk, xy: [48.65, 8.85]}
  # library
  - {class: bookshelf, xy: [47.65, 36.35]}
  - {class: bookshelf, xy: [47.75, 30.05]}
  # robot lab
  - {class: robot, xy: [23.05, 18.15]}
  - {class: workbench, xy: [20.35, 21.35]}
  # seminar room
  - {class: projector, xy: [12.05, 34.15]}
  - {class: whiteboard, xy: [11.55, 32.05]}
  # cubicles
  - {class: computer, xy: [26.35, 45.05]}
  - {class: desk, xy: [28.05, 47.55]}
