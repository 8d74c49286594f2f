# A negative kernel width.
# expect: cg_negative_width.yaml:20:12: error: 'width' in stage 'cg' is out of range: -0.001 (m) is not > 0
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
    width: -1 mm
