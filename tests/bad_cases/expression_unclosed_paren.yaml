# A malformed expression in a time-varying wall velocity: the parenthesis of min( is never closed.
# expect: expression_unclosed_paren.yaml:21:23: error: 'velocity' in wall 'plane': malformed expression '2*pi*min(t/0.1': Missing parenthesis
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
    velocity: [0, 0, "2*pi*min(t/0.1"]
