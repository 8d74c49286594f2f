# A unit of the wrong dimension inside a vector: a time unit on the y component of a position.
# expect: unit_wrong_dimension_in_vector.yaml:16:22: error: 'position' in insertion 'particle': the unit of '5 s' is s, but 'position' expects m
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - type: particle
    species: glass
    position: [5 mm, 5 s, 5 mm]
    radius: 1 mm
