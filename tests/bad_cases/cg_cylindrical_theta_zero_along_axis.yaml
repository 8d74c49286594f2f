# theta_zero along the axis: no direction across it to measure theta from.
# expect: cg_cylindrical_theta_zero_along_axis.yaml:19:72: error: theta_zero (2, 2, 0) is along the axis (or zero): give a direction across it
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
    axis: {point: [0.005, 0.005, 0], direction: [1, 1, 0], theta_zero: [2, 2, 0]}
    average: none
    points: [10, 10, 10]
    width: 1 mm
