# A component without 'type': the wall cannot be identified; the message lists the valid wall types.
# expect: missing_component_type.yaml:17:5: error: missing key 'type' for a wall in walls[0]; valid wall types: 'axisymmetric', 'cylinder', 'intersection', 'mesh', 'plane', 'polygon'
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
  - species: glass
    point: [0, 0, 0]
    normal: [0, 0, 1]
