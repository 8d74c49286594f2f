# A polygon wall whose fourth corner (corners[3], 0-based) is off the plane of the first three.
# expect: polygon_corners_not_in_one_plane.yaml:18:15: error: the corners of the polygon are not in one plane (corners[3])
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
  - {type: polygon, species: glass,
     corners: [[0, 0, 0], [0.01, 0, 0], [0.01, 0.01, 0], [0, 0.01, 0.001]]}
