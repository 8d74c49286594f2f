# An unknown component type: wall type 'plain' for 'plane'; the message lists the valid wall types.
# expect: unknown_wall_type.yaml:17:12: error: unknown wall type 'plain'; did you mean 'plane'? (valid wall types: 'axisymmetric', 'cylinder', 'intersection', 'mesh', 'plane', 'polygon')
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
  - {type: plain, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
