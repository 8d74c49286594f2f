# A value out of range: a negative Coulomb friction coefficient.
# expect: out_of_range_negative_friction.yaml:12:72: error: 'friction' in tangential_force 'linear_coulomb' is out of range: -0.5 (no unit) is not >= 0
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
    tangential: {type: linear_coulomb, stiffness: 285.7 N/m, friction: -0.5}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
