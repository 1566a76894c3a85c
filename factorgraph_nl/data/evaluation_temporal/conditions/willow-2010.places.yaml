# Places on willow-2010 (the Willow Garage office, 2010-02-18 survey), drawn by eye over the
# occupancy map for the conditions scenarios of the temporal corpus (see ../README.md). Room
# uses are guesses read from the plan; the names are plausible, not Willow Garage's own.
schema: factorgraph_nl/places@1
places:
  - name: lobby
    aliases: [entrance, front door]
    polygon: [[24.5, 4.0], [29.5, 2.8], [30.5, 6.0], [29.3, 9.0], [25.5, 9.4]]
  - name: hallway
    aliases: [hall, main hallway, corridor]
    polygon: [[27.3, 9.6], [31.5, 9.6], [32.5, 16.5], [28.6, 16.5]]
  - name: kitchen
    aliases: [break room, cafeteria]
    polygon: [[36.5, 35.0], [43.0, 33.5], [45.0, 38.5], [43.5, 42.5], [37.5, 41.5]]
  - name: north hallway
    aliases: [north corridor]
    polygon: [[34.0, 52.15], [48.0, 46.55], [48.0, 47.45], [34.0, 53.05]]
  - name: lounge
    aliases: [sitting area]
    polygon: [[17.0, 34.5], [21.5, 34.5], [22.5, 37.5], [19.0, 39.5], [16.5, 38.0]]
  - name: copy room
    aliases: [printer room, print room]
    polygon: [[15.3, 27.5], [17.5, 27.0], [18.6, 30.5], [16.5, 31.5], [15.5, 31.2]]
  - name: atrium
    aliases: [open area]
    polygon: [[17.5, 18.5], [21.0, 18.0], [21.5, 23.0], [18.0, 24.0]]
  - name: conference room
    aliases: [meeting room]
    polygon: [[22.8, 19.2], [26.8, 17.8], [27.8, 21.3], [23.8, 22.8]]
objects: []
