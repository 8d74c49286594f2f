# A missing required section: the case has no 'simulation'.
# expect: missing_simulation.yaml:3:1: error: missing required key 'simulation' in the case
species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
