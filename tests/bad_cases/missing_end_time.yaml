# A missing required key: the simulation has no 'end_time'.
# expect: missing_end_time.yaml:3:1: error: missing required key 'end_time' in 'simulation'
simulation:
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
  gravity: [0, 0, -9.81]

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
