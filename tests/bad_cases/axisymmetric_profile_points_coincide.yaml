# An axisymmetric wall whose profile repeats a point: radii[1], heights[1] and radii[2], heights[2] (0-based).
# expect: axisymmetric_profile_points_coincide.yaml:18:13: error: profile points [1] and [2] of 'radii' and 'heights' coincide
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
  - {type: axisymmetric, species: glass, point: [0.005, 0.005, 0], axis: [0, 0, 1],
     radii: [0.004, 0.002, 0.002, 0.004], heights: [0, 0.004, 0.004, 0.008]}
