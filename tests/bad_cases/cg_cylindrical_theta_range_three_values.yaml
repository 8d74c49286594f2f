# theta_range is [low, high]: three values.
# expect: cg_cylindrical_theta_range_three_values.yaml:22:18: error: 'theta_range' is [low, high]: give two values, got 3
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
    average: none
    points: [10, 10, 10]
    theta_range: [0, 90 deg, 180 deg]
    width: 1 mm
