# An unknown unit: '2 mmm' for a particle radius.
# expect: unit_unknown.yaml:17:13: error: 'radius' in insertion 'particle': unknown unit 'mmm'; did you mean 'mm'?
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
    radius: 2 mmm
