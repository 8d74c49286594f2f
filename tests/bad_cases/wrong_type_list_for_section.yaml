# A wrong type: 'species' is a list of maps, here given a single map.
# expect: wrong_type_list_for_section.yaml:7:1: error: 'species' must be a list, got a map
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  name: glass
  density: 2500 kg/m^3

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
