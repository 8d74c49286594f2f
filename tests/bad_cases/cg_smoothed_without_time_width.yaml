# mode: smoothed without the temporal kernel's width.
# expect: cg_smoothed_without_time_width.yaml:21:11: error: mode: smoothed needs 'time_width', the temporal Gaussian's standard deviation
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
    average: xy
    points: [10]
    width: 1 mm
    mode: smoothed
