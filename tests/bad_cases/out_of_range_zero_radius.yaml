# A value out of range: a particle radius of zero (must be > 0).
# expect: out_of_range_zero_radius.yaml:14:79: error: 'radius' in insertion 'particle' is out of range: 0 (m) is not > 0
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 0 mm}
