# Several independent errors in one file: all of them must be reported together, in one pass.
# expect: TODO
# expect: TODO
# expect: TODO
# expect: TODO
# expect: TODO
# expect: TODO
# expect: TODO
simulation:
  end_time: -1 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
  gravity: [0, 0]

species:
  - {name: glass, density: 2500 kg/m^3, colour: green}

contact_laws:
  - normal: {type: linear_spring_dashpot, stifness: 1000 N/m}

particles:
  - {type: particle, species: glas, position: [0.005, 0.005, 0.005], radius: 2 kg}

walls:
  - {type: plan, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
