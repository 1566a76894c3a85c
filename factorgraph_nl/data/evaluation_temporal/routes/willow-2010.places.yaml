# Places of the willow-2010 map, labelled by eye from `fgnl map --map willow-2010` for the
# route scenarios (the map ships without a places file). Names are descriptive, not the
# building's own.
schema: factorgraph_nl/places@1
places:
- name: north room
  polygon: [[31.2, 55.6], [34.2, 55.6], [34.2, 59.6], [31.2, 59.6]]
- name: east end
  aliases: [end of the north corridor]
  polygon: [[51.0, 42.0], [56.0, 42.0], [56.0, 45.5], [51.0, 45.5]]
- name: lab
  aliases: [open lab]
  polygon: [[37.0, 36.0], [47.0, 36.0], [47.0, 44.0], [37.0, 44.0]]
- name: west lounge
  polygon: [[2.0, 20.0], [7.0, 20.0], [7.0, 24.5], [2.0, 24.5]]
- name: lobby
  polygon: [[25.5, 3.0], [31.0, 3.0], [31.0, 9.0], [25.5, 9.0]]
- name: workshop
  polygon: [[34.0, 15.0], [41.0, 15.0], [41.0, 22.0], [34.0, 22.0]]
objects: []
