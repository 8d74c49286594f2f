# A unit of the wrong dimension: an angle ('25 deg') given for a length (a particle radius).
# expect: unit_wrong_dimension_length.yaml:17:13: error: 'radius' in insertion 'particle': the unit of '25 deg' is rad, but 'radius' expects m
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
    position: [0.005, 0.005, 0.005]
    radius: 25 deg
