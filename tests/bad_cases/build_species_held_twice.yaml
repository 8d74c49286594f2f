# A species has one motion: 'base' is fixed by the first motion and turned by the second.
# expect: build_species_held_twice.yaml:16:28: error: species 'base' is already held by motions[0]: a species has one motion
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
species:
  - {name: base, density: 2500 kg/m^3}
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: base, radius: 1 mm, position: [0.005, 0.005, 0.001]}
  - {type: particle, species: glass, radius: 1 mm, position: [0.005, 0.005, 0.004]}
motions:
  - {type: fixed, species: base}
  - {type: rigid, species: [base], angular_velocity: [0, 0, 1]}
