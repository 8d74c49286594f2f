# The grid reaches 20 mm from the axis, and the 10 mm box at most 7.07 mm.
# expect: cg_cylindrical_r_range_beyond_domain.yaml:22:14: error: the grid does not fit the domain: r_range reaches 0.02 m from the axis, and the domain at most 0.00707107 m
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}

stages:
  - type: cg
    coordinates: cylindrical
    axis: {point: [0.005, 0.005, 0], direction: [0, 0, 1]}
    average: theta
    points: [10, 10]
    r_range: [0, 20 mm]
    width: 1 mm
