# A malformed expression in a time-varying wall velocity: 'x' is not a variable (only t is).
# expect: expression_unknown_variable.yaml:21:16: error: 'velocity' in wall 'plane': malformed expression '0.1*sin(2*pi*x)': Unexpected token "x"
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}

walls:
  - type: plane
    species: glass
    point: [0, 0, 0]
    normal: [0, 0, 1]
    velocity: [0.1*sin(2*pi*x), 0, 0]
