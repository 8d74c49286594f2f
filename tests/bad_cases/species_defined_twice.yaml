# A species defined twice: two species maps with the name 'glass'.
# expect: species_defined_twice.yaml:9:12: error: species 'glass' is defined twice (first at line 8)
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}
  - {name: glass, density: 2600 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
