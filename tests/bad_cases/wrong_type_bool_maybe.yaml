# A wrong type: a true/false key given 'maybe'.
# expect: wrong_type_bool_maybe.yaml:18:12: error: 'walls' in output 'vtk' must be true or false, got 'maybe'
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}

outputs:
  - type: vtk
    walls: maybe
