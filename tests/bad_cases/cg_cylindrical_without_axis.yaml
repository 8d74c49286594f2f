# Cylindrical coordinates without the axis they are about.
# expect: cg_cylindrical_without_axis.yaml:18:18: error: coordinates: cylindrical needs 'axis: {point: [x, y, z], direction: [x, y, z]}', the axis that r, theta and z are measured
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
    average: theta
    points: [10, 10]
    width: 1 mm
