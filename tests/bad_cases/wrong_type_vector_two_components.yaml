# A wrong type: a 3-vector given with only 2 components ('gravity').
# expect: wrong_type_vector_two_components.yaml:6:12: error: 'gravity' in 'simulation' must have 3 components, got 2
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
  gravity: [0, -9.81]

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
